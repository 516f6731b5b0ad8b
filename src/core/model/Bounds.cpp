#include "skeleton/model/Bounds.h"

#include <glm/common.hpp>

#include "skeleton/model/SkeletalModel.h"

namespace skel {

void Bounds::add(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
}

namespace {

void addRest(const Joint& joint, const glm::vec3& parent, std::vector<glm::vec3>& out) {
    const glm::vec3 p = parent + joint.offset;
    out[static_cast<std::size_t>(joint.index)] = p;
    for (const Joint* child : joint.children) {
        addRest(*child, p, out);
    }
}

// One frame's world positions, computed apart from the model's own state.
void addFrame(const Joint& joint, const glm::mat4& parent, const float* row, Bounds& out) {
    glm::vec3 translation = joint.offset;
    glm::vec3 degrees(0.0f);
    readChannelValues(joint.channels, row + joint.firstChannel, translation, degrees);
    glm::mat4 local(rotationDegrees(joint.channels, degrees));
    local[3] = glm::vec4(translation, 1.0f);
    const glm::mat4 world = parent * local;
    out.add(glm::vec3(world[3]));
    for (const Joint* child : joint.children) {
        addFrame(*child, world, row, out);
    }
}

}  // namespace

Bounds currentBounds(const SkeletalModel& model) {
    Bounds b;
    for (const glm::mat4& m : model.jointMatList) {
        b.add(glm::vec3(m[3]));
    }
    return b;
}

Bounds clipBounds(const SkeletalModel& model, int frame) {
    if (model.clip().empty() || !model.rootJoint()) {
        return restBounds(model);
    }
    Bounds b;
    const int first = frame < 0 ? 0 : frame;
    const int last = frame < 0 ? model.clip().frameCount - 1 : frame;
    for (int f = first; f <= last; ++f) {
        addFrame(*model.rootJoint(), glm::mat4(1.0f), model.clip().frame(f), b);
    }
    return b;
}

std::vector<glm::vec3> restPositions(const SkeletalModel& model) {
    std::vector<glm::vec3> out(model.jointCount());
    if (model.rootJoint()) {
        addRest(*model.rootJoint(), glm::vec3(0.0f), out);
    }
    return out;
}

Bounds restBounds(const SkeletalModel& model) {
    Bounds b;
    for (const glm::vec3& p : restPositions(model)) {
        b.add(p);
    }
    return b;
}

}  // namespace skel
