// Mirror: a figure's left-right symmetry, found from its rest geometry, and
// a pose mirrored across it.
//
// findSymmetry never changes the model and pairs joints only by rest
// offsets (names orient the plane, nothing more); every symmetry it returns
// is an involution that keeps depths and parents (a joint's partner's parent
// is its parent's partner). mirrorPose writes a whole pose and leaves the
// model as it is.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "skeleton/formats/Diagnostic.h"
#include "skeleton/formats/Pose.h"

class SkeletalModel;

namespace skel {

struct Symmetry {
    bool found = false;
    glm::vec3 normal{1, 0, 0};  // The mirror plane's unit normal, through the root's rest position.
    glm::vec3 origin{0, 0, 0};  // The root's rest position, which describe() names.
    std::vector<int> partner;   // partner[j]: j's mirror joint; j itself on the plane; -1 unpaired.
    int pairs = 0, onPlane = 0, unpaired = 0;
    // "plane x = 0 through the root (normal 1 0 0): 6 pairs, 1 on the plane"
    // (", 2 unpaired" when any is; a plane not across an axis is given by its
    // normal only), or "no mirror symmetry found" when !found.
    std::string describe() const;
};

// The relative tolerance of findSymmetry: a joint's rest offset must be
// within this fraction of the rest box's largest side of its partner's
// reflected: loose enough for the halves of a captured skeleton, which
// differ a little (the CMU figure of MirrorTest pairs Left with Right).
inline constexpr float kMirrorTolerance = 0.02f;

// The plane through the root's rest position that maps the most joints onto
// other joints of the same depth and the same parent chain (a joint's
// partner's parent is its parent's partner; the root is on the plane), from
// the rest pose's geometry, never from names: planes across the three axes
// and the bisecting planes of same-depth joint pairs near the root (the
// first 64 joints by depth) are tried, and a joint's partner is a child of
// its parent's partner whose rest offset is within kMirrorTolerance of the
// reflection of its own (of several, the one below which more of the two
// subtrees pairs). Offsets rather than positions, so that the
// small asymmetries of captured skeletons do not add up along a limb; for a
// joint whose parent pairs, the two are the same test. Joint names only
// orient the normal: it points to the side whose names say Left (Left/Right, L_/R_,
// .L/.R, _L/_R, left/right in any case, or an L or R before a capital, as in
// LHipJoint) by the pairs' majority; without such names its largest
// component is positive. found = false when no plane pairs two joints.
Symmetry findSymmetry(const SkeletalModel& model);

// Which side a joint's name says it is on: +1 left, -1 right, 0 neither.
int nameSide(const std::string& name);

enum class MirrorMode { kLeftToRight, kRightToLeft, kFlip };

// The current pose mirrored across the symmetry's plane. "Left" is the side
// the normal points to; a pair's side is where the pair's rest positions
// differ along the normal, or where its first child pair's do when they
// coincide (CMU's LHipJoint and RHipJoint). The mirrored rotation of a joint
// is the reflection of its partner's rotation, R' = M R_partner M with
// M = I - 2 n n^T (rest frames are world-aligned in .skel and BVH), in the
// joint's own channels and order, nearestRotationDegrees of its current
// values, each angle then wrapped into (-180, 180] (wrapDegrees). kFlip
// swaps both sides and mirrors on-plane joints; kLeftToRight copies the left
// side onto the right (left and on-plane joints keep theirs);
// kRightToLeft the reverse. Unpaired joints keep theirs. Position channels
// are not part of a pose, so the flipped figure is the original reflected
// across the plane through the root's current position. Returns false (diag
// filled) when !symmetry.found or the symmetry is of another joint count;
// the model is not changed.
bool mirrorPose(const SkeletalModel& model, const Symmetry& symmetry, MirrorMode mode, Pose& out,
                Diagnostic* diag = nullptr);

}  // namespace skel
