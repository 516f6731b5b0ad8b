// Image: an RGBA8 picture (rows top to bottom) and PNG files.
//
// writePng writes every image the same way for the same pixels (an opaque
// image as RGB), and readPng gives back exactly the pixels written.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "skeleton/formats/Diagnostic.h"

namespace skel {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

    const std::uint8_t* pixel(int x, int y) const {
        return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    }
};

// The PNG encoding: stb's writer with zlib's deflate at this level, every
// row with this filter (bench/NOTES.md has the measurements behind them).
inline constexpr int kPngCompressionLevel = 1;
inline constexpr int kPngRowFilter = 2;  // "Up": the difference from the row above.

// Writes a PNG by skel::writeFileAtomically's rules (Files.h): atomically
// to a file, through a symlink, to standard output for "-"; a failure leaves
// any old file as it was and names the path and the reason.
bool writePng(const std::string& path, const Image& image, Diagnostic& diag);

// Reads a PNG (or any format stb_image reads) as RGBA8.
bool readPng(const std::string& path, Image& image, Diagnostic& diag);

}  // namespace skel
