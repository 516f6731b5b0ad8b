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
#include "skeleton/posing/Limits.h"

class SkeletalModel;

namespace skel {

// A girdle joint (a collarbone, clavicle or the hip bone of a CMU rig): one
// whose parent branches, with one child that has one child, and whose own
// bone (to its child) is shorter than kGirdleRatio of the next bone. Over the
// real rigs of tests/data/bvh the collarbones measure 0.47 to 0.72 of the
// upper arm and the hip bones about 0.33 of the thigh, while a limb's first
// bone (a thigh, a mixamo upper leg, a neck) is 0.87 or more of the next.
inline constexpr float kGirdleRatio = 0.8f;
bool isGirdle(const SkeletalModel& model, int joint);

// The chain IK moves for a drag of `joint`, from the chain's root down to
// `joint`, parents first. defaultIkChain climbs from `joint` through its
// parent and on up, and stops below a joint that branches (more than one
// child) or is a girdle, or at the skeleton's root: so an arm's chain is
// upper arm, elbow, hand (never the collarbone), a leg's thigh, knee, foot,
// and a chain without branches (a snake) goes up to the root. ikChain takes
// `bones` bones (clamped to [1, depth(joint)]). Empty for the root or a bad
// index.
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

// What else a solve may take; the defaults are solveIk's above.
struct IkOptions {
    float tolerance = 1e-4f;
    // The side the middle of a two-bone limb bends to (world units, any
    // length; zero: none). When the chain turns exactly two points (a
    // shoulder and an elbow, a hip and a knee), every pass swings the middle
    // one about the line from the first to the end, keeping both bones'
    // lengths, into the half-plane `pole` points to; so the elbow or knee
    // bends the way it bent before (ikBendDirection) and not across.
    glm::vec3 pole{0.0f};
    // Clamps each turned joint's channel values into its limits after every
    // turn (so the others make up what a limited joint cannot). Not owned.
    const JointLimits* limits = nullptr;
    // The pose to start from instead of the model's (the same skeleton,
    // with the joints above the chain's root as the model has them): a drag
    // that solves from the pose at its press gives a pose that depends on
    // the target alone, so a cursor that comes back brings the pose back.
    const Pose* from = nullptr;
};

// solveIk with these options. Also refused: a pose `from` of the wrong size
// or with a non-finite angle, a non-finite pole, limits of the wrong size.
bool solveIk(const SkeletalModel& model, const std::vector<int>& chain, const glm::vec3& target,
             const IkOptions& options, IkResult& out, Diagnostic* diag = nullptr);

// Which way the chain's middle bends now: for a chain that turns exactly two
// points, the middle point's offset from the line through the first and the
// end, as a unit vector (world units); zero when the chain is straight, or
// has another number of turned points. The pole that keeps a limb bending the
// way it does.
glm::vec3 ikBendDirection(const SkeletalModel& model, const std::vector<int>& chain);

// Where a drag of a chain solves from. A drag continues the last one when it
// is of the same chain and the model still shows the pose the last one left
// (nothing else moved the figure since): it solves from the same pose with
// the same pole, so its result is a function of the target alone and drags
// that go round a loop come back to the pose they left. Otherwise it starts
// afresh: from the pose now, with the bend now (ikBendDirection) as its pole.
struct IkDragStart {
    std::vector<int> chain;
    Pose from;
    glm::vec3 pole{0.0f};
    Pose last;  // The pose the drag's last solve gave; the caller keeps it.
};
IkDragStart beginIkDrag(const SkeletalModel& model, const std::vector<int>& chain,
                        const IkDragStart* previous);

// `pole` turned by `radians` about the line from the chain's root to its end
// (right-handed), as the viewer's Shift+wheel turns it during a drag.
glm::vec3 turnIkPole(const SkeletalModel& model, const std::vector<int>& chain,
                     const glm::vec3& pole, float radians);

}  // namespace skel
