// Joint: one node of the skeleton tree, as the assignment defines it, with
// what a motion-capture joint adds (a name and channels).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "skeleton/model/Channels.h"

struct Joint {
    // Local transform relative to the parent joint: T(translation) * R, where
    // the translation is the rest offset with each position channel's value
    // in place of its component, and R the product of the rotation channels.
    glm::mat4 transform{1.0f};

    // The joints whose parent this is, in file order. Not owned: the
    // SkeletalModel that made the joint owns every joint.
    std::vector<Joint*> children;

    // The joint's name: from a BVH file, or joint0, joint1, ... by file order.
    std::string name;

    // Its channels in file order; their rotations, in that order, make R.
    // A .skel joint has Zrotation Yrotation Xrotation (R = Rz * Ry * Rx).
    skel::ChannelList channels;

    // The translation from the parent at rest (the file's offset).
    glm::vec3 offset{0.0f};

    // Zero-based order of this joint in its file.
    int index = -1;

    // Where this joint's channel values start within a frame of the clip.
    int firstChannel = 0;

    // A BVH End Site: a leaf with no channels, there to end its bone.
    bool endSite = false;

    // The rotation axes in the order they are composed, e.g. "ZYX".
    std::string rotationOrder() const { return channels.rotationOrder(); }
};
