// Camera: the fixed eye of the assignment and the model transform that the
// window's mouse controls change. Pure GLM, so a headless run can reproduce any
// window view from the same ViewState.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string_view>

#include "skeleton/model/Bounds.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel::render {

// The assignment's camera: at (0, 0, 2.5) looking at the origin, up +y, with a
// 45 degree vertical field of view. The near and far planes bracket the scene
// (|model| ~ 1 unit at 2.5 away) tightly enough for 24-bit depth to resolve
// joints a hundredth of a unit apart.
struct Camera {
    static constexpr float kEyeZ = 2.5f;
    static constexpr float kFovYDegrees = 45.0f;
    static constexpr float kNear = 0.05f;
    static constexpr float kFar = 50.0f;

    static glm::mat4 view();
    static glm::mat4 projection(float aspect);

    // The orthographic lens: the same view from kOrthoDistance times as far
    // with a field as many times narrower, so the pivot's plane is framed
    // exactly as before and a figure a unit deep changes its size by under
    // 1% front to back (the ray-cast joints and bones need an eye at a
    // point). Near and far bracket the same scene.
    static constexpr float kOrthoDistance = 100.0f;
    static float eyeZ(bool orthographic);
    static float fovYDegrees(bool orthographic);
    static glm::mat4 view(bool orthographic);
    static glm::mat4 projection(float aspect, bool orthographic);
};

// What the mouse changes: a rotation and a uniform scale about the pivot (the
// skeleton's root joint), then a translation in screen space (view units).
struct ViewState {
    // The zooms the window's wheel reaches and skeleton-cli accepts. At 50
    // the root's sphere already fills an 800x600 view; at about 100 the
    // bones' tubes, each ray-cast on one quad, draw wrongly, and further in
    // the camera is inside the joints.
    static constexpr float kMinZoom = 0.02f;
    static constexpr float kMaxZoom = 50.0f;

    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec2 pan{0.0f, 0.0f};
    float zoom = 1.0f;
    bool orthographic = false;  // Camera's orthographic lens instead of its perspective.

    bool operator==(const ViewState& o) const {
        return rotation == o.rotation && pan == o.pan && zoom == o.zoom &&
               orthographic == o.orthographic;
    }
};

// The camera presets, as Blender's keypad 1, 3 and 7: the figure seen from
// the front (the view at load), from its right side (turned -90 degrees
// about the up axis: --rotate 0,-90,0) and from above (turned 90 degrees
// about x: --rotate 90,0,0). The figure's front, right and up are those of
// the fit (a Z-up figure is already stood up).
enum class ViewPreset { kFront, kSide, kTop };

// The preset's view: its rotation, no pan, zoom 1, the lens given.
ViewState presetView(ViewPreset preset, bool orthographic);
// "front", "side", "top"; false for another name.
bool viewPresetFromName(std::string_view name, ViewPreset& out);

// Where a figure's own units and up axis meet the assignment's view: the fit
// matrix maps model space into the space the camera frames, `scale` is the
// factor it scales by. The identity for a .skel model.
struct Fit {
    glm::mat4 matrix{1.0f};
    float scale = 1.0f;
};

enum class UpAxis { kY, kZ };

// The fit that shows a figure `size` units large as large as the assignment's
// human (0.84 units tall, its box centred at (0, -0.18, 0.5)): `up` becomes
// +y, `size` becomes 0.84 and `centre` the human's centre. The identity for
// a size that is not positive and finite.
Fit fitToAssignmentFigure(float size, const glm::vec3& centre, UpAxis up);

// The fit a model is drawn with: the identity for .skel. A BVH figure is
// sized by the largest side of its box in the clip's first frame (the rest
// pose without a clip): rest poses in the wild may lie along an axis or
// leave the hips far from the root, as Bandai-Namco's do, and a figure
// stands, walks or spreads its arms to about its height. A first frame that
// is one point (joints that coincide, as in some glTF skins) is sized by the
// whole clip's box instead, and a figure that is one point in every frame
// as one unit, so it is always in the picture. It is centred on
// its current pose across the up axis and on its whole clip's box along it,
// so that a sequence of frames follows the figure and keeps the ground still.
Fit fitFor(const SkeletalModel& model, UpAxis up);
// The same with the clip's box (skel::clipBounds) already known: a sequence
// of frames measures it once.
Fit fitFor(const SkeletalModel& model, UpAxis up, const skel::Bounds& clip);

// The model matrix: T(pan) * T(pivot) * R * S(zoom) * T(-pivot).
glm::mat4 modelMatrix(const ViewState& view, const glm::vec3& pivot);

// A view from Euler angles in degrees (R = Rz * Ry * Rx, as poses use) and a zoom.
ViewState viewFromEuler(const glm::vec3& degrees, float zoom);

// How many pixels one world unit at the pivot's depth covers on a viewport
// `heightPx` tall, after the view's zoom (used to choose mesh detail).
float pixelsPerUnitAtPivot(const ViewState& view, const glm::vec3& pivot, int heightPx);

}  // namespace skel::render
