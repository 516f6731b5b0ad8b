#include "cli/PictureOptions.h"

#include <charconv>
#include <cmath>
#include <string_view>

#include "cli/Inputs.h"

namespace skel::cli {

namespace {

// A whole number, 0 or more, within an int.
bool wholeNumber(std::string_view text, int& out) {
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, out);
    return !text.empty() && r.ec == std::errc() && r.ptr == end && out >= 0;
}

// One finite number in [lo, hi].
bool number(std::string_view text, double lo, double hi, double& out) {
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, out);
    return !text.empty() && r.ec == std::errc() && r.ptr == end && std::isfinite(out) &&
           out >= lo && out <= hi;
}

std::string parseStrobe(const std::string& s, PictureChoice& out) {
    const auto a = s.find(':');
    const auto b = a == std::string::npos ? a : s.find(':', a + 1);
    const std::string_view v(s);
    const bool ok = b != std::string::npos && wholeNumber(v.substr(0, a), out.first) &&
                    wholeNumber(v.substr(a + 1, b - a - 1), out.last) &&
                    wholeNumber(v.substr(b + 1), out.step);
    if (!ok) {
        return "--strobe '" + s + "' is invalid: expected FIRST:LAST:STEP, frame numbers (e.g. " +
               "0:600:60)";
    }
    if (out.step == 0) {
        return "--strobe '" + s + "': STEP is 0: expected a STEP of 1 or more";
    }
    if (out.last < out.first) {
        return "--strobe '" + s + "' is reversed: LAST " + std::to_string(out.last) +
               " is before FIRST " + std::to_string(out.first) + " (expected FIRST <= LAST)";
    }
    out.strobe = true;
    return "";
}

std::string parseTrail(const std::string& s, PictureChoice& out) {
    const auto colon = s.rfind(':');
    out.trailNames = s.substr(0, colon);
    if (colon != std::string::npos &&
        !number(std::string_view(s).substr(colon + 1), 1e-6, 1e6, out.trailSeconds)) {
        return "--trail '" + s +
               "' is invalid: expected NAMES or NAMES:SECONDS, joint names separated by commas "
               "and a time window above 0 (e.g. LeftFoot,RightHand:1.5)";
    }
    if (out.trailNames.empty()) {
        return "--trail '" + s + "' names no joint: expected NAMES[:SECONDS] (e.g. LeftFoot)";
    }
    return "";
}

}  // namespace

void declarePictureOptions(CLI::App& command, PictureText& text) {
    command.add_flag("--ground", text.ground, "Draw the ground grid (the default for clips)");
    command.add_flag("--no-ground", text.noGround, "Draw no ground grid");
    text.strobeOption =
        command.add_option("--strobe", text.strobe,
                           "Frames FIRST:LAST:STEP drawn into one image, in time order, the older "
                           "fainter");
    command.add_option("--spread", text.spread,
                       "Strobe: each figure this much further along the ground's x than the one "
                       "before, in the figure's units (default 0)");
    command.add_option("--fade", text.fade,
                       "Strobe: how far the oldest figure is blended towards the background, 0 "
                       "to 1 (default 0.7)");
    text.trailOption = command.add_option(
        "--trail", text.trail,
        "Joints' paths, NAMES[:SECONDS]: names separated by commas, over SECONDS "
        "before and after the frame (default: the whole clip)");
    command.add_flag("--contacts", text.contacts,
                     "Footprints on the ground where a foot is in contact (as stats finds them)");
    command.add_flag("--labels", text.labels,
                     "The joints' names (a .skel's numbers) beside them, as the window's labels");
}

std::string parsePictures(const PictureText& text, PictureChoice& out) {
    if (text.ground && text.noGround) {
        return "--ground and --no-ground contradict each other: give one of them";
    }
    out.ground = text.ground ? 1 : text.noGround ? 0 : -1;
    const auto emptied = [](const CLI::Option* o, const std::string& value) {
        return o && o->count() > 0 && value.empty();
    };
    if (emptied(text.strobeOption, text.strobe)) {
        return "--strobe '' is empty: expected FIRST:LAST:STEP, frame numbers (e.g. 0:600:60)";
    }
    if (emptied(text.trailOption, text.trail)) {
        return "--trail '' is empty: expected NAMES[:SECONDS] (e.g. LeftFoot)";
    }
    if (!text.strobe.empty()) {
        if (const std::string why = parseStrobe(text.strobe, out); !why.empty()) {
            return why;
        }
    } else if (!text.spread.empty() || !text.fade.empty()) {
        return "--spread and --fade are for a strobe: give --strobe FIRST:LAST:STEP";
    }
    double v = 0.0;
    if (!text.spread.empty()) {
        if (!number(text.spread, -1e9, 1e9, v)) {
            return "--spread '" + text.spread +
                   "' is invalid: expected a distance in the figure's units (e.g. 30)";
        }
        out.spread = static_cast<float>(v);
    }
    if (!text.fade.empty()) {
        if (!number(text.fade, 0.0, 1.0, v)) {
            return "--fade '" + text.fade + "' is invalid: expected a share from 0 to 1";
        }
        out.fade = static_cast<float>(v);
    }
    out.contacts = text.contacts;
    out.labels = text.labels;
    return text.trail.empty() ? "" : parseTrail(text.trail, out);
}

std::string resolvePictures(const PictureChoice& choice, const SkeletalModel& model,
                            render::UpAxis up, render::PictureOptions& out, bool& usage) {
    usage = true;
    out.up = up;
    out.ground = choice.ground < 0 ? render::groundByDefault(model) : choice.ground == 1;
    out.footprints = choice.contacts;
    out.labels = choice.labels;
    out.trailWindow = choice.trailSeconds;
    if (!choice.trailNames.empty()) {
        const std::string why = namedJoints("--trail", choice.trailNames, model, out.trails);
        if (!why.empty()) {
            return why;
        }
    }
    usage = false;
    const Clip& clip = model.clip();
    if ((choice.strobe || choice.contacts || !out.trails.empty()) && clip.empty()) {
        return "no motion: --strobe, --trail and --contacts need a clip with frames (BVH or glTF)";
    }
    if (choice.strobe) {
        if (choice.last >= clip.frameCount) {
            return "--strobe asks for frame " + std::to_string(choice.last) +
                   ", but the clip has " +
                   counted(static_cast<std::size_t>(clip.frameCount), "frame") + " (0.." +
                   std::to_string(clip.frameCount - 1) + ")";
        }
        out.strobe =
            render::planStrobe(choice.first, choice.last, choice.step, clip.frameTime, choice.fade,
                               choice.spread, render::kSkeletonColour, out.background);
    }
    return "";
}

}  // namespace skel::cli
