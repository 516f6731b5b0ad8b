find_package(GTest CONFIG REQUIRED)
include(GoogleTest)
set(SKELETON_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# skeleton_test(name sources... LIBS libs... [PREFIX p]): one gtest program per
# unit; PREFIX goes before its tests' names, for a unit built a second way.
function(skeleton_test name)
    cmake_parse_arguments(T "" "PREFIX" "LIBS" ${ARGN})
    add_executable(${name} ${T_UNPARSED_ARGUMENTS})
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${SKELETON_TESTS_DIR})
    target_compile_definitions(${name} PRIVATE
        SKELETON_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
        SKELETON_BVH_DIR="${SKELETON_TESTS_DIR}/data/bvh"
        SKELETON_GLTF_DIR="${SKELETON_TESTS_DIR}/data/gltf"
        SKELETON_TEST_TMP="${SKELETON_TESTS_TMP}")
    skeleton_warnings(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${T_PREFIX}"
                         PROPERTIES LABELS ${name})
endfunction()

set(SKELETON_TESTS_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${SKELETON_TESTS_TMP})
add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(image)
add_subdirectory(video)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(fuzz)

add_test(NAME install_runs_from_any_folder
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/InstallTest.cmake)
set_tests_properties(install_runs_from_any_folder PROPERTIES LABELS install)
