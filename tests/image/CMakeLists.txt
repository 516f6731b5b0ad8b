skeleton_test(test_image ImageTest.cpp LIBS skeleton_image)
