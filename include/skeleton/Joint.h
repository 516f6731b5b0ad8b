// Joint: one node of the skeleton tree, as the assignment defines it.
#pragma once

#include <cstddef>
#include <cstdint>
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

    // How many joints tall the subtree below this joint is: 0 for a leaf, 1
    // when all its children are leaves, and so on, up to kHeightCap, which
    // stands for that or taller, and for a joint that no SkeletalModel has
    // measured. The model sets it at load. The transform walk reads it to
    // tell which subtrees are short enough to make from registers without
    // looking down them first (src/core/TransformWalk.cpp). It is only a
    // hint: a wrong one costs time there, never a wrong matrix.
    //
    // The walk tells heights up to 5 apart; the cap leaves room above that,
    // and fits in the four bits the loader keeps it in while it builds.
    std::uint8_t height = kHeightCap;
    static constexpr std::uint8_t kHeightCap = 15;

    // `new Joint` and `delete joint` as the assignment writes them; the
    // storage comes from slabs of joints instead of one heap block each (see
    // src/core/JointAllocator.h for why and what it saves).
    static void* operator new(std::size_t size);
    static void operator delete(void* joint, std::size_t size) noexcept;
};
