skeleton_test(test_cli CliTest.cpp LIBS skeleton_image nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE SKELETON_CLI="$<TARGET_FILE:skeleton-cli>"
    SKELETON_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
add_dependencies(test_cli skeleton-cli)
skeleton_test(test_cli_bvh CliBvhTest.cpp LIBS skeleton_image nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_bvh PRIVATE SKELETON_CLI="$<TARGET_FILE:skeleton-cli>"
    SKELETON_SHARED_BVH_DIR="${PROJECT_SOURCE_DIR}/../shared/bvh")
add_dependencies(test_cli_bvh skeleton-cli)
