#include "render/Lines.h"

#include <algorithm>
#include <cmath>

namespace skel::render {

namespace {
const glm::vec3 kRed(0.85f, 0.2f, 0.2f), kGreen(0.2f, 0.7f, 0.2f), kBlue(0.25f, 0.35f, 0.9f);
const glm::vec3 kGridColor(0.78f, 0.78f, 0.78f);
}  // namespace

void appendGrid(LineList& out, glm::vec3 centre, float height, int cells, float spacing, int up) {
    // The two axes across the ground: x and z under y, x and y under z.
    const int a = 0, b = up == 2 ? 1 : 2;
    const float half = 0.5f * static_cast<float>(cells) * spacing;
    const auto point = [&](float u, float v) {
        glm::vec3 p(0.0f);
        p[a] = centre[a] + u;
        p[b] = centre[b] + v;
        p[up == 2 ? 2 : 1] = height;
        return LineVertex{p, kGridColor};
    };
    for (int i = 0; i <= cells; ++i) {
        const float o = -half + static_cast<float>(i) * spacing;
        out.push_back(point(o, -half));
        out.push_back(point(o, half));
        out.push_back(point(-half, o));
        out.push_back(point(half, o));
    }
}

Ground groundUnder(const Bounds& clip, const Bounds& now, float fitScale, int up) {
    const auto largestSide = [](const Bounds& b) {
        const glm::vec3 s = b.size();
        return std::max({s.x, s.y, s.z});
    };
    Ground g;
    g.up = up;
    g.scale = fitScale;
    g.height = std::min(clip.empty() ? 0.0f : clip.min[up], now.empty() ? 0.0f : now.min[up]);
    g.extent = std::max(largestSide(clip), largestSide(now));
    return g;
}

void appendGround(LineList& out, const Ground& ground, const glm::vec3& centre) {
    const float spacing = 0.1f / ground.scale;
    if (!(spacing > 0.0f) || !std::isfinite(spacing)) {
        return;
    }
    const int cells =
        std::clamp(2 * static_cast<int>(std::ceil(ground.extent / spacing)) + 4, 20, 400);
    glm::vec3 snapped = centre;
    for (int k = 0; k < 3; ++k) {
        snapped[k] = std::round(snapped[k] / spacing) * spacing;
    }
    const float lift = 0.02f * spacing;  // Just under the feet, never through them.
    appendGrid(out, snapped, ground.height - lift, cells - cells % 2, spacing, ground.up);
}

void appendAxes(LineList& out, float length) {
    out.push_back({{0, 0, 0}, kRed});
    out.push_back({{length, 0, 0}, kRed});
    out.push_back({{0, 0, 0}, kGreen});
    out.push_back({{0, length, 0}, kGreen});
    out.push_back({{0, 0, 0}, kBlue});
    out.push_back({{0, 0, length}, kBlue});
}

void appendJointAxes(LineList& out, const glm::mat4* joints, std::size_t count, float length) {
    out.reserve(out.size() + count * 6);
    for (std::size_t i = 0; i < count; ++i) {
        const glm::mat4& m = joints[i];
        const glm::vec3 o(m[3]);
        const glm::vec3 colors[3] = {kRed, kGreen, kBlue};
        for (int a = 0; a < 3; ++a) {
            out.push_back({o, colors[a]});
            out.push_back({o + glm::vec3(m[a]) * length, colors[a]});
        }
    }
}

}  // namespace skel::render
