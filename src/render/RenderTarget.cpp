#include "render/RenderTarget.h"

#include <algorithm>
#include <cstring>

#include "render/GlCheck.h"

namespace skel::render {

RenderTarget::~RenderTarget() {
    release();
}

void RenderTarget::release() {
    glDeleteFramebuffers(1, &m_msaaFbo);
    glDeleteFramebuffers(1, &m_resolveFbo);
    glDeleteRenderbuffers(1, &m_msaaColor);
    glDeleteRenderbuffers(1, &m_msaaDepth);
    glDeleteRenderbuffers(1, &m_resolveColor);
    m_msaaFbo = m_resolveFbo = m_msaaColor = m_msaaDepth = m_resolveColor = 0;
    m_width = m_height = 0;
}

bool RenderTarget::resize(int width, int height, std::string* error) {
    if (width == m_width && height == m_height && m_msaaFbo) {
        return true;
    }
    release();
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    m_samples = std::clamp(static_cast<int>(maxSamples), 0, kWantedSamples);

    glGenRenderbuffers(1, &m_msaaColor);
    glBindRenderbuffer(GL_RENDERBUFFER, m_msaaColor);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, m_samples, GL_RGBA8, width, height);
    glGenRenderbuffers(1, &m_msaaDepth);
    glBindRenderbuffer(GL_RENDERBUFFER, m_msaaDepth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, m_samples, GL_DEPTH_COMPONENT24, width,
                                     height);
    glGenFramebuffers(1, &m_msaaFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, m_msaaFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_msaaColor);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_msaaDepth);
    const GLenum msaaStatus = glCheckFramebufferStatus(GL_FRAMEBUFFER);

    glGenRenderbuffers(1, &m_resolveColor);
    glBindRenderbuffer(GL_RENDERBUFFER, m_resolveColor);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glGenFramebuffers(1, &m_resolveFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, m_resolveFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              m_resolveColor);
    const GLenum resolveStatus = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    checkGl("RenderTarget::resize");

    if (msaaStatus != GL_FRAMEBUFFER_COMPLETE || resolveStatus != GL_FRAMEBUFFER_COMPLETE) {
        if (error) {
            *error = "cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                     " framebuffer (status 0x" + std::to_string(msaaStatus) + ")";
        }
        release();
        return false;
    }
    m_width = width;
    m_height = height;
    return true;
}

void RenderTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, m_msaaFbo);
    glViewport(0, 0, m_width, m_height);
}

void RenderTarget::resolveTo(GLuint target) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_msaaFbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    glBlitFramebuffer(0, 0, m_width, m_height, 0, 0, m_width, m_height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    checkGl("RenderTarget::resolveTo");
}

std::vector<std::uint8_t> RenderTarget::readPixels() const {
    resolveTo(m_resolveFbo);
    const std::size_t row = static_cast<std::size_t>(m_width) * 4;
    std::vector<std::uint8_t> pixels(row * static_cast<std::size_t>(m_height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_resolveFbo);
    glReadPixels(0, 0, m_width, m_height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    checkGl("RenderTarget::readPixels");
    // GL's rows run bottom to top; images run top to bottom.
    std::vector<std::uint8_t> line(row);
    for (int y = 0; y < m_height / 2; ++y) {
        std::uint8_t* a = pixels.data() + row * static_cast<std::size_t>(y);
        std::uint8_t* b = pixels.data() + row * static_cast<std::size_t>(m_height - 1 - y);
        std::memcpy(line.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, line.data(), row);
    }
    return pixels;
}

}  // namespace skel::render
