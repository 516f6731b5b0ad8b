// `skeleton-cli dump`'s JSON, written as it goes: memory does not grow with
// the output, which is hundreds of bytes per joint.
//
// {"joints":[{"index":i,"name":"...","parent":p,"end_site":false,
//   "world":[16 numbers]},...],
//  "bones":[{"parent":p,"child":c,"world":[16 numbers]},...]} and a newline,
// on one line, matrices column-major, each number as writeNumber writes it:
// the layout of nlohmann::json's dump(), which also escapes the names.
#pragma once

#include <cstddef>
#include <cstdio>

#include "skeleton/model/SkeletalModel.h"

namespace skel::cli {

// Writes the model's matrices (computed) to `out`. False when a write fails.
bool dumpJson(const SkeletalModel& model, std::FILE* out);

// The most characters writeNumber writes.
inline constexpr std::size_t kMaxNumberChars = 32;

// Writes `f` at `out` and returns the end: "null" when it is not finite, else
// the shortest decimal that reads back to `f` (std::to_chars), laid out as
// nlohmann::json lays out a double: fixed from 1e-4 up to 1e15 ("0.25",
// "0.0012", "1200.0": a whole number ends in ".0"), "0.0" and "-0.0", else
// "1.5e+20" and "1e-05" (a signed exponent of two digits at least).
char* writeNumber(char* out, float f);

}  // namespace skel::cli
