// Image: an RGBA8 picture (rows top to bottom) and PNG files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "skeleton/Diagnostic.h"

namespace skel {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

    const std::uint8_t* pixel(int x, int y) const {
        return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    }
};

// PNG compression: zlib level 1, the fastest that still compresses. The
// pictures are mostly flat background, so files stay small (an 800x600 render
// is about 38 KB). Measured: against stb's default level 8 it saves only ~5 ms
// of skeleton-cli render's ~256 ms; the rest is GL set-up.
inline constexpr int kPngCompressionLevel = 1;

// Writes a PNG atomically (temporary file, then rename): a failure leaves any
// old file as it was and names the path and the reason.
bool writePng(const std::string& path, const Image& image, Diagnostic& diag);

// Reads a PNG (or any format stb_image reads) as RGBA8.
bool readPng(const std::string& path, Image& image, Diagnostic& diag);

}  // namespace skel
