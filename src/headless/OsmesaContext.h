// OsmesaContext: an OpenGL 3.3 core context with no window or display, from
// Mesa's off-screen interface (llvmpipe). glad is loaded from it.
#pragma once

#include <string>

namespace skel::headless {

class OsmesaContext {
  public:
    OsmesaContext() = default;
    OsmesaContext(const OsmesaContext&) = delete;
    OsmesaContext& operator=(const OsmesaContext&) = delete;
    ~OsmesaContext();

    // Creates the context, makes it current and loads GL through glad.
    bool create(std::string* error);

  private:
    void* m_context = nullptr;      // OSMesaContext
    unsigned char m_pixel[4] = {};  // The unused default framebuffer (1x1).
};

}  // namespace skel::headless
