// `skeleton-cli compare`'s two reports of how far apart two clips are
// (Compare.h): the text a person reads and the JSON a script reads.
//
// Both name each joint by A's name (and B's, when matched by order), give
// lengths in A's units and angles in degrees; docs/compare.md defines every
// number and lists every JSON key: `mpjpe`, `mean_rotation_deg`, `worst`,
// and per joint `name`, `mean_distance`, `max_distance`, `max_frame`,
// `mean_rotation_deg`.
#pragma once

#include <string>

#include "skeleton/analysis/Compare.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel::cli {

// "none", "root" or "first".
const char* alignName(Align align);

// A header line, a table of the joints (name, mean and max distance with
// its frame, mean rotation), then MPJPE and the largest distance.
std::string compareText(const SkeletalModel& a, const SkeletalModel& b, const JointMatch& match,
                        Align align, const Comparison& c);

// One JSON object, indented by two spaces, and a newline.
std::string compareJson(const SkeletalModel& a, const SkeletalModel& b, const JointMatch& match,
                        Align align, const Comparison& c);

}  // namespace skel::cli
