#include "cli/StatsReport.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace skel::cli {

namespace {

constexpr std::size_t kLineWidth = 100;  // Where the list of contacts wraps.

// A number as %g prints it: "0.0083333", "22.925".
std::string g(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

const char* axisName(int up) {
    return up == 2 ? "z" : "y";
}

const char* sideName(int side) {
    return side > 0 ? "left" : "right";
}

std::string jointText(const SkeletalModel& model, int joint) {
    return "joint " + std::to_string(joint) + " (" + model.jointName(joint) + ")";
}

// "given" or how the default was made.
std::string thresholdsText(const MotionStats& s) {
    std::ostringstream out;
    out << "ground " << g(s.ground) << " along " << axisName(s.up)
        << (s.groundGiven    ? " (given)"
            : s.feet.empty() ? " (estimated: the 5th percentile of the lowest joint's height, "
                               "there being no feet)"
                             : " (estimated: the 5th percentile of the lowest foot's height)")
        << "\ncontact height " << g(s.contactHeight)
        << (s.contactHeightGiven ? " (given)" : " (default: 0.03 of the size)") << ", skate speed "
        << g(s.skateSpeed) << "/s"
        << (s.skateSpeedGiven ? " (given)" : " (default: 0.3 of the size a second)") << '\n';
    return out.str();
}

std::string footText(const SkeletalModel& model, const MotionStats& s, const FootStats& foot) {
    std::ostringstream out;
    out << "foot " << model.jointName(foot.joint) << " (joint " << foot.joint
        << (foot.side != 0 ? std::string(", ") + sideName(foot.side) : std::string()) << "): "
        << "in contact in " << foot.contactFrames << " of " << counted(s.frames, "frame") << ", "
        << counted(foot.contacts.size(), "interval") << '\n';
    out << "  foot skating: ";
    if (!foot.skating.absent.empty()) {
        out << "absent (" << foot.skating.absent << ")\n";
    } else {
        out << "mean speed " << g(foot.skating.meanSpeed) << "/s over "
            << counted(foot.skating.frames, "frame") << ", " << g(100.0 * foot.skating.share)
            << "% above " << g(s.skateSpeed) << "/s\n";
    }
    if (!foot.contacts.empty()) {
        // As many a line as fit in kLineWidth columns, the rest indented below.
        std::string line = "  contacts: frames";
        const char* sep = " ";
        for (const ContactInterval& c : foot.contacts) {
            const std::string item = std::to_string(c.first) + "-" + std::to_string(c.last) + " (" +
                                     g(c.first * s.frameTime) + "-" + g(c.last * s.frameTime) +
                                     " s)";
            if (line.size() + std::string(sep).size() + item.size() > kLineWidth && *sep == ',') {
                out << line << ",\n";
                line = "    " + item;
            } else {
                line += sep + item;
            }
            sep = ", ";
        }
        out << line << '\n';
    }
    return out.str();
}

// Penetration, jitter, bone length drift and the path, a line each.
std::string motionText(const SkeletalModel& model, const MotionStats& s) {
    std::ostringstream out;
    out << "penetration: " << g(s.penetration.depth);
    if (s.penetration.joint >= 0) {
        out << " at frame " << s.penetration.frame << ", " << jointText(model, s.penetration.joint);
    } else {
        out << " (no joint goes under the ground)";
    }
    out << "\njitter: ";
    if (s.jitter.absent.empty()) {
        out << "mean jerk " << g(s.jitter.meanJerk) << "/s^3";
    } else {
        out << "absent (" << s.jitter.absent << ")";
    }
    out << "\nbone length drift: ";
    if (s.boneLengthDrift.absent.empty()) {
        out << g(s.boneLengthDrift.largest) << " (the largest: the bone to "
            << jointText(model, s.boneLengthDrift.joint) << ")";
    } else {
        out << "absent (" << s.boneLengthDrift.absent << ")";
    }
    out << "\npath: ";
    if (s.path.absent.empty()) {
        out << "the root went " << g(s.path.length) << " along the ground, mean speed "
            << g(s.path.meanSpeed) << "/s";
    } else {
        out << "absent (" << s.path.absent << ")";
    }
    out << '\n';
    return out.str();
}

// The object of a statistic: its numbers, or {"absent": why}.
nlohmann::json absentOr(const std::string& absent, nlohmann::json present) {
    return absent.empty() ? present : nlohmann::json{{"absent", absent}};
}

nlohmann::json footJson(const SkeletalModel& model, const MotionStats& s, const FootStats& foot) {
    nlohmann::json contacts = nlohmann::json::array();
    for (const ContactInterval& c : foot.contacts) {
        contacts.push_back({{"first_frame", c.first},
                            {"last_frame", c.last},
                            {"start", c.first * s.frameTime},
                            {"end", c.last * s.frameTime}});
    }
    nlohmann::json out = {
        {"name", model.jointName(foot.joint)},
        {"joint", foot.joint},
        {"contact_frames", foot.contactFrames},
        {"contacts", contacts},
        {"foot_skating", absentOr(foot.skating.absent, {{"mean_speed", foot.skating.meanSpeed},
                                                        {"share_above", foot.skating.share},
                                                        {"frames", foot.skating.frames}})}};
    if (foot.side != 0) {
        out["side"] = sideName(foot.side);
    }
    return out;
}

}  // namespace

std::string statsText(const SkeletalModel& model, const MotionStats& s) {
    std::ostringstream out;
    out << model.sourceName() << ": " << counted(s.frames, "frame") << " of " << g(s.frameTime)
        << " s (" << g((s.frames - 1) * s.frameTime) << " s), " << counted(s.joints, "joint")
        << ", up " << axisName(s.up) << ", size " << g(s.size) << '\n'
        << thresholdsText(s);
    if (s.feet.empty()) {
        out << "feet: none found (" << s.feetAbsent << "): give --feet\n";
    }
    for (const FootStats& foot : s.feet) {
        out << footText(model, s, foot);
    }
    out << motionText(model, s);
    return out.str();
}

std::string statsJson(const SkeletalModel& model, const MotionStats& s) {
    nlohmann::json feet = nlohmann::json::array();
    for (const FootStats& foot : s.feet) {
        feet.push_back(footJson(model, s, foot));
    }
    nlohmann::json pen = {{"depth", s.penetration.depth}};
    if (s.penetration.joint >= 0) {
        pen["frame"] = s.penetration.frame;
        pen["joint"] = s.penetration.joint;
        pen["name"] = model.jointName(s.penetration.joint);
    }
    const int drifting = s.boneLengthDrift.joint;
    nlohmann::json out = {
        {"file", model.sourceName()},
        {"frames", s.frames},
        {"frame_time", s.frameTime},
        {"joints", s.joints},
        {"up", axisName(s.up)},
        {"size", s.size},
        {"ground", {{"height", s.ground}, {"estimated", !s.groundGiven}}},
        {"contact_height", s.contactHeight},
        {"skate_speed", s.skateSpeed},
        {"feet", feet},
        {"penetration", pen},
        {"jitter", absentOr(s.jitter.absent, {{"mean_jerk", s.jitter.meanJerk}})},
        {"bone_length_drift",
         absentOr(s.boneLengthDrift.absent,
                  {{"largest", s.boneLengthDrift.largest},
                   {"joint", drifting},
                   {"name", drifting >= 0 ? model.jointName(drifting) : std::string()}})},
        {"path",
         absentOr(s.path.absent, {{"length", s.path.length}, {"mean_speed", s.path.meanSpeed}})}};
    if (s.feet.empty()) {
        out["feet_absent"] = s.feetAbsent;
    }
    // Names that are not UTF-8 are written with U+FFFD, not thrown at.
    return out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace skel::cli
