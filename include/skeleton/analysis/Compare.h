// Compare: how far apart two clips are, joint by joint, the way motion
// papers measure it (docs/compare.md has each number as a formula).
//
// matchJoints pairs the joints of A with those of B: by name when every
// joint compared has exactly one namesake in B, else by order when the two
// skeletons have the same shape (the same parent for every joint), else not
// at all, naming the first joint that differs. compareClips then samples A
// on each of its frames and B at the same time (SkeletalModel::setTime, the
// viewer's interpolation, so B may have another frame rate; B's own frame
// when the time is within a millionth of a frame of it) and sums, per
// joint, the distance between the two world positions and the angle between
// the two world rotations. Lengths are in the files' units (A's: B's are
// taken as they are), angles in degrees. Nothing is printed.
#pragma once

#include <string>
#include <vector>

#include "skeleton/formats/Diagnostic.h"

class SkeletalModel;

namespace skel {

// A distance under this times the largest coordinate of the frame's
// positions (both clips') is float rounding and counts as 0: the world
// positions are floats, about 7 digits, and the forward kinematics rounds
// at every level of the tree.
inline constexpr double kPositionResolution = 1e-6;

// What is removed from every position before measuring.
enum class Align {
    kNone,   // nothing: positions as the clips put them
    kRoot,   // each frame's root position, in each clip (p - root(f))
    kFirst,  // each clip's root position in its first frame (p - root(0))
};

struct JointMatch {
    bool byName = true;
    std::vector<int> a;  // The joints of A compared, in A's file order (or --joints' order).
    std::vector<int> b;  // b[k]: the joint of B paired with a[k].
};

// Pairs `joints` of A (every joint when empty; each a joint of A) with
// joints of B. False with *error (one sentence, naming the first joint that
// differs) when neither rule pairs them.
bool matchJoints(const SkeletalModel& a, const SkeletalModel& b, const std::vector<int>& joints,
                 JointMatch& out, std::string* error);

struct JointDifference {
    int joint = 0;              // In A.
    int jointB = 0;             // In B.
    double meanDistance = 0.0;  // Over the frames compared.
    double maxDistance = 0.0;
    int maxFrame = 0;              // A's frame of maxDistance (the first such).
    double meanRotationDeg = 0.0;  // Mean angle of R_A^T R_B, degrees.
};

struct Comparison {
    int frames = 0;          // A's frames compared: those within B's duration.
    double frameTime = 0.0;  // A's.
    std::vector<JointDifference> joints;
    double mpjpe = 0.0;            // The mean of every joint's meanDistance.
    double meanRotationDeg = 0.0;  // The mean of every joint's meanRotationDeg.
    std::size_t worst = 0;         // Index into joints of the largest maxDistance (the first).
};

// Compares the matched joints over A's frames 0, 1, ... whose time f * A's
// frame time is at most B's duration (at least frame 0; a model without a
// clip is its pose, one frame). Leaves both models on their last sample.
Comparison compareClips(SkeletalModel& a, SkeletalModel& b, const JointMatch& match, Align align);

}  // namespace skel
