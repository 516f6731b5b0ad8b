#include "app/Picking.h"
#include "render/Labels.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <limits>

namespace skel::app {

namespace {

struct ViewFrame {
    glm::mat4 modelView;
    float focal;  // pixels per unit at distance 1 from the eye
    glm::vec2 centre;
};

ViewFrame viewFrame(const PickInput& in) {
    ViewFrame f;
    const bool ortho = in.view.orthographic;
    f.modelView =
        render::Camera::view(ortho) * render::modelMatrix(in.view, in.pivot) * in.fit.matrix;
    f.focal = 0.5f * in.framebufferSize.y /
              std::tan(glm::radians(render::Camera::fovYDegrees(ortho)) * 0.5f);
    f.centre = in.framebufferSize * 0.5f;
    return f;
}

}  // namespace

glm::vec3 projectToScreen(const PickInput& in, const glm::vec3& world) {
    return render::projectToPixels(in.view, in.fit, in.pivot, in.framebufferSize, world);
}

glm::vec3 pointUnderCursor(const PickInput& in, glm::vec2 cursor, const glm::vec3& world) {
    const ViewFrame f = viewFrame(in);
    const float depth = std::max(-(f.modelView * glm::vec4(world, 1.0f)).z, render::Camera::kNear);
    const glm::vec3 v((cursor.x - f.centre.x) / f.focal * depth,
                      (f.centre.y - cursor.y) / f.focal * depth, -depth);
    return glm::vec3(glm::inverse(f.modelView) * glm::vec4(v, 1.0f));
}

int pickJoint(const PickInput& in, glm::vec2 cursor) {
    const ViewFrame f = viewFrame(in);
    // The ray, in view space: from the eye (origin) through the pixel.
    const glm::vec3 dir = glm::normalize(
        glm::vec3((cursor.x - f.centre.x) / f.focal, (f.centre.y - cursor.y) / f.focal, -1.0f));
    const float radius = in.jointRadius * in.view.zoom;
    int best = -1;
    float bestT = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < in.jointCount; ++i) {
        if (in.skip && in.skip[i]) {
            continue;
        }
        const glm::vec3 c(f.modelView * in.joints[i][3]);
        const float depth = -c.z;
        if (depth <= render::Camera::kNear) {
            continue;
        }
        const float r = std::max(radius, kMinHitPixels * depth / f.focal);
        // Ray-sphere: |t*dir - c|^2 = r^2.
        const float b = glm::dot(dir, c);
        const float disc = b * b - (glm::dot(c, c) - r * r);
        if (disc < 0.0f) {
            continue;
        }
        const float t = b - std::sqrt(disc);
        if (t > 0.0f && t < bestT) {
            bestT = t;
            best = static_cast<int>(i);
        }
    }
    return best;
}

}  // namespace skel::app
