// ClipPositions: every joint's world position in every frame of a clip, the
// one sampling the motion statistics (Stats.h) are computed from.
//
// samplePositions calls SkeletalModel::setFrame once a frame and copies the
// translation of each joint's world matrix (jointMatList): the positions the
// renderer draws. The layout is one flat array, frame after frame, each
// frame's joints in file order: 12 bytes a joint a frame.
#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

class SkeletalModel;

namespace skel {

struct ClipPositions {
    int frames = 0;
    int joints = 0;
    double frameTime = 0.0;        // Seconds from one frame to the next (the clip's).
    std::vector<glm::vec3> world;  // world[f * joints + j]: joint j in frame f.

    const glm::vec3& at(int frame, int joint) const {
        return world[static_cast<std::size_t>(frame) * static_cast<std::size_t>(joints) +
                     static_cast<std::size_t>(joint)];
    }
};

// Every frame of the model's clip, sampled with setFrame; without a clip,
// no frames. The model is left on the clip's last frame.
ClipPositions samplePositions(SkeletalModel& model);

}  // namespace skel
