skeleton_test(test_video VideoWriterTest.cpp LIBS skeleton_video skeleton_image PkgConfig::LIBAV)
