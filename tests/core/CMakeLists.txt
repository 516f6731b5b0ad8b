skeleton_test(test_matrix_stack MatrixStackTest.cpp LIBS skeleton::core)
skeleton_test(test_skel_file SkelFileTest.cpp LIBS skeleton::core)
skeleton_test(test_pose PoseTest.cpp LIBS skeleton::core)
skeleton_test(test_skeletal_model SkeletalModelTest.cpp LIBS skeleton::core)
skeleton_test(test_motion MotionTest.cpp LIBS skeleton::core)
skeleton_test(test_properties PropertiesTest.cpp LIBS skeleton::core)
skeleton_test(test_scale ScaleTest.cpp LIBS skeleton::core)
# BVH files, against the public files in ../shared/bvh/ (never copied into
# the repository; CI has them at the same place).
skeleton_test(test_bvh_file BvhFileTest.cpp LIBS skeleton::core)
skeleton_test(test_bvh_model BvhModelTest.cpp LIBS skeleton::core)
foreach(t test_bvh_file test_bvh_model)
    target_compile_definitions(${t} PRIVATE SKELETON_SHARED_BVH_DIR="${PROJECT_SOURCE_DIR}/../shared/bvh")
endforeach()
