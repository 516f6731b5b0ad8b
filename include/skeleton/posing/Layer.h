// Layer: an edit of a clip's pose applied over a frame range, blended in and
// out (an animation layer of one edit).
//
// An edit is what changed between a frame's channel values and the values
// the user made of them: per joint, a rotation offset in the joint's own
// frame, R_edited = R_base * D, and for each position channel the
// difference of the values. applyRangeEdit applies the offset to every frame
// of the range, scaled by editWeight: frame f gets R_base(f) * D^w(f) (D^w
// is the quaternion slerp from the identity to D along the shorter arc, so
// its angle is w times D's) and position value + w * difference. Frames of
// weight 0 are not touched (bit-identical); the frame the edit was made on
// gets the edited values exactly. Rotations go back into channel values by
// nearestRotationDegrees of the frame's own values, so that nothing flips
// through 360.
//
// The weight curve, with s(u) = 3u^2 - 2u^3 (smoothstep, s(0) = 0, s(1) = 1,
// s'(0) = s'(1) = 0) and a range [first, last] with ease lengths a (in) and
// b (out), in frames:
//   w(f) = 1                               first <= f <= last
//   w(f) = s((f - (first - a - 1)) / (a + 1))   first - a <= f < first
//   w(f) = s(((last + b + 1) - f) / (b + 1))    last < f <= last + b
//   w(f) = 0                               otherwise
// so the a frames before the range rise strictly through (0, 1) and the b
// after it fall, each step at most 1.5 / (a + 1) (the largest slope of s).
// An ease of 0 is a hard edge. EditRange{f, f, 0, 0} is one frame.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "skeleton/model/Channels.h"
#include "skeleton/model/Clip.h"
#include "skeleton/model/ClipOps.h"

namespace skel {

// Frames first..last (0-based, both included) at full weight, eased in over
// easeIn frames before and out over easeOut frames after.
struct EditRange {
    int first = 0;
    int last = 0;
    int easeIn = 0;
    int easeOut = 0;
};

// "" when the range fits a clip of frameCount frames (0 <= first <= last <
// frameCount, eases >= 0; an ease may reach past the clip's ends, whose
// frames it then skips), else the reason, naming the values ("range 7:3 is
// reversed", "range 0:200 is past the clip's last frame, 119", ...).
std::string checkEditRange(const EditRange& range, int frameCount);

// s(u) = 3u^2 - 2u^3 for u in [0, 1], clamped outside.
double smoothstep(double u);

// The weight of frame f by the curve above, in [0, 1].
double editWeight(const EditRange& range, int frame);

// An edit: per joint, the rotation offset D (R_edited = R_base * D) and, per
// channel of the row, the difference of a position channel's values (0 for
// a rotation channel).
struct PoseOffset {
    std::vector<glm::dquat> rotation;  // One per joint of the layout.
    std::vector<double> position;      // One per channel of a row.
};

// The offset that takes row `base` to row `edited` (rows of the layout).
PoseOffset poseOffset(const ClipLayout& layout, const float* base, const float* edited);

// `offset` scaled by w (rotations D^w, positions w times), and the blend of
// two offsets at t (slerp of each rotation along the shorter arc, positions
// linearly): what keys between frames and eases are made of.
PoseOffset scaledOffset(const PoseOffset& offset, double w);
PoseOffset blendOffsets(const PoseOffset& a, const PoseOffset& b, double t);

// Row `base` with `offset` applied (R_base * D, value + difference), into
// `out` (which may be `base`): rotation channels by nearestRotationDegrees
// of the base's angles, position channels by the sum.
void applyOffset(const ClipLayout& layout, const PoseOffset& offset, const float* base, float* out);

// `row` with the rotation channels replaced by the pose's angles (one x, y, z
// per joint of the layout), as SkeletalModel::storePose writes a frame.
std::vector<float> rowWithAngles(const ClipLayout& layout, const float* row,
                                 const std::vector<glm::vec3>& angles);

// The edit that made `edited` (a row of the layout) of frame `frame` of
// `clip`, applied over `range` as above. `clip` must be of the layout, the
// range must pass checkEditRange and contain `frame`; otherwise returns the
// reason and changes nothing, else "".
std::string applyRangeEdit(const ClipLayout& layout, int frame, const std::vector<float>& edited,
                           const EditRange& range, Clip& clip);

}  // namespace skel
