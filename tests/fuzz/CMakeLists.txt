# The fuzz checks replayed over the corpus: part of the normal suite.
if(BUILD_TESTING)
    skeleton_test(test_fuzz_corpus CorpusTest.cpp FuzzChecks.cpp LIBS skeleton::core)
    target_compile_definitions(test_fuzz_corpus PRIVATE SKELETON_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

# libFuzzer targets (the fuzz preset: clang, -fsanitize=fuzzer-no-link,address,undefined).
if(SKELETON_FUZZ)
    foreach(target fuzz_skel fuzz_pose fuzz_bvh fuzz_gltf fuzz_limits)
        add_executable(${target} ${target}.cpp FuzzChecks.cpp)
        target_link_libraries(${target} PRIVATE skeleton::core)
        target_link_options(${target} PRIVATE -fsanitize=fuzzer)
        skeleton_warnings(${target})
    endforeach()
endif()
