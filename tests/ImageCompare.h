// Image comparison for golden-image tests (headless and window alike).
//
// The rule: a pixel differs when any channel differs by more than
// kChannelTolerance, and two images match when at most kMaxDifferingFraction of
// their pixels differ. That absorbs rasteriser differences between Mesa
// versions and CPUs (a few edge pixels, rounding of a shade) and still fails
// on a joint turned by 5 degrees or a camera moved by a hair: tests/render
// proves both halves.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <string>

#include "image/Image.h"

namespace skeltest {

inline constexpr int kChannelTolerance = 40;
inline constexpr double kMaxDifferingFraction = 0.0005;  // 240 pixels of 800x600

struct Comparison {
    bool sameSize = false;
    std::size_t differing = 0;
    std::size_t total = 0;
    skel::Image diff;  // Differing pixels red over a faded copy of `actual`.

    bool matches() const {
        return sameSize &&
               static_cast<double>(differing) <= kMaxDifferingFraction * static_cast<double>(total);
    }
};

inline Comparison compareImages(const skel::Image& expected, const skel::Image& actual) {
    Comparison c;
    c.sameSize = expected.width == actual.width && expected.height == actual.height;
    if (!c.sameSize) {
        return c;
    }
    c.total = static_cast<std::size_t>(actual.width) * actual.height;
    c.diff = actual;
    for (std::size_t i = 0; i < c.total; ++i) {
        const std::uint8_t* e = &expected.rgba[i * 4];
        const std::uint8_t* a = &actual.rgba[i * 4];
        int worst = 0;
        for (int k = 0; k < 3; ++k) {
            worst = std::max(worst, std::abs(int(e[k]) - int(a[k])));
        }
        std::uint8_t* d = &c.diff.rgba[i * 4];
        if (worst > kChannelTolerance) {
            ++c.differing;
            d[0] = 255, d[1] = 0, d[2] = 0;
        } else {
            for (int k = 0; k < 3; ++k) {
                d[k] = static_cast<std::uint8_t>(191 + a[k] / 4);
            }
        }
        d[3] = 255;
    }
    return c;
}

}  // namespace skeltest
