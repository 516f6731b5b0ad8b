// Picking: which joint is under the cursor. A ray from the eye through the
// pixel is tested against every joint's sphere in view space; each sphere's
// radius is at least kMinHitPixels on screen, so small joints stay easy to
// hit, and the nearest hit along the ray wins (a joint in front hides the
// ones behind it). Pure math: tested without a window.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "render/Camera.h"

namespace skel::app {

inline constexpr float kMinHitPixels = 6.0f;

struct PickInput {
    const glm::mat4* joints = nullptr;  // jointMatList
    std::size_t jointCount = 0;
    render::ViewState view;
    render::Fit fit;  // The model's fit (render::fitFor); pivot is after it.
    glm::vec3 pivot{0.0f};
    glm::vec2 framebufferSize{800.0f, 600.0f};
    float jointRadius = 0.02f;
    // Joints never hit when nonzero (End Sites, which cannot turn); may be null.
    const std::uint8_t* skip = nullptr;
};

// The joint hit at `cursor` (framebuffer pixels, y down), or -1.
int pickJoint(const PickInput& in, glm::vec2 cursor);

// Where a world point lands in the framebuffer (pixels, y down); z is the
// distance in front of the eye (negative: behind it).
glm::vec3 projectToScreen(const PickInput& in, const glm::vec3& world);

// The world point under `cursor` (framebuffer pixels, y down) on the plane
// facing the camera through `world`: where a point dragged from `world`
// follows the cursor. projectToScreen of it is the cursor.
glm::vec3 pointUnderCursor(const PickInput& in, glm::vec2 cursor, const glm::vec3& world);

}  // namespace skel::app
