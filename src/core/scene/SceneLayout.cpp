// layoutPlacements (Scene.h): overlay, row and grid.
#include <algorithm>
#include <cmath>

#include "skeleton/scene/Scene.h"

namespace skel {

namespace {

struct Ground {
    int depth = 2;         // The ground's second axis: z for y up, y for z up.
    float behind = -1.0f;  // The sign of "away from the default camera" along it.
};

Ground groundFor(int up) {
    return up == 2 ? Ground{1, 1.0f} : Ground{2, -1.0f};
}

// kLayoutMargin times the largest horizontal side of any box, or 1.
float marginFor(const std::vector<Bounds>& boxes, const Ground& g) {
    float side = 0.0f;
    for (const Bounds& b : boxes) {
        const glm::vec3 s = b.size();
        side = std::max({side, s.x, s[g.depth]});
    }
    return side > 0.0f && std::isfinite(side) ? kLayoutMargin * side : 1.0f;
}

void row(const std::vector<Bounds>& boxes, const Ground& g, float margin,
         std::vector<glm::vec3>& out) {
    float right = boxes[0].max.x;
    const float depthCentre = boxes[0].center()[g.depth];
    for (std::size_t i = 1; i < boxes.size(); ++i) {
        const Bounds& b = boxes[i];
        if (b.empty()) {
            continue;
        }
        out[i].x = right + margin - b.min.x;
        out[i][g.depth] = depthCentre - b.center()[g.depth];
        right = b.max.x + out[i].x;
    }
}

void grid(const std::vector<Bounds>& boxes, const Ground& g, float margin,
          std::vector<glm::vec3>& out) {
    std::size_t columns = 1;
    while (columns * columns < boxes.size()) {
        ++columns;  // ceil(sqrt(n)), exactly.
    }
    float width = 0.0f;
    float depth = 0.0f;
    for (const Bounds& b : boxes) {
        width = std::max(width, b.size().x);
        depth = std::max(depth, b.size()[g.depth]);
    }
    const float pitchX = width + margin;
    const float pitchDepth = depth + margin;
    // Each box's near-left corner at its cell's: the first box's, moved.
    const float left = boxes[0].min.x;
    const float near = g.behind < 0.0f ? boxes[0].max[g.depth] : boxes[0].min[g.depth];
    for (std::size_t i = 1; i < boxes.size(); ++i) {
        const Bounds& b = boxes[i];
        if (b.empty()) {
            continue;
        }
        const auto column = static_cast<float>(i % columns);
        const auto rowIndex = static_cast<float>(i / columns);
        const float boxNear = g.behind < 0.0f ? b.max[g.depth] : b.min[g.depth];
        out[i].x = left + column * pitchX - b.min.x;
        out[i][g.depth] = near + g.behind * rowIndex * pitchDepth - boxNear;
    }
}

}  // namespace

std::vector<glm::vec3> layoutPlacements(const std::vector<Bounds>& boxes, SceneLayout layout,
                                        int up) {
    std::vector<glm::vec3> out(boxes.size(), glm::vec3(0.0f));
    if (boxes.size() < 2 || layout == SceneLayout::kOverlay || boxes[0].empty()) {
        return out;
    }
    const Ground g = groundFor(up);
    const float margin = marginFor(boxes, g);
    if (layout == SceneLayout::kRow) {
        row(boxes, g, margin, out);
    } else {
        grid(boxes, g, margin, out);
    }
    return out;
}

}  // namespace skel
