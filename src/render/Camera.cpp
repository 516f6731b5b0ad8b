#include "render/Camera.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "skeleton/Pose.h"

namespace skel::render {

glm::mat4 Camera::view() {
    return glm::lookAt(glm::vec3(0.0f, 0.0f, kEyeZ), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 Camera::projection(float aspect) {
    return glm::perspective(glm::radians(kFovYDegrees), aspect, kNear, kFar);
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
    const float depth = std::max(Camera::kEyeZ - pivot.z, Camera::kNear);
    const float halfHeight = depth * std::tan(glm::radians(Camera::kFovYDegrees) * 0.5f);
    return view.zoom * 0.5f * static_cast<float>(heightPx) / halfHeight;
}

}  // namespace skel::render
