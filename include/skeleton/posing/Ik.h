// Ik: inverse kinematics for dragging a joint, the arm following.
//
// A chain is joint indices from its root (an ancestor) down to the dragged
// joint, parents first; solveIk turns the chain's joints so that its end
// reaches a target and returns the new pose, leaving the model as it is.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "skeleton/formats/Diagnostic.h"
#include "skeleton/formats/Pose.h"

class SkeletalModel;

namespace skel {

// The chain IK moves for a drag of `joint`, from the chain's root down to
// `joint`, parents first. defaultIkChain's root is the highest ancestor
// reached without passing a joint that branches (more than one child): the
// child of the nearest branching ancestor (hand -> shoulder, foot -> hip
// joint), or the skeleton's root. ikChain takes `bones` bones (clamped to
// [1, depth(joint)]). Empty for the root or a bad index.
std::vector<int> defaultIkChain(const SkeletalModel& model, int joint);
std::vector<int> ikChain(const SkeletalModel& model, int joint, int bones);

struct IkResult {
    Pose pose;  // The whole pose, only the chain's joints (not its end) changed.
    bool reached = false;
    int iterations = 0;  // FABRIK passes made.
    float error = 0.0f;  // Distance from the end joint to the target, model units.
};

inline constexpr int kMaxIkIterations = 64;

// Moves the chain's end (chain.back()) toward `target` (world units, as
// jointMatList) by turning the chain's other joints. FABRIK: each pass
// places the joints' positions (backward from the target, forward from the
// fixed root) and then turns each joint, parents first, by the least
// rotation that points it at its next position; then one damped
// least-squares step, kept only when it brings the end nearer (it bends a
// chain whose target is near full reach, where FABRIK alone is slow). An
// unreachable target gives the straight chain in one pass. Turning the
// joints after each pass keeps each joint's channels the only way it moves.
//
// Stops when the end is within `tolerance` (the viewer passes 1e-4 of the
// figure's height), after kMaxIkIterations passes, or when a pass no longer
// brings it nearer (the best pass is kept). A target beyond reach leaves the
// chain straight, pointing at it. Angles are each joint's channel values in
// its own order, nearestRotationDegrees of the model's current values, so
// a small move of the target never flips an angle through 360.
//
// Turned: the chain's joints above its end that have rotation channels and
// are below every chain joint that branches (has a child off the chain;
// turning it, or a joint above it, would move that branch). The others (End
// Sites, position-only joints, branching ones) are carried rigidly. So the
// chain's root keeps its position, and every joint that is neither in the
// chain nor below its end keeps its world matrix, exactly. With two rotation
// channels or one a joint turns by its best fit (nearestRotationDegrees) and the passes go on
// from where it really points.
//
// Returns false (diag filled) when the chain is not a parent-child path of
// at least two joints of this model, or the target or tolerance is not
// finite (or negative); `out` is then untouched. The model is not changed.
bool solveIk(const SkeletalModel& model, const std::vector<int>& chain, const glm::vec3& target,
             float tolerance, IkResult& out, Diagnostic* diag = nullptr);

}  // namespace skel
