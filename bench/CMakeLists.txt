# Benchmarks (Google Benchmark): the project against a naive baseline and a
# physical floor in the same run. Built by the bench preset; reported by
# bench/run.sh. They report, never assert: no timing is a test.
find_package(benchmark REQUIRED)
add_library(skeleton_bench_models STATIC BenchModels.cpp)
target_link_libraries(skeleton_bench_models PUBLIC skeleton::core)
foreach(b bench_load bench_transforms)
    add_executable(${b} ${b}.cpp)
    target_link_libraries(${b} PRIVATE skeleton_bench_models benchmark::benchmark)
    skeleton_warnings(${b})
endforeach()
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE skeleton_bench_models skeleton_headless benchmark::benchmark)
skeleton_warnings(bench_render)
# The flat reference uses the core's inline AVX kernels, as the walk does
# (src/core/Mat4ProductAvx.h is private to the core), and rounds as they must.
target_include_directories(bench_transforms PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
set_source_files_properties(bench_transforms.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
