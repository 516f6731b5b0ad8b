// A posed figure's measures, as the posing tests read them.
#pragma once

#include <algorithm>
#include <glm/vec3.hpp>

#include "skeleton/model/Bounds.h"
#include "skeleton/model/SkeletalModel.h"

namespace skeltest {

// The figure's size: its rest box's largest side.
inline float figureSize(const SkeletalModel& model) {
    const glm::vec3 s = skel::restBounds(model).size();
    return std::max({s.x, s.y, s.z});
}

// Where joint `joint` is in the current pose (world units, as jointMatList).
inline glm::vec3 position(const SkeletalModel& model, int joint) {
    return glm::vec3(model.jointMatList[joint][3]);
}

}  // namespace skeltest
