#include "skeleton/Bounds.h"

#include <glm/common.hpp>

#include "skeleton/SkeletalModel.h"

namespace skel {

void Bounds::add(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
}

namespace {

void addRest(const Joint& joint, const glm::vec3& parent, Bounds& out) {
    const glm::vec3 p = parent + joint.offset;
    out.add(p);
    for (const Joint* child : joint.children) {
        addRest(*child, p, out);
    }
}

}  // namespace

Bounds restBounds(const SkeletalModel& model) {
    Bounds b;
    if (model.rootJoint()) {
        addRest(*model.rootJoint(), glm::vec3(0.0f), b);
    }
    return b;
}

}  // namespace skel
