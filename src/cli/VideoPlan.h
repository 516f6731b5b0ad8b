// VideoPlan: which moment of the motion each frame of a video shows, and the
// video's rate. Frame k shows the motion at start + k / rate seconds
// (interpolated, as the viewer plays it), or, for --frames FIRST:LAST:STEP,
// clip frame FIRST + k * STEP at the clip's rate / STEP.
#pragma once

#include <cstdint>
#include <string>

#include "cli/Options.h"
#include "skeleton/model/Clip.h"
#include "video/VideoWriter.h"

namespace skel::cli {

struct VideoPlan {
    video::Rate rate;
    std::int64_t frames = 1;
    bool byFrame = false;  // --frames
    int first = 0;         // byFrame
    int step = 1;          // byFrame
    double start = 0.0;    // Otherwise: the first frame's time, in seconds.

    // The time frame k shows (not byFrame).
    double timeOf(std::int64_t k) const {
        return start + static_cast<double>(k) * rate.den / rate.num;
    }
};

// "" when --frames's frames (kSequence) are in the clip, else the error.
std::string checkFrames(const Clip& clip, const Moment& moment);

// The plan for a clip (empty: one frame of the model as it stands) from the
// moment (kFirstFrame or kSequence) and the video options. The span is the
// whole clip unless --time-range or --frames chooses one; the rate is --fps,
// or the clip's own capped at kMaxDefaultFps. "" when it fits the clip, or
// the error: what is out of range and the clip's range.
std::string planVideo(const Clip& clip, const Moment& moment, const VideoOptions& options,
                      VideoPlan& plan);

}  // namespace skel::cli
