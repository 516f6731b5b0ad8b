// The render target's resolve (a shader, not glBlitFramebuffer) against the
// driver's own blit resolve of the same multisampled frames.
#include "render/RenderTarget.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <vector>

#include "SharedRenderer.h"
#include "render/Shader.h"

using skel::render::RenderTarget;
using skel::render::ShaderProgram;

namespace {

constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec2 a_position;
void main() { gl_Position = vec4(a_position, 0.0, 1.0); })";
constexpr const char* kFragment = R"(#version 330 core
uniform vec4 u_color;
out vec4 o_color;
void main() { o_color = u_color; })";

// What glBlitFramebuffer makes of the multisampled frame: RGBA8, rows top to
// bottom, as readPixels returns them.
std::vector<std::uint8_t> blitResolve(const RenderTarget& target) {
    const int w = target.width(), h = target.height();
    target.bind();
    GLint msaa = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &msaa);
    GLuint color = 0, fbo = 0;
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(msaa));
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    std::vector<std::uint8_t> bottomUp(static_cast<std::size_t>(w) * h * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &color);
    std::vector<std::uint8_t> topDown(bottomUp.size());
    const std::size_t row = static_cast<std::size_t>(w) * 4;
    for (int y = 0; y < h; ++y) {
        std::copy_n(bottomUp.begin() + static_cast<std::ptrdiff_t>(row * (h - 1 - y)), row,
                    topDown.begin() + static_cast<std::ptrdiff_t>(row * y));
    }
    return topDown;
}

}  // namespace

TEST(RenderTarget, ResolveIsTheMeanOfEachPixelsSamplesAsTheBlitIs) {
    skeltest::sharedRenderer();  // Makes a context current.
    RenderTarget target;
    std::string error;
    ASSERT_TRUE(target.resize(97, 61, &error)) << error;
    ASSERT_EQ(target.samples(), RenderTarget::kWantedSamples) << "llvmpipe offers 4x";

    ShaderProgram flat;
    ASSERT_TRUE(flat.build(kVertex, kFragment, &error)) << error;
    GLuint vao = 0, vbo = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);

    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0.0f, 1.0f);
    for (int frame = 0; frame < 12; ++frame) {
        target.bind();
        glDisable(GL_DEPTH_TEST);
        glClearColor(c(rng), c(rng), c(rng), 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(flat.id());
        glBindVertexArray(vao);
        for (int t = 0; t < 6; ++t) {
            const float corners[6] = {u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)};
            glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STREAM_DRAW);
            glUniform4f(flat.uniform("u_color"), c(rng), c(rng), c(rng), 1.0f);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
        const std::vector<std::uint8_t> ours = target.readPixels();
        const std::vector<std::uint8_t> blit = blitResolve(target);
        ASSERT_EQ(ours.size(), blit.size());
        int unequal = 0, worst = 0;
        for (std::size_t i = 0; i < ours.size(); ++i) {
            const int d = std::abs(int(ours[i]) - int(blit[i]));
            unequal += d != 0;
            worst = std::max(worst, d);
        }
        EXPECT_LE(worst, 1) << "frame " << frame << ": rounding at most";
        EXPECT_LE(unequal, int(ours.size()) / 100) << "frame " << frame;
    }
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    glUseProgram(0);
}
