#include "app/Screenshot.h"

#include <cstdint>
#include <cstring>
#include <ctime>
#include <iostream>
#include <vector>

#include "app/Terminal.h"
#include "render/Gl.h"

namespace skel::app {

void writeScreenshot(const std::string& dir, int number, const Image& image) {
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    const std::string path = dir + "/skeleton-" + stamp + "-" + std::to_string(number) + ".png";
    Diagnostic diag;
    if (writePng(path, image, diag)) {
        say("screenshot: " + path + "\n");
    } else {
        std::cerr << diag.str() << '\n';
    }
}

Image readBackBuffer(const PixelRect& v) {
    Image image{v.width, v.height, {}};
    const std::size_t row = static_cast<std::size_t>(v.width) * 4;
    std::vector<std::uint8_t> pixels(row * static_cast<std::size_t>(v.height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(v.x, v.y, v.width, v.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    image.rgba.resize(pixels.size());
    for (int y = 0; y < v.height; ++y) {
        std::memcpy(image.rgba.data() + row * static_cast<std::size_t>(y),
                    pixels.data() + row * static_cast<std::size_t>(v.height - 1 - y), row);
    }
    return image;
}

}  // namespace skel::app
