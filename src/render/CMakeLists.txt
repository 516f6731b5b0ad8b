# skeleton_render: turns joint/bone matrix lists and a view into GL draw calls.
# No window, no context creation: the front ends bring their own context and
# load GL entry points into glad from it.

# glad 2 (Debian's python3-glad), generated into the build tree. --reproducible
# uses its bundled Khronos spec, so no network is needed.
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
    OUTPUT ${glad_dir}/src/gl.c ${glad_dir}/include/glad/gl.h
    COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=3.3 --out-path ${glad_dir} c
    COMMENT "Generating the OpenGL 3.3 core loader with glad")
add_library(skeleton_glad STATIC ${glad_dir}/src/gl.c)
target_include_directories(skeleton_glad SYSTEM PUBLIC ${glad_dir}/include)
set_target_properties(skeleton_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Shader sources, embedded as strings.
set(shader_cpp)
foreach(shader bone.vert bone.frag tube.vert tube.frag sphere.vert sphere.frag lighting.glsl lines.vert lines.frag label.vert label.frag resolve.vert resolve.frag)
    string(MAKE_C_IDENTIFIER ${shader} id)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/shader_${id}.cpp)
    add_custom_command(
        OUTPUT ${out}
        COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader}
                -DOUTPUT=${out} -DSYMBOL=shader_${id} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
        DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake)
    list(APPEND shader_cpp ${out})
endforeach()

# Dear ImGui (Debian's libimgui.a) for its CPU-side font atlas only: the labels'
# glyphs are the window's. GLOBAL, so the window's directory finds the same target.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)

# The pure half: meshes, camera math, label glyphs (GLM, the font atlas) and
# the pictures composed as Frames (Frame.h) for the Renderer, testable
# without GL.
add_library(skeleton_render_math STATIC Mesh.cpp Camera.cpp Lines.cpp Labels.cpp JointLabels.cpp
            Strobe.cpp Trails.cpp Picture.cpp SceneFrame.cpp ScenePicture.cpp)
target_include_directories(skeleton_render_math PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skeleton_render_math PUBLIC skeleton::core PkgConfig::IMGUI)
skeleton_warnings(skeleton_render_math)

add_library(skeleton_render STATIC Renderer.cpp Shader.cpp RenderTarget.cpp GlCheck.cpp LabelPass.cpp
            ${shader_cpp})
add_library(skeleton::render ALIAS skeleton_render)
target_link_libraries(skeleton_render PUBLIC skeleton_render_math skeleton_glad)
skeleton_warnings(skeleton_render)
