skeleton_test(test_cli CliTest.cpp CliSceneTest.cpp LIBS skeleton_image nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE SKELETON_CLI="$<TARGET_FILE:skeleton-cli>"
    SKELETON_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
add_dependencies(test_cli skeleton-cli)
skeleton_test(test_cli_bvh CliBvhTest.cpp CliClipTest.cpp CliPictureTest.cpp LIBS skeleton_image
              nlohmann_json::nlohmann_json skeleton_tinygltf)
target_compile_definitions(test_cli_bvh PRIVATE SKELETON_CLI="$<TARGET_FILE:skeleton-cli>"
    SKELETON_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
add_dependencies(test_cli_bvh skeleton-cli)
# three.js's BVHLoader, installed from npm outside the source tree by
# scripts/test.sh (SKELETON_THREE_DIR), reads what convert writes.
set(SKELETON_THREE_DIR "" CACHE PATH "Folder with node_modules/three, for the three.js test")
if(SKELETON_THREE_DIR)
    find_program(SKELETON_NODE node REQUIRED)
    target_compile_definitions(test_cli_bvh PRIVATE SKELETON_THREE_DIR="${SKELETON_THREE_DIR}"
        SKELETON_NODE="${SKELETON_NODE}"
        SKELETON_THREE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/three_positions.mjs")
endif()
skeleton_test(test_cli_mirror CliMirrorTest.cpp)
target_compile_definitions(test_cli_mirror PRIVATE SKELETON_CLI="$<TARGET_FILE:skeleton-cli>")
add_dependencies(test_cli_mirror skeleton-cli)
# stats (issue 39): its JSON and text reports and its bad inputs; and
# compare's (issue 37).
skeleton_test(test_cli_stats CliStatsTest.cpp CliCompareTest.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_stats PRIVATE SKELETON_CLI="$<TARGET_FILE:skeleton-cli>")
add_dependencies(test_cli_stats skeleton-cli)
skeleton_test(test_cli_logic JsonNumberTest.cpp UsageTest.cpp
              LIBS skeleton_cli_logic nlohmann_json::nlohmann_json)
skeleton_test(test_cli_video CliVideoTest.cpp CliAudioTest.cpp CliEachTest.cpp
              CliVideoOutputTest.cpp LIBS skeleton_image PkgConfig::LIBAV)
target_compile_definitions(test_cli_video PRIVATE SKELETON_CLI="$<TARGET_FILE:skeleton-cli>")
add_dependencies(test_cli_video skeleton-cli)
# convert to glTF (issue 40): its files and errors, and with the Khronos glTF
# Validator (SKELETON_GLTF_VALIDATOR_DIR, installed from npm outside the source
# tree by scripts/gltf-validator.sh) and three.js's GLTFLoader.
skeleton_test(test_cli_gltf CliGltfTest.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_gltf PRIVATE SKELETON_CLI="$<TARGET_FILE:skeleton-cli>")
add_dependencies(test_cli_gltf skeleton-cli)
set(SKELETON_GLTF_VALIDATOR_DIR "" CACHE PATH
    "Folder with node_modules/gltf-validator, for the glTF validator test")
if(SKELETON_GLTF_VALIDATOR_DIR)
    find_program(SKELETON_NODE node REQUIRED)
    target_compile_definitions(test_cli_gltf PRIVATE
        SKELETON_GLTF_VALIDATOR_DIR="${SKELETON_GLTF_VALIDATOR_DIR}" SKELETON_NODE="${SKELETON_NODE}"
        SKELETON_GLTF_VALIDATE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/gltf_validate.mjs")
endif()
if(SKELETON_THREE_DIR)
    target_compile_definitions(test_cli_gltf PRIVATE SKELETON_THREE_DIR="${SKELETON_THREE_DIR}"
        SKELETON_NODE="${SKELETON_NODE}"
        SKELETON_THREE_GLTF_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/three_gltf_positions.mjs")
endif()
