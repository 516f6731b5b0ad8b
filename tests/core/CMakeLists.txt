# Unit tests of the core. They may include its private headers (formats/...).
include_directories(${PROJECT_SOURCE_DIR}/src/core)
skeleton_test(test_joint_names model/JointNamesTest.cpp LIBS skeleton::core)
skeleton_test(test_matrix_stack model/MatrixStackTest.cpp LIBS skeleton::core)
skeleton_test(test_skel_file formats/SkelFileTest.cpp LIBS skeleton::core)
skeleton_test(test_pose formats/PoseTest.cpp LIBS skeleton::core)
skeleton_test(test_files formats/FilesTest.cpp LIBS skeleton::core)
skeleton_test(test_skeletal_model model/SkeletalModelTest.cpp LIBS skeleton::core)
skeleton_test(test_motion model/MotionTest.cpp model/ClipOpsTest.cpp LIBS skeleton::core)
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
# And compare (issue 37): how far apart two clips are, on exact cases.
skeleton_test(test_stats analysis/StatsTest.cpp analysis/CompareTest.cpp LIBS skeleton::core)
# The scene of characters (issue 37): time, scale, names, colours, layouts.
skeleton_test(test_scene scene/SceneTest.cpp LIBS skeleton::core)
# Edits over a range and keys (issue 41), on real and random clips.
skeleton_test(test_layer posing/LayerTest.cpp posing/KeysTest.cpp LIBS skeleton::core)
# glTF (issue 40): files written at test time with tinygltf's writer, hand-
# computed samplers, and the Khronos sample files of tests/data/gltf/.
skeleton_test(test_gltf_file formats/GltfFileTest.cpp LIBS skeleton::core skeleton_tinygltf)
# The glTF writer (issue 40), read back with tinygltf and played by the test.
skeleton_test(test_gltf_export formats/GltfExportTest.cpp LIBS skeleton::core skeleton_tinygltf)
