# Benchmarks (Google Benchmark): the project against the textbook baseline
# and real peers in the same run. Built by the bench preset; reported by
# bench/run.sh. They report, never assert: no timing is a test.
find_package(benchmark REQUIRED)
# assimp (Debian's libassimp-dev, which scripts/deps.sh installs): the BVH
# load's peer. Only bench_bvh links it.
find_package(assimp REQUIRED)
add_library(skeleton_bench_models STATIC BenchModels.cpp Textbook.cpp)
target_link_libraries(skeleton_bench_models PUBLIC skeleton::core)
skeleton_warnings(skeleton_bench_models)
foreach(b bench_load bench_transforms)
    add_executable(${b} ${b}.cpp)
    target_link_libraries(${b} PRIVATE skeleton_bench_models benchmark::benchmark)
    skeleton_warnings(${b})
endforeach()
# The motion-capture clip of the clip benchmark, beside the project's tree.
target_compile_definitions(bench_transforms PRIVATE
    SKELETON_CMU_BVH="${PROJECT_SOURCE_DIR}/tests/data/bvh/cmu_01_01_zyx.bvh")
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE skeleton_bench_models skeleton_headless benchmark::benchmark)
target_compile_definitions(bench_render PRIVATE
    SKELETON_CMU_BVH="${PROJECT_SOURCE_DIR}/tests/data/bvh/cmu_01_01_zyx.bvh")
skeleton_warnings(bench_render)
add_executable(bench_bvh bench_bvh.cpp)
target_link_libraries(bench_bvh PRIVATE skeleton::core assimp::assimp benchmark::benchmark)
skeleton_warnings(bench_bvh)
# stats against sampling every frame (issue 39), on a clip made from the CMU
# file the tests carry.
add_executable(bench_stats bench_stats.cpp)
target_link_libraries(bench_stats PRIVATE skeleton::core benchmark::benchmark)
target_compile_definitions(bench_stats PRIVATE
    SKELETON_CMU_BVH="${PROJECT_SOURCE_DIR}/tests/data/bvh/cmu_01_01_zyx.bvh")
skeleton_warnings(bench_stats)
# glTF load against assimp's (issue 40), on a file it writes with tinygltf.
add_executable(bench_gltf bench_gltf.cpp)
target_link_libraries(bench_gltf PRIVATE skeleton::core skeleton_tinygltf assimp::assimp
                                         benchmark::benchmark)
target_include_directories(bench_gltf PRIVATE ${PROJECT_SOURCE_DIR}/tests)
skeleton_warnings(bench_gltf)
# Writing the CMU clip as glTF (issue 40): convert's work without the process.
add_executable(bench_gltf_write bench_gltf_write.cpp)
target_link_libraries(bench_gltf_write PRIVATE skeleton::core benchmark::benchmark)
target_compile_definitions(bench_gltf_write PRIVATE
    SKELETON_CMU_BVH="${PROJECT_SOURCE_DIR}/tests/data/bvh/cmu_01_01_zyx.bvh")
skeleton_warnings(bench_gltf_write)
