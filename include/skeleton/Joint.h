// Joint: one node of the skeleton tree, as the assignment defines it.
#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>

#include "skeleton/JointList.h"

struct Joint {
    // Local transform relative to the parent joint: the translation read from
    // the .skel file times the pose rotation set by setJointTransform.
    glm::mat4 transform{1.0f};

    // The joints whose parent this is, in file order. Not owned: the
    // SkeletalModel that made the joint owns every joint. A vector of Joint*
    // whose storage comes from slabs of small lists (skeleton/JointList.h).
    JointList children;

    // Zero-based order of this joint's line among the joint lines of the file.
    int index = -1;

    // `new Joint` and `delete joint` as the assignment writes them; the
    // storage comes from slabs of joints instead of one heap block each (see
    // src/core/JointAllocator.h for why and what it saves).
    static void* operator new(std::size_t size);
    static void operator delete(void* joint, std::size_t size) noexcept;
};
