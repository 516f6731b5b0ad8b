# skeleton_core: the pure core, in four rooms (no OpenGL, no window):
#   formats/   text scanning, .skel, BVH, glTF, .pose, export records, file I/O policy
#   model/     Joint, SkeletalModel, MatrixStack, channels, clips, clip operations, bounds, shapes
#   posing/    IK, mirror, edits over a range (layers), keys
#   analysis/  a clip's positions, and the statistics of its motion
#   scene/     several characters on one timeline and ground (issue 37)
# Pure C++ and GLM, and tinygltf (with nlohmann-json) for glTF.
set(default_skel ${PROJECT_SOURCE_DIR}/data/human.skel)
set(default_cpp ${CMAKE_CURRENT_BINARY_DIR}/DefaultSkeleton.cpp)
add_custom_command(
    OUTPUT ${default_cpp}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${default_skel} -DOUTPUT=${default_cpp}
            -DSYMBOL=defaultSkeletonText -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${default_skel} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "Embedding data/human.skel as the built-in default skeleton")

# tinygltf from Debian's libtinygltf-dev, used as the header it is upstream:
# formats/TinyGltf.cpp compiles its implementation once (Debian's shared
# libtinygltf is not linked). skeleton_tinygltf carries the header, its JSON
# library and its settings to the core and to tests that read what the core
# writes: no images decoded or encoded (stb stays out; the header's inline
# code must see the same settings in every unit).
find_package(TinyGLTF 2.7 CONFIG REQUIRED)
add_library(skeleton_tinygltf INTERFACE)
get_target_property(tinygltf_include TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(skeleton_tinygltf SYSTEM INTERFACE ${tinygltf_include})
target_link_libraries(skeleton_tinygltf INTERFACE nlohmann_json::nlohmann_json)
# No external image files are read either.
target_compile_definitions(skeleton_tinygltf INTERFACE TINYGLTF_NO_STB_IMAGE
                           TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE)

add_library(skeleton_core STATIC
    analysis/ClipPositions.cpp
    analysis/Compare.cpp
    analysis/Stats.cpp
    formats/BvhFile.cpp
    formats/Diagnostic.cpp
    formats/Export.cpp
    formats/Fields.cpp
    formats/Formats.cpp
    formats/GltfAccess.cpp
    formats/GltfExport.cpp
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
    model/Shapes.cpp
    model/SkeletalModel.cpp
    posing/Ik.cpp
    posing/Keys.cpp
    posing/Layer.cpp
    posing/Limits.cpp
    posing/Mirror.cpp
    scene/Scene.cpp
    scene/SceneLayout.cpp
    ${default_cpp})
add_library(skeleton::core ALIAS skeleton_core)
target_include_directories(skeleton_core PUBLIC ${PROJECT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skeleton_core PUBLIC glm::glm)
target_link_libraries(skeleton_core PRIVATE skeleton_tinygltf)
skeleton_warnings(skeleton_core)
