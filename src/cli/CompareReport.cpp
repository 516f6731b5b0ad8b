#include "cli/CompareReport.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace skel::cli {

namespace {

// A number as %.6g prints it: "0", "13", "0.0012345".
std::string g(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// A's name of joint k of the comparison, and B's when it differs.
std::string jointLabel(const SkeletalModel& a, const SkeletalModel& b, const JointDifference& j) {
    const std::string& nameA = a.jointName(j.joint);
    const std::string& nameB = b.jointName(j.jointB);
    return nameA == nameB ? nameA : nameA + " / " + nameB;
}

std::string header(const SkeletalModel& a, const SkeletalModel& b, const JointMatch& match,
                   Align align, const Comparison& c) {
    std::ostringstream out;
    out << a.sourceName() << " vs " << b.sourceName() << ": " << counted(c.joints.size(), "joint")
        << " matched by " << (match.byName ? "name" : "order") << ", " << counted(c.frames, "frame")
        << " at "
        << "the first file's frame times (" << g(1.0 / c.frameTime) << " fps), align "
        << alignName(align) << '\n';
    return out.str();
}

}  // namespace

const char* alignName(Align align) {
    switch (align) {
        case Align::kRoot:
            return "root";
        case Align::kFirst:
            return "first";
        case Align::kNone:
            break;
    }
    return "none";
}

std::string compareText(const SkeletalModel& a, const SkeletalModel& b, const JointMatch& match,
                        Align align, const Comparison& c) {
    std::ostringstream out;
    out << header(a, b, match, align, c);
    std::size_t width = 5;  // "joint"
    for (const JointDifference& j : c.joints) {
        width = std::max(width, jointLabel(a, b, j).size());
    }
    char line[512];
    std::snprintf(line, sizeof line, "%-*s %13s %13s %7s %13s\n", static_cast<int>(width), "joint",
                  "mean distance", "max distance", "(frame)", "mean rotation");
    out << line;
    for (const JointDifference& j : c.joints) {
        std::snprintf(line, sizeof line, "%-*s %13s %13s %7s %12s°\n", static_cast<int>(width),
                      jointLabel(a, b, j).c_str(), g(j.meanDistance).c_str(),
                      g(j.maxDistance).c_str(), ("(" + std::to_string(j.maxFrame) + ")").c_str(),
                      g(j.meanRotationDeg).c_str());
        out << line;
    }
    out << "MPJPE " << g(c.mpjpe) << " (" << a.sourceName() << "'s units), mean rotation "
        << g(c.meanRotationDeg) << "°\n";
    if (!c.joints.empty()) {
        const JointDifference& w = c.joints[c.worst];
        out << "largest distance " << g(w.maxDistance) << ": frame " << w.maxFrame << " ("
            << g(w.maxFrame * c.frameTime) << " s), joint " << jointLabel(a, b, w) << '\n';
    }
    return out.str();
}

std::string compareJson(const SkeletalModel& a, const SkeletalModel& b, const JointMatch& match,
                        Align align, const Comparison& c) {
    nlohmann::json joints = nlohmann::json::array();
    for (const JointDifference& j : c.joints) {
        joints.push_back({{"name", a.jointName(j.joint)},
                          {"name_b", b.jointName(j.jointB)},
                          {"mean_distance", j.meanDistance},
                          {"max_distance", j.maxDistance},
                          {"max_frame", j.maxFrame},
                          {"mean_rotation_deg", j.meanRotationDeg}});
    }
    nlohmann::json out = {{"a", a.sourceName()},
                          {"b", b.sourceName()},
                          {"matched_by", match.byName ? "name" : "order"},
                          {"align", alignName(align)},
                          {"frames", c.frames},
                          {"frame_time", c.frameTime},
                          {"mpjpe", c.mpjpe},
                          {"mean_rotation_deg", c.meanRotationDeg},
                          {"joints", joints}};
    if (!c.joints.empty()) {
        const JointDifference& w = c.joints[c.worst];
        out["worst"] = {{"joint", a.jointName(w.joint)},
                        {"frame", w.maxFrame},
                        {"time", w.maxFrame * c.frameTime},
                        {"distance", w.maxDistance}};
    }
    return out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace skel::cli
