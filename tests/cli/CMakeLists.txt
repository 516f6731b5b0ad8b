skeleton_test(test_cli CliTest.cpp LIBS skeleton::core nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE SKELETON_CLI="$<TARGET_FILE:skeleton-cli>")
add_dependencies(test_cli skeleton-cli)
