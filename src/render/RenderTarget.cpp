#include "render/RenderTarget.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "render/GlCheck.h"

namespace skel {
std::string_view shader_resolve_vert();
std::string_view shader_resolve_frag();
}  // namespace skel

namespace skel::render {

RenderTarget::~RenderTarget() {
    release();
    glDeleteVertexArrays(1, &m_resolveVao);
}

void RenderTarget::release() {
    glDeleteFramebuffers(1, &m_msaaFbo);
    glDeleteFramebuffers(1, &m_resolveFbo);
    glDeleteTextures(1, &m_msaaColor);
    glDeleteTextures(1, &m_msaaDepth);
    glDeleteRenderbuffers(1, &m_resolveColor);
    m_msaaFbo = m_resolveFbo = m_msaaColor = m_msaaDepth = m_resolveColor = 0;
    m_width = m_height = 0;
}

// The resolve program for m_samples samples, built once (the count is
// fixed by the context, so it never changes in practice).
bool RenderTarget::buildResolve(std::string* error) {
    if (m_resolveProgram.id() && m_resolveSamples == m_samples) {
        return true;
    }
    std::string fragment(shader_resolve_frag());
    fragment.insert(fragment.find('\n') + 1, "#define SAMPLES " + std::to_string(m_samples) + "\n");
    if (!m_resolveProgram.build(shader_resolve_vert(), fragment, error)) {
        return false;
    }
    m_resolveSamples = m_samples;
    glUseProgram(m_resolveProgram.id());
    glUniform1i(m_resolveProgram.uniform("u_color"), 0);
    glUseProgram(0);
    if (!m_resolveVao) {
        glGenVertexArrays(1, &m_resolveVao);  // Core profile draws need one, even empty.
    }
    return true;
}

bool RenderTarget::resize(int width, int height, std::string* error) {
    if (width == m_width && height == m_height && m_msaaFbo) {
        return true;
    }
    release();
    // Both attachments are multisample textures: then they are sure to get
    // the same sample count, which a texture and a renderbuffer are not.
    GLint maxColorSamples = 0, maxDepthSamples = 0;
    glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &maxColorSamples);
    glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &maxDepthSamples);
    // A multisample texture has at least one sample; one is plain sampling.
    m_samples = std::clamp(std::min(maxColorSamples, maxDepthSamples), 1, kWantedSamples);
    if (!buildResolve(error)) {
        return false;
    }

    // The colour's samples are read by the resolve.
    glGenTextures(1, &m_msaaColor);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, m_msaaColor);
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, m_samples, GL_RGBA8, width, height, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glGenTextures(1, &m_msaaDepth);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, m_msaaDepth);
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, m_samples, GL_DEPTH_COMPONENT24, width,
                            height, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glGenFramebuffers(1, &m_msaaFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, m_msaaFbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                           m_msaaColor, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE,
                           m_msaaDepth, 0);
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
            char status[16];
            std::snprintf(status, sizeof status, "0x%04X",
                          msaaStatus != GL_FRAMEBUFFER_COMPLETE ? msaaStatus : resolveStatus);
            *error = "cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                     " framebuffer (status " + status + ")";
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

// A full-viewport triangle through resolve.frag rather than
// glBlitFramebuffer: the same mean of the samples, but llvmpipe builds its
// blit's shaders afresh in every process (about 55 ms of a 13-joint
// skeleton-cli render), while this program's come from Mesa's shader cache.
void RenderTarget::resolveTo(GLuint target, int x, int y) const {
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    glViewport(x, y, m_width, m_height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glUseProgram(m_resolveProgram.id());
    glUniform2i(m_resolveProgram.uniform("u_origin"), x, y);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, m_msaaColor);
    glBindVertexArray(m_resolveVao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glUseProgram(0);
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
