# Unit tests of the core. They may include its private headers (formats/...).
include_directories(${PROJECT_SOURCE_DIR}/src/core)
skeleton_test(test_joint_names model/JointNamesTest.cpp LIBS skeleton::core)
skeleton_test(test_matrix_stack model/MatrixStackTest.cpp LIBS skeleton::core)
skeleton_test(test_skel_file formats/SkelFileTest.cpp LIBS skeleton::core)
skeleton_test(test_pose formats/PoseTest.cpp LIBS skeleton::core)
skeleton_test(test_files formats/FilesTest.cpp LIBS skeleton::core)
skeleton_test(test_skeletal_model model/SkeletalModelTest.cpp LIBS skeleton::core)
skeleton_test(test_motion model/MotionTest.cpp LIBS skeleton::core)
skeleton_test(test_properties model/PropertiesTest.cpp LIBS skeleton::core)
skeleton_test(test_scale model/ScaleTest.cpp LIBS skeleton::core)
# BVH files, against the real and generated files of tests/data/bvh/
# (skeltest::bvhPath).
skeleton_test(test_bvh_file formats/BvhFileTest.cpp LIBS skeleton::core)
skeleton_test(test_bvh_model model/BvhModelTest.cpp LIBS skeleton::core)
# IK, the Euler choice and mirroring (issue 32); the captured CMU figure.
skeleton_test(test_euler model/EulerTest.cpp LIBS skeleton::core)
skeleton_test(test_ik posing/IkTest.cpp posing/LimitsTest.cpp LIBS skeleton::core)
skeleton_test(test_mirror posing/MirrorTest.cpp LIBS skeleton::core)
# The line feed and number reader of every text format, and the children table.
skeleton_test(test_line_feed formats/LineFeedTest.cpp LIBS skeleton::core)
skeleton_test(test_skel_data formats/SkelDataTest.cpp LIBS skeleton::core)
# The statistics of a motion (issue 39): synthetic clips with answers worked
# out by hand, and the CMU clip.
skeleton_test(test_stats analysis/StatsTest.cpp LIBS skeleton::core)
