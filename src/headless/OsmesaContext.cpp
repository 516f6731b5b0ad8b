#include "headless/OsmesaContext.h"

#include <dlfcn.h>

// clang-format off
#include "render/Gl.h"  // glad before any other GL header
#include <GL/osmesa.h>
// clang-format on

namespace skel::headless {

namespace {

// The four OSMesa entry points this file uses, from libOSMesa opened at run
// time (see CMakeLists.txt for why it is not linked).
struct OsmesaApi {
    decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext = nullptr;
    std::string error;  // Why it could not be opened; empty when it was.
};

template <class F>
void bind(void* library, const char* name, F& f, std::string& error) {
    f = reinterpret_cast<F>(::dlsym(library, name));
    if (!f && error.empty()) {
        error = std::string(SKELETON_OSMESA_SONAME) + " has no " + name;
    }
}

// Opened once, on first use, and never closed: Mesa's threads and exit
// handlers outlive any one context.
const OsmesaApi& osmesa() {
    static const OsmesaApi api = [] {
        OsmesaApi a;
        void* library = ::dlopen(SKELETON_OSMESA_SONAME, RTLD_LAZY | RTLD_LOCAL);
        if (!library) {
            const char* why = ::dlerror();
            a.error = std::string("cannot load OSMesa (") + (why ? why : SKELETON_OSMESA_SONAME) +
                      "); install libosmesa6";
            return a;
        }
        bind(library, "OSMesaCreateContextAttribs", a.createContextAttribs, a.error);
        bind(library, "OSMesaMakeCurrent", a.makeCurrent, a.error);
        bind(library, "OSMesaGetProcAddress", a.getProcAddress, a.error);
        bind(library, "OSMesaDestroyContext", a.destroyContext, a.error);
        return a;
    }();
    return api;
}

GLADapiproc loadProc(const char* name) {
    return reinterpret_cast<GLADapiproc>(osmesa().getProcAddress(name));
}

}  // namespace

OsmesaContext::~OsmesaContext() {
    if (m_context) {
        osmesa().destroyContext(static_cast<OSMesaContext>(m_context));
    }
}

bool OsmesaContext::create(std::string* error) {
    const OsmesaApi& api = osmesa();
    if (!api.error.empty()) {
        if (error) {
            *error = api.error;
        }
        return false;
    }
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
    OSMesaContext ctx = api.createContextAttribs(attribs, nullptr);
    if (!ctx) {
        if (error) {
            *error = "cannot create an OpenGL 3.3 core context with OSMesa";
        }
        return false;
    }
    m_context = ctx;
    // Frames are drawn into framebuffer objects; the default one is a stub.
    if (!api.makeCurrent(ctx, m_pixel, GL_UNSIGNED_BYTE, 1, 1)) {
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
