#include "cli/VideoPlan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace skel::cli {

namespace {

std::string g(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

}  // namespace

std::string checkFrames(const Clip& clip, const Moment& moment) {
    const int frames = std::max(1, clip.frameCount);
    if (moment.last < frames) {
        return "";
    }
    return "--frames " + std::to_string(moment.frame) + ":" + std::to_string(moment.last) +
           " is out of range: " +
           (clip.empty() ? std::string("the model has no motion (only frame 0)")
                         : "the clip has " + std::to_string(frames) + " frames (0.." +
                               std::to_string(frames - 1) + ")");
}

std::string planVideo(const Clip& clip, const Moment& moment, const VideoOptions& options,
                      VideoPlan& plan) {
    const double clipFps = 1.0 / clip.frameTime;
    if (moment.kind == Moment::Kind::kSequence) {
        if (std::string why = checkFrames(clip, moment); !why.empty()) {
            return why;
        }
        plan.byFrame = true;
        plan.first = moment.frame;
        plan.step = moment.step;
        plan.frames = (moment.last - moment.frame) / moment.step + 1;
        plan.rate = video::rateFor(clipFps / moment.step);
        return "";
    }
    plan.byFrame = false;
    plan.rate = video::rateFor(options.fps > 0 ? options.fps : std::min(clipFps, kMaxDefaultFps));
    const double duration = clip.duration();
    double start = 0.0;
    double end = duration;
    if (options.hasRange) {
        // Half a frame past the end is the last frame, as for --time.
        if (!(options.end <= duration + (clip.empty() ? 0.0 : clip.frameTime / 2))) {
            return "--time-range " + g(options.start) + ":" + g(options.end) +
                   " is out of range: " +
                   (clip.empty() ? std::string("the model has no motion (only time 0)")
                                 : "the clip lasts " + g(duration) + " s (0.." + g(duration) + ")");
        }
        start = options.start;
        end = std::min(options.end, duration);
        start = std::min(start, end);
    }
    plan.start = start;
    plan.frames = video::framesBetween(start, end, plan.rate);
    return "";
}

}  // namespace skel::cli
