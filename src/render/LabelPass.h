// LabelPass: the Renderer's last step, the labels' glyph quads (Labels.h)
// drawn over the picture with Dear ImGui's blending (source alpha over) and
// no depth test, so labels are above the figures, the ground and the
// trails. Needs a current GL 3.3 core context, as the Renderer does.
#pragma once

#include <cstddef>
#include <string>

#include "render/Gl.h"
#include "render/Labels.h"
#include "render/Shader.h"

namespace skel::render {

class LabelPass {
  public:
    LabelPass() = default;
    LabelPass(const LabelPass&) = delete;
    LabelPass& operator=(const LabelPass&) = delete;
    ~LabelPass();

    // Compiles the shaders and uploads labelFont()'s texture. False with the
    // shader log in *error when the driver refuses them.
    bool init(std::string* error);

    // Draws `count` glyphs, in pixels of a width x height picture, into the
    // bound framebuffer through the current viewport (which covers the
    // whole picture, or a tile of it moved as OffscreenRenderer moves it).
    // Leaves blending off and no program, array or texture bound.
    void draw(const GlyphQuad* glyphs, std::size_t count, int width, int height);

  private:
    ShaderProgram m_program;
    GLuint m_vao = 0, m_vbo = 0, m_texture = 0;
};

}  // namespace skel::render
