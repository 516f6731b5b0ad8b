// The recursion behind computeTransforms, computeJointTransforms and
// computeBoneTransforms (private to the core).
//
// One walk over the Joint* tree from `joint` down, with the assignment's
// by-value MatrixStack: each joint's transform is pushed on its own copy of
// the stack (copies are O(1), see MatrixStack.h), and it writes each joint's
// world matrix, each bone's, or both, into lists whose sizes are already set.
// Every matrix is the same, bit for bit, as the plain recursion's
// (tests/core/PropertiesTest.cpp holds it to that over random trees).
//
// The products are inlined into a copy of the walk compiled for AVX where the
// CPU has it (TransformWalk.cpp says how and why); elsewhere the walk calls
// skel::mat4Product's table.
#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>

#include "skeleton/Joint.h"
#include "skeleton/Mat4Product.h"
#include "skeleton/MatrixStack.h"

namespace skel::detail {

// What a walk writes, and the bones' axes it reads: the model's lists.
struct WalkLists {
    glm::mat4* joints;        // jointMatList: joint i's world matrix at i.
    glm::mat4* bones;         // boneMatList: bone k (SkeletalModel::boneChild).
    const BoneAxes* axes;     // Per joint: its bone's axes (BoneAxes.h).
    int root;                 // The root's index, which ends no bone.
    bool writeJoints = true;  // Write `joints` (computeJointTransforms).
    bool writeBones = true;   // Write `bones` (computeBoneTransforms).
    // Set by a walk that found a joint taller than its Joint::height said.
    mutable bool wrongHeight = false;
};

// How tall a subtree the walk makes from registers, with no call and no
// stack: a joint whose Joint::height is at most this. When the walk had to
// look down a subtree to learn its height, 2 was best, and 3 made the chain
// 40% slower, checking three levels down at every link. With the height kept
// in each joint, 5 took 20% off the human tree's joints at 10^5 (each of
// its figures is 5 tall, so a figure is one short subtree), 6 gave the same,
// and 8 was slower, its registers spilling (bench_transforms, five rounds in
// rotating order).
inline constexpr int kShortLevels = 5;

void walkTransforms(const WalkLists& out, Joint* joint, MatrixStack matrixStack);

// For tests: with `on`, every walk takes the portable path (the products
// through skel::mat4Product's table), as on a CPU without AVX.
void usePortableWalk(bool on);

}  // namespace skel::detail
