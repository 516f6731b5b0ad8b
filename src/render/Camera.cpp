#include "render/Camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "skeleton/formats/Pose.h"

namespace skel::render {

glm::mat4 Camera::view() {
    return glm::lookAt(glm::vec3(0.0f, 0.0f, kEyeZ), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 Camera::projection(float aspect) {
    return glm::perspective(glm::radians(kFovYDegrees), aspect, kNear, kFar);
}

float Camera::eyeZ(bool orthographic) {
    return orthographic ? kEyeZ * kOrthoDistance : kEyeZ;
}

float Camera::fovYDegrees(bool orthographic) {
    if (!orthographic) {
        return kFovYDegrees;
    }
    return glm::degrees(2.0f *
                        std::atan(std::tan(glm::radians(kFovYDegrees) * 0.5f) / kOrthoDistance));
}

glm::mat4 Camera::view(bool orthographic) {
    return glm::lookAt(glm::vec3(0.0f, 0.0f, eyeZ(orthographic)), glm::vec3(0.0f),
                       glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 Camera::projection(float aspect, bool orthographic) {
    if (!orthographic) {
        return projection(aspect);
    }
    // The same depths about the origin as the perspective's, seen from afar.
    const float shift = eyeZ(true) - kEyeZ;
    return glm::perspective(glm::radians(fovYDegrees(true)), aspect, kNear + shift, kFar + shift);
}

ViewState presetView(ViewPreset preset, bool orthographic) {
    const glm::vec3 degrees = preset == ViewPreset::kSide  ? glm::vec3(0.0f, -90.0f, 0.0f)
                              : preset == ViewPreset::kTop ? glm::vec3(90.0f, 0.0f, 0.0f)
                                                           : glm::vec3(0.0f);
    ViewState v = viewFromEuler(degrees, 1.0f);
    v.orthographic = orthographic;
    return v;
}

bool viewPresetFromName(std::string_view name, ViewPreset& out) {
    if (name == "front" || name == "side" || name == "top") {
        out = name == "front"  ? ViewPreset::kFront
              : name == "side" ? ViewPreset::kSide
                               : ViewPreset::kTop;
        return true;
    }
    return false;
}

Fit fitToAssignmentFigure(float size, const glm::vec3& centre, UpAxis up) {
    constexpr float kHeight = 0.84f;
    const glm::vec3 kCentre(0.0f, -0.18f, 0.5f);
    if (!(size > 0.0f) || !std::isfinite(size)) {
        return Fit{};
    }
    // Z-up to Y-up: a quarter turn about x takes +z to +y and +y to -z.
    const glm::mat4 turn =
        up == UpAxis::kZ ? glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0))
                         : glm::mat4(1.0f);
    Fit fit;
    fit.scale = kHeight / size;
    fit.matrix = glm::translate(glm::mat4(1.0f), kCentre) *
                 glm::scale(glm::mat4(1.0f), glm::vec3(fit.scale)) * turn *
                 glm::translate(glm::mat4(1.0f), -centre);
    return fit;
}

Fit fitFor(const SkeletalModel& model, UpAxis up) {
    return model.format() == SkeletalModel::Format::kSkel
               ? Fit{}
               : fitFor(model, up, skel::clipBounds(model));
}

Fit fitFor(const SkeletalModel& model, UpAxis up, const skel::Bounds& clip) {
    if (model.format() == SkeletalModel::Format::kSkel || model.empty()) {
        return Fit{};
    }
    const glm::vec3 first = skel::clipBounds(model, 0).size();
    const glm::vec3 whole = clip.size();
    float size = std::max({first.x, first.y, first.z});
    if (!(size > 0.0f)) {
        size = std::max({whole.x, whole.y, whole.z});
    }
    if (!(size > 0.0f)) {
        size = 1.0f;
    }
    const int vertical = up == UpAxis::kZ ? 2 : 1;
    glm::vec3 centre = skel::currentBounds(model).center();
    centre[vertical] = clip.center()[vertical];
    return fitToAssignmentFigure(size, centre, up);
}

glm::mat4 modelMatrix(const ViewState& view, const glm::vec3& pivot) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(view.pan, 0.0f) + pivot);
    m *= glm::mat4_cast(view.rotation);
    m = glm::scale(m, glm::vec3(view.zoom));
    return glm::translate(m, -pivot);
}

ViewState viewFromEuler(const glm::vec3& degrees, float zoom) {
    ViewState v;
    v.rotation = glm::normalize(glm::quat_cast(skel::eulerXYZDegrees(degrees)));
    v.zoom = zoom;
    return v;
}

float pixelsPerUnitAtPivot(const ViewState& view, const glm::vec3& pivot, int heightPx) {
    const float depth = std::max(Camera::eyeZ(view.orthographic) - pivot.z, Camera::kNear);
    const float halfHeight =
        depth * std::tan(glm::radians(Camera::fovYDegrees(view.orthographic)) * 0.5f);
    return view.zoom * 0.5f * static_cast<float>(heightPx) / halfHeight;
}

}  // namespace skel::render
