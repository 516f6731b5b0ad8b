#include "cli/ClipOptions.h"

#include <charconv>
#include <cmath>

namespace skel::cli {

namespace {

// A whole decimal integer, or false.
bool wholeInt(const std::string& s, int& out) {
    const char* end = s.data() + s.size();
    const auto r = std::from_chars(s.data(), end, out);
    return !s.empty() && r.ec == std::errc() && r.ptr == end;
}

std::string parseRange(const std::string& s, ClipPlan& plan) {
    const std::string named = "--range '" + s + "'";
    const std::size_t colon = s.find(':');
    if (s.empty()) {
        return named + " is empty: expected FIRST:LAST frames, from 0, both included";
    }
    if (colon == std::string::npos || !wholeInt(s.substr(0, colon), plan.first) ||
        !wholeInt(s.substr(colon + 1), plan.last)) {
        return named + " is invalid: expected FIRST:LAST frames, from 0, both included (e.g. 0:99)";
    }
    if (plan.first < 0) {
        return named + " starts before frame 0";
    }
    if (plan.first > plan.last) {
        return named + " is reversed: the first frame must not be after the last (give --reverse " +
               "to play it backwards)";
    }
    plan.trim = true;
    return "";
}

std::string parseFps(const std::string& s, ClipPlan& plan) {
    const char* end = s.data() + s.size();
    double v = 0.0;
    const auto r = std::from_chars(s.data(), end, v);
    if (s.empty() || r.ec == std::errc::invalid_argument || r.ptr != end) {
        return "--fps '" + s + "' is invalid: expected a rate in frames a second, above 0";
    }
    if (r.ec != std::errc() || !std::isfinite(v) || v <= 0.0) {
        return "--fps '" + s + "' is out of range: expected a rate in frames a second, above 0";
    }
    plan.fps = v;
    return "";
}

}  // namespace

void declareClipOptions(CLI::App& command, ClipText& text) {
    command.add_option_function<std::string>(
        "--range",
        [&text](const std::string& s) {
            text.range = s;
            text.hasRange = true;
        },
        "Keep frames A:B of the clip, from 0, both included (e.g. 120:359)");
    command.add_flag("--reverse", text.reverse, "Write the frames in the opposite order");
    command.add_option("--fps", text.fps,
                       "Resample to this frame rate, interpolated as the viewer plays (slerp)");
}

std::string parseClipOptions(const ClipText& text, ClipPlan& plan) {
    plan = ClipPlan{};
    plan.reverse = text.reverse;
    std::string why;
    if (text.hasRange) {
        why = parseRange(text.range, plan);
    }
    if (why.empty() && !text.fps.empty()) {
        why = parseFps(text.fps, plan);
    }
    return why;
}

std::string applyClipOptions(const ClipPlan& plan, const ClipLayout& layout, Clip& clip) {
    Clip out = clip;
    if (plan.trim) {
        const std::string why = trimClip(out, plan.first, plan.last);
        if (!why.empty()) {
            return "--range '" + std::to_string(plan.first) + ":" + std::to_string(plan.last) +
                   "' is past the clip's end: it has " + std::to_string(clip.frameCount) +
                   (clip.frameCount == 1
                        ? " frame (0)"
                        : " frames (0.." + std::to_string(clip.frameCount - 1) + ")");
        }
    }
    if (plan.reverse) {
        reverseClip(out);
    }
    if (plan.fps > 0.0) {
        const std::string why = resampleClip(layout, plan.fps, out);
        if (!why.empty()) {
            return "--fps: " + why;
        }
    }
    clip = std::move(out);
    return "";
}

}  // namespace skel::cli
