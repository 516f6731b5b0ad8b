skeleton_test(test_matrix_stack MatrixStackTest.cpp LIBS skeleton::core)
skeleton_test(test_mat4_product Mat4ProductTest.cpp LIBS skeleton::core)
# The same test compiled for a CPU with FMA, where a compiler left to itself
# fuses glm's multiplies and adds and so changes glm's product (the top
# CMakeLists.txt forbids that with -ffp-contract=off). It is built where the
# machine that builds can run it, as CI's can.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS -mfma)
    check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                          SKELETON_BUILD_HOST_HAS_FMA)
    unset(CMAKE_REQUIRED_FLAGS)
    if(SKELETON_BUILD_HOST_HAS_FMA)
        skeleton_test(test_mat4_product_fma Mat4ProductTest.cpp LIBS skeleton::core PREFIX fma.)
        target_compile_options(test_mat4_product_fma PRIVATE -mfma)
    else()
        message(STATUS "This CPU has no FMA: test_mat4_product_fma is not built")
    endif()
endif()
skeleton_test(test_bone_axes BoneAxesTest.cpp LIBS skeleton::core)
skeleton_test(test_skel_file SkelFileTest.cpp LIBS skeleton::core)
# SkelParse.h (both ways of reading a line) is private to the core library.
target_include_directories(test_skel_file PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
skeleton_test(test_fast_decimal FastDecimalTest.cpp LIBS skeleton::core)
target_include_directories(test_fast_decimal PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
skeleton_test(test_pose PoseTest.cpp LIBS skeleton::core)
skeleton_test(test_files FilesTest.cpp LIBS skeleton::core)
skeleton_test(test_skeletal_model SkeletalModelTest.cpp LIBS skeleton::core)
skeleton_test(test_properties PropertiesTest.cpp LIBS skeleton::core)
skeleton_test(test_scale ScaleTest.cpp LIBS skeleton::core)
skeleton_test(test_joint_allocator JointAllocatorTest.cpp LIBS skeleton::core)
skeleton_test(test_huge_pages HugePagesTest.cpp LIBS skeleton::core)
# The allocator's, the huge-page helpers' and the bone axes' headers are
# private to the core.
target_include_directories(test_joint_allocator PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
target_include_directories(test_huge_pages PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
target_include_directories(test_bone_axes PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
# The walk's switch to its portable path (TransformWalk.h).
target_include_directories(test_properties PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
