// Bounds: the box around a skeleton's joints, for framing it in a view.
//
// Each function reads the model and changes nothing; the box holds every
// joint's position (its centre, not its sphere), and is empty for a model
// without joints.
#pragma once

#include <glm/vec3.hpp>
#include <limits>
#include <vector>

class SkeletalModel;

namespace skel {

struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::infinity()};
    glm::vec3 max{-std::numeric_limits<float>::infinity()};

    bool empty() const { return !(min.x <= max.x); }
    void add(const glm::vec3& p);
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 size() const { return empty() ? glm::vec3(0.0f) : max - min; }
};

// The joints' world positions at rest: no rotation, every translation its
// rest offset. Empty for an empty model.
Bounds restBounds(const SkeletalModel& model);

// The same positions one by one: element i is joint i's (file order).
std::vector<glm::vec3> restPositions(const SkeletalModel& model);

// The joints' world positions now (jointMatList).
Bounds currentBounds(const SkeletalModel& model);

// The joints' world positions in frame `frame` of the clip (0 <= frame <
// frameCount), or over every frame (frame -1); without a clip, the rest
// pose. The model is not changed.
Bounds clipBounds(const SkeletalModel& model, int frame = -1);

}  // namespace skel
