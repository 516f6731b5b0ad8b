// `skeleton-cli dump`'s JSON, written as it goes: memory does not grow with
// the output, which is hundreds of bytes per joint.
//
// {"joints":[{"index":i,"name":"...","parent":p,"end_site":false,
//   "world":[16 numbers]},...],
//  "bones":[{"parent":p,"child":c,"world":[16 numbers]},...]} and a newline,
// on one line, matrices column-major. Each number is the float's shortest
// round-trip text read as a double and printed as nlohmann::json prints that
// double, so the bytes are those of nlohmann's dump() of the same document.
#pragma once

#include <cstdio>

#include "skeleton/model/SkeletalModel.h"

namespace skel::cli {

// Writes the model's matrices (computed) to `out`. False when a write fails.
bool dumpJson(const SkeletalModel& model, std::FILE* out);

}  // namespace skel::cli
