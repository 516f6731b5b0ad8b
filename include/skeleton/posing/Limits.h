// Limits: optional per-joint angle limits for IK, and the .limits text format.
//
// Format: one line per limit,   joint axis min max
//   joint: its name (a name of several words single-spaced) or its index;
//   axis: x, y or z (or X, Y, Z): the rotation channel the limit is on;
//   min, max: degrees, that channel's value, -360 <= min <= max <= 360.
// `#` comments and blank lines are allowed; a joint and axis given twice:
// the later line wins. Lines and numbers are read as in a .pose file
// (Pose.h, Fields.h); every error names its line and column:
// FILE:LINE:COL: error: WHAT. Parsing validates the whole text before
// anything is returned.
#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "skeleton/formats/Diagnostic.h"
#include "skeleton/formats/Pose.h"

class SkeletalModel;

namespace skel {

inline constexpr std::size_t kMaxLimitsFileBytes = std::size_t{1} << 20;  // 1 MiB

// The limits of a skeleton's joints: joint i's channel values about x, y, z
// are kept within [min[i], max[i]] (componentwise); an axis with no limit
// has [-inf, inf]. Empty: no limits at all.
struct JointLimits {
    std::vector<glm::vec3> min;
    std::vector<glm::vec3> max;

    bool empty() const { return min.empty(); }
    // `angles` of joint `joint` clamped into its limits; unchanged when there
    // are none (or the joint is out of range).
    glm::vec3 clamp(int joint, const glm::vec3& angles) const;
};

// Parses .limits text for a skeleton of these joints (index i = joint i). A
// limit on an axis a joint has no rotation channel of (an End Site, a
// position-only joint) is an error. On failure returns false, fills diag and
// leaves `out` untouched.
bool parseLimits(std::string_view text, std::string_view fileName,
                 const std::vector<PoseJoint>& joints, JointLimits& out, Diagnostic& diag);

// Reads and parses the file at `path` (Files.h's rules, at most
// kMaxLimitsFileBytes) for the model's skeleton; as parseLimits.
bool loadLimits(const std::string& path, const SkeletalModel& model, JointLimits& out,
                Diagnostic& diag);

}  // namespace skel
