skeleton_test(test_view_controls ViewControlsTest.cpp LIBS skeleton_app_logic)
skeleton_test(test_pose_prompt PosePromptTest.cpp LIBS skeleton_app_logic)
skeleton_test(test_input InputTest.cpp LIBS skeleton_app_logic)
skeleton_test(test_frame_schedule FrameScheduleTest.cpp LIBS skeleton_app_logic)

# End-to-end: the real window under a private Xvfb, driven by xdotool.
# Label e2e, to run them alone: ctest --preset ci -L e2e
find_program(XVFB_EXECUTABLE Xvfb REQUIRED)
find_program(XDOTOOL_EXECUTABLE xdotool REQUIRED)
find_program(IMPORT_EXECUTABLE import REQUIRED)
add_executable(test_viewer_e2e ViewerE2ETest.cpp)
target_link_libraries(test_viewer_e2e PRIVATE skeleton_headless skeleton_app_logic PkgConfig::LIBAV
                                              GTest::gtest_main)
target_include_directories(test_viewer_e2e PRIVATE ${SKELETON_TESTS_DIR})
target_compile_definitions(test_viewer_e2e PRIVATE
    SKELETON_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    SKELETON_TEST_TMP="${SKELETON_TESTS_TMP}"
    SKELETON_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
    SKELETON_VIEWER="$<TARGET_FILE:skeleton>"
    SKELETON_CLI="$<TARGET_FILE:skeleton-cli>"
    SKELETON_BVH_DIR="${SKELETON_TESTS_DIR}/data/bvh"
    SKELETON_GLTF_DIR="${SKELETON_TESTS_DIR}/data/gltf")
add_dependencies(test_viewer_e2e skeleton skeleton-cli)
skeleton_warnings(test_viewer_e2e)
# Under AddressSanitizer: Mesa's GLX driver is dlopen'ed and dlclose'd by
# libGL, and once it is unloaded LeakSanitizer sees the driver's own global
# allocations as leaks of "<unknown module>" it cannot attribute or suppress.
# Preloading the driver (after the ASan runtime, which must come first) keeps
# it resident, so what it still references counts as reachable.
set(viewer_env "")
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    find_file(SWRAST_DRI swrast_dri.so PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri
              NO_DEFAULT_PATH REQUIRED)
    set(viewer_env "SKELETON_VIEWER_PRELOAD=${asan_runtime} ${SWRAST_DRI}")
endif()
gtest_discover_tests(test_viewer_e2e DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS e2e TIMEOUT 120 ENVIRONMENT "${viewer_env}")
skeleton_test(test_joint_drag JointDragTest.cpp LIBS skeleton_app_logic)
skeleton_test(test_picking PickingTest.cpp LIBS skeleton_app_logic)
skeleton_test(test_pose_history PoseHistoryTest.cpp LIBS skeleton_app_logic)
skeleton_test(test_session SessionTest.cpp SessionMotionTest.cpp AskTest.cpp CastTest.cpp LIBS skeleton_app_logic)
skeleton_test(test_player PlayerTest.cpp LIBS skeleton_app_logic)
skeleton_test(test_layout LayoutTest.cpp LIBS skeleton_app_logic)
skeleton_test(test_framing FramingTest.cpp LIBS skeleton_app_logic)
