// convert's clip operations: --range A:B (trim to frames A..B, both
// included), --reverse, --fps N (resample as the viewer samples), in that
// order, on the clip convert writes (skeleton/model/ClipOps.h does the work).
//
// parseClipOptions checks what can be checked before anything is read (the
// range's syntax, an empty or reversed range, a rate not above 0);
// applyClipOptions what needs the clip (a range past its end). Each returns
// "" or the usage message, which names the value as typed; the caller
// reports it as a usage error (exit 2) and writes nothing.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "skeleton/model/ClipOps.h"

namespace skel::cli {

// The options as typed.
struct ClipText {
    bool hasRange = false;  // --range given (an empty one is an error)
    std::string range;
    bool reverse = false;
    std::string fps;
};

struct ClipPlan {
    bool trim = false;
    int first = 0;  // trim: frames first..last, both included
    int last = 0;
    bool reverse = false;
    double fps = 0.0;  // > 0: resample to this rate
};

// Declares --range, --reverse and --fps on `command`.
void declareClipOptions(CLI::App& command, ClipText& text);

std::string parseClipOptions(const ClipText& text, ClipPlan& plan);

// Trims, reverses and resamples `clip` (of `layout`) by the plan; on a
// refusal the clip is as it was.
std::string applyClipOptions(const ClipPlan& plan, const ClipLayout& layout, Clip& clip);

}  // namespace skel::cli
