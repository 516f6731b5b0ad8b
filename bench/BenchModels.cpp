#include "BenchModels.h"

#include <cmath>
#include <cstdio>

namespace skelbench {

namespace {
const int kParents[13] = {-1, 0, 1, 2, 3, 4, 2, 6, 7, 0, 9, 0, 11};
const float kOffsets[13][3] = {{0, 0, 0},           {0, -0.12f, 0},      {0, -0.26f, 0},
                               {-0.08f, -0.02f, 0}, {0, -0.22f, 0.015f}, {0, -0.22f, -0.015f},
                               {0.08f, -0.02f, 0},  {0, -0.22f, 0.015f}, {0, -0.22f, -0.015f},
                               {-0.15f, -0.13f, 0}, {-0.05f, -0.34f, 0}, {0.15f, -0.13f, 0},
                               {0.05f, -0.34f, 0}};

void line(std::string& out, float x, float y, float z, int parent) {
    char buf[96];
    const int n = std::snprintf(buf, sizeof buf, "%.4g %.4g %.4g %d\n", x, y, z, parent);
    out.append(buf, static_cast<std::size_t>(n));
}
}  // namespace

std::string humanCrowd(int figures) {
    std::string text;
    text.reserve(static_cast<std::size_t>(figures) * 13 * 26 + 32);
    line(text, 0, 0, 0.5f, -1);
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(figures))));
    const float scale = 1.0f / static_cast<float>(side);
    for (int f = 0; f < figures; ++f) {
        const int base = 1 + f * 13;
        const float gx =
            (static_cast<float>(f % side) + 0.5f) * 1.6f / static_cast<float>(side) - 0.8f;
        const float gy =
            (static_cast<float>(f / side) + 0.5f) * 1.2f / static_cast<float>(side) - 0.6f;
        for (int k = 0; k < 13; ++k) {
            if (kParents[k] < 0) {
                line(text, gx, gy + 0.5f * scale, 0, 0);
            } else {
                line(text, kOffsets[k][0] * scale, kOffsets[k][1] * scale, kOffsets[k][2] * scale,
                     base + kParents[k]);
            }
        }
    }
    return text;
}

std::string star(int n) {
    std::string text;
    line(text, 0, 0, 0, -1);
    for (int i = 1; i < n; ++i) {
        const float a = static_cast<float>(i) * 0.001f;
        line(text, 0.5f * std::cos(a), 0.5f * std::sin(a), 0, 0);
    }
    return text;
}

std::string chain(int n) {
    std::string text;
    line(text, 0, 0, 0, -1);
    for (int i = 1; i < n; ++i) {
        line(text, 0.0001f, 0.0001f, 0, i - 1);
    }
    return text;
}

}  // namespace skelbench
