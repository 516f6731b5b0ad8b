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

// PNG encoding, chosen by measurement on an 800x600 render (mostly flat
// background, anti-aliased edges):
// - zlib level 1, the fastest that still compresses; stb's default 8 costs
//   ~15 ms more for under 1% smaller files.
// - PNG row filter 0 (none) for every row. By default stb tries all five
//   filters on each row and keeps the best, which doubles the encoding time
//   (~46 -> ~24 ms) to save ~7% of the file (41 vs 38 KB).
inline constexpr int kPngCompressionLevel = 1;
inline constexpr int kPngRowFilter = 0;

// Writes a PNG atomically (temporary file, then rename): a failure leaves any
// old file as it was and names the path and the reason.
bool writePng(const std::string& path, const Image& image, Diagnostic& diag);

// Reads a PNG (or any format stb_image reads) as RGBA8.
bool readPng(const std::string& path, Image& image, Diagnostic& diag);

}  // namespace skel
