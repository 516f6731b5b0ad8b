# skeleton_core: the pure core, in four rooms (no OpenGL, no window):
#   formats/   text scanning, .skel, BVH, glTF, .pose, export records, file I/O policy
#   model/     Joint, SkeletalModel, MatrixStack, channels, clips, clip operations, bounds
#   posing/    IK, mirror, edits over a range (layers), keys
#   analysis/  a clip's positions, and the statistics of its motion
# Pure C++ and GLM (and tinygltf, inside formats/).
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
    formats/Formats.cpp
    formats/GltfAccess.cpp
    formats/GltfFile.cpp
    formats/GltfSampler.cpp
    formats/Files.cpp
    formats/LineFeed.cpp
    formats/Pose.cpp
    formats/SkelData.cpp
    formats/SkelFile.cpp
    formats/TinyGltf.cpp
    model/Bounds.cpp
    model/Channels.cpp
    model/ClipOps.cpp
    model/JointNames.cpp
    model/MatrixStack.cpp
    model/SkeletalModel.cpp
    posing/Ik.cpp
    posing/Keys.cpp
    posing/Layer.cpp
    posing/Mirror.cpp
    ${default_cpp})
add_library(skeleton::core ALIAS skeleton_core)
target_include_directories(skeleton_core PUBLIC ${PROJECT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skeleton_core PUBLIC glm::glm)
# tinygltf's header, with the macros every file that includes it must share
# (the tests that write glTF files include it too): no image decoding or
# encoding (we draw no meshes), no external image files read.
add_library(skeleton_tinygltf INTERFACE)
target_include_directories(skeleton_tinygltf SYSTEM INTERFACE ${TINYGLTF_INCLUDE_DIR})
target_compile_definitions(skeleton_tinygltf INTERFACE TINYGLTF_NO_STB_IMAGE
                           TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE)
target_link_libraries(skeleton_tinygltf INTERFACE nlohmann_json::nlohmann_json)
target_link_libraries(skeleton_core PRIVATE skeleton_tinygltf)
skeleton_warnings(skeleton_core)
