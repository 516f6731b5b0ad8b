#include "render/LabelPass.h"

#include <string_view>
#include <vector>

#include "render/GlCheck.h"

namespace skel {
std::string_view shader_label_vert();
std::string_view shader_label_frag();
}  // namespace skel

namespace skel::render {

namespace {

// One vertex of a glyph's two triangles.
struct GlyphVertex {
    float x, y, u, v;
    float r, g, b, a;
};

void appendQuad(const GlyphQuad& q, std::vector<GlyphVertex>& out) {
    const auto vertex = [&q](float x, float y, float u, float v) {
        return GlyphVertex{x, y, u, v, q.colour.r, q.colour.g, q.colour.b, q.colour.a};
    };
    const GlyphVertex a = vertex(q.lo.x, q.lo.y, q.uvLo.x, q.uvLo.y);
    const GlyphVertex b = vertex(q.hi.x, q.lo.y, q.uvHi.x, q.uvLo.y);
    const GlyphVertex c = vertex(q.hi.x, q.hi.y, q.uvHi.x, q.uvHi.y);
    const GlyphVertex d = vertex(q.lo.x, q.hi.y, q.uvLo.x, q.uvHi.y);
    out.insert(out.end(), {a, b, c, a, c, d});
}

}  // namespace

LabelPass::~LabelPass() {
    glDeleteVertexArrays(1, &m_vao);
    glDeleteBuffers(1, &m_vbo);
    glDeleteTextures(1, &m_texture);
}

bool LabelPass::init(std::string* error) {
    if (!m_program.build(shader_label_vert(), shader_label_frag(), error)) {
        return false;
    }
    const LabelFont& font = labelFont();
    glGenTextures(1, &m_texture);
    glBindTexture(GL_TEXTURE_2D, m_texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.width(), font.height(), 0, GL_RED, GL_UNSIGNED_BYTE,
                 font.pixels());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    // As Dear ImGui's OpenGL backend samples its font.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);

    glGenVertexArrays(1, &m_vao);
    glGenBuffers(1, &m_vbo);
    glBindVertexArray(m_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
    const auto stride = static_cast<GLsizei>(sizeof(GlyphVertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(GlyphVertex, u)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(GlyphVertex, r)));
    glBindVertexArray(0);
    checkGl("LabelPass::init");
    return true;
}

void LabelPass::draw(const GlyphQuad* glyphs, std::size_t count, int width, int height) {
    if (count == 0 || width <= 0 || height <= 0) {
        return;
    }
    std::vector<GlyphVertex> vertices;
    vertices.reserve(count * 6);
    for (std::size_t i = 0; i < count; ++i) {
        appendQuad(glyphs[i], vertices);
    }
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(m_program.id());
    glUniform2f(m_program.uniform("u_size"), static_cast<float>(width), static_cast<float>(height));
    glUniform1i(m_program.uniform("u_font"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, m_texture);
    glBindVertexArray(m_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GlyphVertex)),
                 vertices.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
    glDisable(GL_BLEND);
    checkGl("LabelPass::draw");
}

}  // namespace skel::render
