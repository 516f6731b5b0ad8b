skeleton_test(test_mesh MeshTest.cpp LIBS skeleton_render_math)
skeleton_test(test_camera CameraTest.cpp LabelsTest.cpp LIBS skeleton_render_math)
skeleton_test(test_renderer RendererTest.cpp StrobeTest.cpp LIBS skeleton_headless)
skeleton_test(test_golden GoldenTest.cpp LIBS skeleton_headless)
target_compile_definitions(test_golden PRIVATE
    SKELETON_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
skeleton_test(test_render_target RenderTargetTest.cpp LIBS skeleton_headless)
