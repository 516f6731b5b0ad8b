cmake_minimum_required(VERSION 3.25)
project(HierarchicalSkeleton VERSION 0.1.0 DESCRIPTION "Hierarchical skeleton viewer and poser"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every matrix is glm's to the bit, in any build: a
# compiler may not fuse glm's multiplies and adds into FMAs, as GCC does by
# default, in every standard mode, once the target has them (-march=native,
# -mfma), and clang within an expression. Without FMA in the target this
# changes no instruction.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    add_compile_options(-ffp-contract=off)
endif()

option(SKELETON_WERROR "Treat compiler warnings as errors" OFF)
option(SKELETON_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SKELETON_BENCH "Build the benchmarks in bench/" OFF)
include(CTest)
include(GNUInstallDirs)
include(cmake/Warnings.cmake)

find_package(glm CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)

# One target per room (docs/architecture.md: core -> render -> front ends).
add_subdirectory(src/core)
add_subdirectory(src/render)
add_subdirectory(src/image)
add_subdirectory(src/video)
add_subdirectory(src/headless)
add_subdirectory(src/app)
add_subdirectory(src/cli)

if(BUILD_TESTING)
    add_subdirectory(tests)
elseif(SKELETON_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
if(SKELETON_BENCH)
    add_subdirectory(bench)
endif()

install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/skeleton)
