// `skeleton-cli stats`' two reports of a clip's statistics (Stats.h): the
// text a person reads, and the JSON a script reads.
//
// Both name joints by the model's names and give every number the core
// computed, lengths in the figure's units and times in seconds; a number
// that is absent says why instead (text "jitter: absent (needs 4 frames,
// the clip has 3)", JSON {"absent": "needs 4 frames, the clip has 3"}),
// never 0. docs/stats.md defines every number and lists every JSON key.
#pragma once

#include <string>

#include "skeleton/analysis/Stats.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel::cli {

// A few lines: the clip and the thresholds, a block per foot (its contacts
// and skating), then penetration, jitter, bone length drift and the path.
std::string statsText(const SkeletalModel& model, const MotionStats& stats);

// One JSON object, indented by two spaces, and a newline: snake_case keys
// (`foot_skating`, `penetration`, `bone_length_drift`, ...), each foot an
// entry of "feet" with its "name".
std::string statsJson(const SkeletalModel& model, const MotionStats& stats);

}  // namespace skel::cli
