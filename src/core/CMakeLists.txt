# skeleton_core: the pure core, in four rooms (no OpenGL, no window):
#   formats/   text scanning, .skel, BVH, .pose, export records, file I/O policy
#   model/     Joint, SkeletalModel, MatrixStack, channels, clips, bounds
#   posing/    IK, mirror
#   analysis/  a clip's positions, and the statistics of its motion
# Pure C++ and GLM.
set(default_skel ${PROJECT_SOURCE_DIR}/data/human.skel)
set(default_cpp ${CMAKE_CURRENT_BINARY_DIR}/DefaultSkeleton.cpp)
add_custom_command(
    OUTPUT ${default_cpp}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${default_skel} -DOUTPUT=${default_cpp}
            -DSYMBOL=defaultSkeletonText -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${default_skel} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "Embedding data/human.skel as the built-in default skeleton")

add_library(skeleton_core STATIC
    analysis/ClipPositions.cpp
    analysis/Stats.cpp
    formats/BvhFile.cpp
    formats/Diagnostic.cpp
    formats/Export.cpp
    formats/Fields.cpp
    formats/Files.cpp
    formats/LineFeed.cpp
    formats/Pose.cpp
    formats/SkelData.cpp
    formats/SkelFile.cpp
    model/Bounds.cpp
    model/Channels.cpp
    model/JointNames.cpp
    model/MatrixStack.cpp
    model/SkeletalModel.cpp
    posing/Ik.cpp
    posing/Limits.cpp
    posing/Mirror.cpp
    ${default_cpp})
add_library(skeleton::core ALIAS skeleton_core)
target_include_directories(skeleton_core PUBLIC ${PROJECT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skeleton_core PUBLIC glm::glm)
skeleton_warnings(skeleton_core)
