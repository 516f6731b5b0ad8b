# skeleton_core: parsing, the joint tree, the matrix stack, transforms, poses.
# Pure C++ and GLM: no OpenGL, no window.
set(default_skel ${PROJECT_SOURCE_DIR}/data/human.skel)
set(default_cpp ${CMAKE_CURRENT_BINARY_DIR}/DefaultSkeleton.cpp)
add_custom_command(
    OUTPUT ${default_cpp}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${default_skel} -DOUTPUT=${default_cpp}
            -DSYMBOL=defaultSkeletonText -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${default_skel} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "Embedding data/human.skel as the built-in default skeleton")

add_library(skeleton_core STATIC
    Bounds.cpp
    BvhFile.cpp
    Channels.cpp
    Diagnostic.cpp
    Export.cpp
    Files.cpp
    Ik.cpp
    MatrixStack.cpp
    Mirror.cpp
    Pose.cpp
    SkelFile.cpp
    SkeletalModel.cpp
    TextScan.cpp
    ${default_cpp})
add_library(skeleton::core ALIAS skeleton_core)
target_include_directories(skeleton_core PUBLIC ${PROJECT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skeleton_core PUBLIC glm::glm)
skeleton_warnings(skeleton_core)
