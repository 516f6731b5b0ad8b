#include "render/Trails.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace skel::render {

namespace {

const glm::vec3 kPalette[] = {{0.85f, 0.15f, 0.6f}, {0.15f, 0.4f, 0.9f},   {0.95f, 0.5f, 0.05f},
                              {0.1f, 0.6f, 0.5f},   {0.55f, 0.25f, 0.85f}, {0.6f, 0.45f, 0.1f}};

const glm::vec3 kLeftFoot(0.85f, 0.2f, 0.15f), kRightFoot(0.15f, 0.3f, 0.9f),
    kNamedFoot(0.1f, 0.6f, 0.2f);

}  // namespace

glm::vec3 trailColour(int k) {
    constexpr int n = static_cast<int>(sizeof kPalette / sizeof kPalette[0]);
    return kPalette[((k % n) + n) % n];
}

void appendTrail(LineList& out, const ClipPositions& positions, int joint, int current,
                 double window, const glm::vec3& colour, const glm::vec3& background) {
    if (joint < 0 || joint >= positions.joints || current < 0 || current >= positions.frames) {
        return;
    }
    int first = 0;
    int last = positions.frames - 1;
    if (window > 0.0 && positions.frameTime > 0.0) {
        const int reach = static_cast<int>(std::floor(window / positions.frameTime + 1e-9));
        first = std::max(first, current - reach);
        last = std::min(last, current + reach);
    }
    const int span = std::max(current - first, last - current);
    const auto tint = [&](int f) {
        const float age =
            span > 0 ? static_cast<float>(std::abs(f - current)) / static_cast<float>(span) : 0.0f;
        return colour + (background - colour) * (kTrailFade * age);
    };
    out.reserve(out.size() + 2 * static_cast<std::size_t>(last - first));
    for (int f = first; f < last; ++f) {
        // A segment takes the colour of its end nearer the current frame.
        const glm::vec3 c = tint(f < current ? f + 1 : f);
        out.push_back({positions.at(f, joint), c});
        out.push_back({positions.at(f + 1, joint), c});
    }
}

namespace {

// A ring of `segments` segments and, when `cross`, a cross, on the ground
// plane (axes a and b) at `centre`.
void appendRing(LineList& out, glm::vec3 centre, float radius, int a, int b, bool cross,
                const glm::vec3& colour) {
    constexpr int kSegments = 20;
    const auto at = [&](float angle, float r) {
        glm::vec3 p = centre;
        p[a] += r * std::cos(angle);
        p[b] += r * std::sin(angle);
        return LineVertex{p, colour};
    };
    constexpr float kTurn = 6.2831853f;
    for (int i = 0; i < kSegments; ++i) {
        out.push_back(at(kTurn * static_cast<float>(i) / kSegments, radius));
        out.push_back(at(kTurn * static_cast<float>(i + 1) / kSegments, radius));
    }
    if (cross) {
        for (int i = 0; i < 2; ++i) {
            const float angle = kTurn * (0.125f + 0.25f * static_cast<float>(i));
            out.push_back(at(angle, radius));
            out.push_back(at(angle + 0.5f * kTurn, radius));
        }
    }
}

}  // namespace

void appendFootprints(LineList& out, const ClipPositions& positions, const MotionStats& stats,
                      const Ground& ground, int current, const glm::vec3& background) {
    const int up = ground.up;
    const int a = 0, b = up == 2 ? 1 : 2;
    const float radius = 0.03f * static_cast<float>(stats.size);
    const float height = ground.height + 0.02f * (0.1f / ground.scale);  // Over the grid.
    for (const FootStats& foot : stats.feet) {
        const glm::vec3 base = foot.side > 0 ? kLeftFoot : foot.side < 0 ? kRightFoot : kNamedFoot;
        for (const ContactInterval& c : foot.contacts) {
            if (c.first < 0 || c.last >= positions.frames || foot.joint >= positions.joints) {
                continue;
            }
            glm::vec3 sum(0.0f);
            for (int f = c.first; f <= c.last; ++f) {
                sum += positions.at(f, foot.joint);
            }
            glm::vec3 centre = sum / static_cast<float>(c.last - c.first + 1);
            centre[up] = height;
            const bool now = current >= c.first && current <= c.last;
            const glm::vec3 colour = now ? base : base + (background - base) * 0.5f;
            appendRing(out, centre, radius, a, b, now, colour);
        }
    }
}

}  // namespace skel::render
