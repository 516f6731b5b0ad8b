#include "cli/Inputs.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string_view>
#include <vector>

#include "skeleton/formats/DefaultSkeleton.h"
#include "skeleton/formats/Files.h"
#include "skeleton/formats/Pose.h"
#include "skeleton/model/JointNames.h"

namespace skel::cli {

std::string checkInputs(const Inputs& in) {
    if (in.skelPath == "-" && in.posePath == "-") {
        return "FILE and --pose cannot both be '-': standard input can be read once";
    }
    return "";
}

bool loadSkeletonInput(const Inputs& in, SkeletalModel& model) {
    Diagnostic diag;
    bool ok = true;
    if (in.skelPath.empty()) {
        ok = model.loadSkeletonFromText(defaultSkeletonText(), kDefaultSkeletonName, &diag);
    } else {
        ok = model.loadSkeleton(in.skelPath.c_str(), in.gltf, &diag);
    }
    if (!ok) {
        std::cerr << diag.str() << '\n';
        return false;
    }
    for (const std::string& warning : model.loadWarnings()) {
        std::cerr << warning << '\n';
    }
    return true;
}

bool applyMoment(const Moment& moment, SkeletalModel& model) {
    Diagnostic diag;
    const Clip& clip = model.clip();
    if (moment.kind == Moment::Kind::kFrame && !(moment.frame == 0 && clip.empty()) &&
        !model.setFrame(moment.frame, &diag)) {
        std::cerr << diag.str() << '\n';
        return false;
    }
    if (moment.kind == Moment::Kind::kTime) {
        // Half a frame past the end still rounds to the last frame: the
        // duration check prints, rounded, is always accepted.
        if (!(moment.time <= clip.duration() + (clip.empty() ? 0.0 : clip.frameTime / 2))) {
            char lasts[64];
            std::snprintf(lasts, sizeof lasts, "%g", clip.duration());
            std::cerr << model.sourceName() << ": error: time " << moment.time
                      << " s is out of range: "
                      << (clip.empty()
                              ? std::string("the model has no motion (only time 0)")
                              : "the clip lasts " + std::string(lasts) + " s (0.." + lasts + ")")
                      << '\n';
            return false;
        }
        model.setTime(moment.time);
    }
    return true;
}

bool loadPoseInput(const Inputs& in, SkeletalModel& model) {
    if (in.posePath.empty()) {
        return true;
    }
    // Parsed as it is read, so a bad line stops the reading there.
    Diagnostic diag;
    std::vector<std::string> warnings;
    if (!model.loadPose(in.posePath.c_str(), &diag, &warnings)) {
        std::cerr << diag.str() << '\n';
        return false;
    }
    for (const std::string& warning : warnings) {
        std::cerr << warning << '\n';
    }
    return true;
}

std::string namedJoints(const std::string& option, const std::string& text,
                        const SkeletalModel& model, std::vector<int>& out) {
    std::vector<std::string_view> names;
    for (std::size_t j = 0; j < model.jointCount(); ++j) {
        names.push_back(model.jointName(static_cast<int>(j)));
    }
    const JointNames lookup(std::move(names));
    const std::size_t first = out.size();
    std::string_view rest(text);
    while (!text.empty()) {
        const std::size_t comma = rest.find(',');
        const std::string name(rest.substr(0, comma));
        const NameMatch match = lookup.find(name);
        if (!match.found()) {
            return option + " '" + text + "': no joint of " + model.sourceName() + " is called '" +
                   name + "'";
        }
        if (!match.unique()) {
            return option + " '" + text + "': several joints of " + model.sourceName() +
                   " are called '" + name + "' (" + std::to_string(match.first) + " and " +
                   std::to_string(match.second) + ")";
        }
        if (std::find(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), match.first) !=
            out.end()) {
            return option + " '" + text + "': '" + name + "' is named twice";
        }
        out.push_back(match.first);
        if (comma == std::string_view::npos) {
            break;
        }
        rest.remove_prefix(comma + 1);
    }
    return "";
}

bool loadInputs(const Inputs& in, const Moment& moment, SkeletalModel& model) {
    Inputs exact = in;
    if (moment.kind == Moment::Kind::kTime) {
        exact.gltf.exactTime = moment.time;
    }
    return loadSkeletonInput(exact, model) && applyMoment(moment, model) &&
           loadPoseInput(in, model);
}

}  // namespace skel::cli
