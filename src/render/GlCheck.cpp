#include "render/GlCheck.h"

#include <cstdio>

#include "render/Gl.h"

namespace skel::render {

#ifndef NDEBUG
void checkGl(const char* where) {
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
        std::fprintf(stderr, "GL error 0x%04X after %s\n", e, where);
    }
}
#endif

}  // namespace skel::render
