#include "app/JointDrag.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace skel::app {

float sweptAngle(glm::vec2 centre, glm::vec2 from, glm::vec2 to) {
    // Flip y so that counter-clockwise on screen is positive.
    const glm::vec2 a(from.x - centre.x, centre.y - from.y);
    const glm::vec2 b(to.x - centre.x, centre.y - to.y);
    if (glm::length(a) < 1e-3f || glm::length(b) < 1e-3f) {
        return 0.0f;
    }
    return std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));
}

glm::vec3 twistJoint(const glm::mat3& parentWorld, const ChannelList& channels,
                     const glm::vec3& angles, const glm::mat3& viewRotation, float radians) {
    // The view axis toward the viewer is +z in view space; in world space it
    // is the inverse view rotation applied to it (rotations: inverse = transpose).
    const glm::vec3 axis = glm::normalize(glm::transpose(viewRotation) * glm::vec3(0, 0, 1));
    const glm::mat3 turn(glm::rotate(glm::mat4(1.0f), radians, axis));
    // World rotation W = P * L; turned: W' = turn * W, so L' = P^-1 * turn * P * L.
    const glm::mat3 local = skel::rotationDegrees(channels, angles);
    const glm::mat3 turned = glm::inverse(parentWorld) * turn * parentWorld * local;
    return skel::nearestRotationDegrees(channels, turned, angles);
}

}  // namespace skel::app
