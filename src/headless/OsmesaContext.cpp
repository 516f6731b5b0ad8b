#include "headless/OsmesaContext.h"

// clang-format off
#include "render/Gl.h"  // glad before any other GL header
#include <GL/osmesa.h>
// clang-format on

namespace skel::headless {

namespace {

GLADapiproc loadProc(const char* name) {
    return reinterpret_cast<GLADapiproc>(OSMesaGetProcAddress(name));
}

}  // namespace

OsmesaContext::~OsmesaContext() {
    if (m_context) {
        OSMesaDestroyContext(static_cast<OSMesaContext>(m_context));
    }
}

bool OsmesaContext::create(std::string* error) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) {
        if (error) {
            *error = "cannot create an OpenGL 3.3 core context with OSMesa";
        }
        return false;
    }
    m_context = ctx;
    // Frames are drawn into framebuffer objects; the default one is a stub.
    if (!OSMesaMakeCurrent(ctx, m_pixel, GL_UNSIGNED_BYTE, 1, 1)) {
        if (error) {
            *error = "cannot make the OSMesa context current";
        }
        return false;
    }
    if (!gladLoadGL(loadProc)) {
        if (error) {
            *error = "cannot load OpenGL 3.3 core entry points from OSMesa";
        }
        return false;
    }
    return true;
}

}  // namespace skel::headless
