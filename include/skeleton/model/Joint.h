// Joint: one node of the skeleton tree, as the assignment defines it, with
// what a motion-capture joint adds (a name and channels).
//
// A SkeletalModel owns its joints and hands them out as const only: through a
// const Joint its children are const too (JointChildren), so the model's own
// calls are the only way to change a joint.
#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "skeleton/model/Channels.h"

struct Joint;

// A joint's children, in file order: a list of pointers whose constness
// follows the joint's (a const Joint's children are const Joint*).
class JointChildren {
  public:
    void reserve(std::size_t n) { m_list.reserve(n); }
    void push_back(Joint* child) { m_list.push_back(child); }

    std::size_t size() const { return m_list.size(); }
    bool empty() const { return m_list.empty(); }

    Joint* operator[](std::size_t i) { return m_list[i]; }
    const Joint* operator[](std::size_t i) const { return m_list[i]; }

    Joint* const* begin() { return m_list.data(); }
    Joint* const* end() { return m_list.data() + m_list.size(); }
    const Joint* const* begin() const { return m_list.data(); }
    const Joint* const* end() const { return m_list.data() + m_list.size(); }

  private:
    std::vector<Joint*> m_list;
};

struct Joint {
    // Local transform relative to the parent joint: T(translation) * R, where
    // the translation is the rest offset with each position channel's value
    // in place of its component, and R the product of the rotation channels.
    glm::mat4 transform{1.0f};

    // The joints whose parent this is, in file order. Not owned: the
    // SkeletalModel that made the joint owns every joint.
    JointChildren children;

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
