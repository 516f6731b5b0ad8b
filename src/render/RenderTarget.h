// RenderTarget: the multisampled framebuffer every frame is drawn into, in the
// window and headless alike, so both paths sample pixels the same way. The
// result is resolved into the window's back buffer, or read back as pixels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/Gl.h"
#include "render/Shader.h"

namespace skel::render {

class RenderTarget {
  public:
    static constexpr int kWantedSamples = 4;

    RenderTarget() = default;
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;
    ~RenderTarget();

    // (Re)allocates for a width x height frame; a no-op when the size is the
    // same. Uses 4x MSAA, or the most the context offers (at least one
    // sample: the colour is a multisample texture either way).
    bool resize(int width, int height, std::string* error);

    // Binds the multisampled framebuffer and sets the viewport to all of it.
    void bind() const;

    // Resolves the frame into framebuffer `target` (0: the window's back
    // buffer) with its bottom left corner at pixel (x, y). The target is left
    // bound, with a viewport of the frame's size there and depth test, face
    // culling and blending off.
    void resolveTo(GLuint target, int x = 0, int y = 0) const;

    // Resolves and reads the frame back: RGBA8, rows top to bottom.
    std::vector<std::uint8_t> readPixels() const;

    int width() const { return m_width; }
    int height() const { return m_height; }
    int samples() const { return m_samples; }

  private:
    void release();
    bool buildResolve(std::string* error);

    int m_width = 0, m_height = 0, m_samples = 0;
    GLuint m_msaaFbo = 0, m_msaaColor = 0, m_msaaDepth = 0;
    GLuint m_resolveFbo = 0, m_resolveColor = 0;
    ShaderProgram m_resolveProgram;  // Built on the first resize, kept across sizes.
    int m_resolveSamples = 0;        // The sample count it was built for.
    GLuint m_resolveVao = 0;
};

}  // namespace skel::render
