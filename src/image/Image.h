// Image: an RGBA8 picture (rows top to bottom) and PNG files.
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

// PNG encoding, chosen by measurement on an 800x600 render (mostly flat
// background, anti-aliased edges), in ms and KB:
//                                  RGBA          RGB (opaque)
//   stb's own deflate, any level   18  / 42      -
//   zlib level 1, no row filter     4.5 / 35      2.3 / 28
//   zlib level 1, filter "up"       9.8 / 31      2.6 / 26
//   zlib level 6, filter "up"      12.6 / 22      5.0 / 19
//   zlib level 1, best filter/row  20   / 31     10.6 / 26
// So stb's PNG writer is given zlib's deflate (stb's ignores the level: its
// files came out the same at every one), opaque images are written as RGB,
// and every row uses the "up" filter at zlib level 1: nearly the fastest,
// and smaller than stb's own at any setting. Level 6 would save a quarter of
// the bytes for twice the time.
inline constexpr int kPngCompressionLevel = 1;
inline constexpr int kPngRowFilter = 2;  // "Up": the difference from the row above.

// Writes a PNG by skel::writeFileAtomically's rules (Files.h): atomically
// to a file, through a symlink, to standard output for "-"; a failure leaves
// any old file as it was and names the path and the reason.
bool writePng(const std::string& path, const Image& image, Diagnostic& diag);

// Reads a PNG (or any format stb_image reads) as RGBA8.
bool readPng(const std::string& path, Image& image, Diagnostic& diag);

}  // namespace skel
