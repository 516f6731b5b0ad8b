#include "cli/CompareCommand.h"

#include <iostream>
#include <string_view>
#include <vector>

#include "cli/Commands.h"
#include "cli/CompareReport.h"
#include "cli/Usage.h"
#include "skeleton/scene/Scene.h"

namespace skel::cli {

namespace {

// --align as typed: "" or the usage message.
std::string parseAlign(const std::string& text, Align& out) {
    if (text == "none") {
        out = Align::kNone;
    } else if (text == "root") {
        out = Align::kRoot;
    } else if (text == "first") {
        out = Align::kFirst;
    } else {
        return "--align '" + text + "' is invalid: expected none, root or first";
    }
    return "";
}

// A warning when the two figures' spans (skeletonSpan) differ by more than
// half: distances then mix two units.
void warnOfUnits(const SkeletalModel& a, const SkeletalModel& b) {
    const double ratio = skeletonSpan(b) / skeletonSpan(a);
    if (ratio > 1.5 || ratio < 1.0 / 1.5) {
        std::cerr << b.sourceName() << ": warning: its figure is " << ratio << " times as large as "
                  << a.sourceName() << "'s (another unit?): distances are in the files' units as "
                  << "they are\n";
    }
}

}  // namespace

void declareCompare(CLI::App& command, Args& args) {
    command
        .add_option("A", args.compare.a,
                    "The clip compared against (BVH or glTF, or - for standard input)")
        ->required();
    command
        .add_option("B", args.compare.b, "The clip compared with it, sampled at A's frame times")
        ->required();
    command
        .add_option("--align", args.compare.align,
                    "none, root (remove each frame's root position) or first (remove the first "
                    "frame's)")
        ->capture_default_str();
    command.add_option("--joints", args.compare.joints,
                       "Compare only these joints of A, names separated by commas (default: all)");
    command.add_flag("--json", args.compare.json, "Print JSON instead of text");
    addGltfOptions(command, args);  // For A and B alike.
}

int runCompare(const Args& args) {
    const CompareText& t = args.compare;
    Align align = Align::kNone;
    std::string why = t.a == "-" && t.b == "-"
                          ? "A and B cannot both be '-': standard input can be read once"
                          : parseAlign(t.align, align);
    if (!why.empty()) {
        return usageError(why, "compare");
    }
    SkeletalModel a;
    SkeletalModel b;
    const GltfOptions& gltf = args.inputs.gltf;
    if (!loadSkeletonInput(Inputs{t.a, "", gltf}, a) ||
        !loadSkeletonInput(Inputs{t.b, "", gltf}, b)) {
        return kExitInput;
    }
    std::vector<int> joints;
    if (const std::string bad = namedJoints("--joints", t.joints, a, joints); !bad.empty()) {
        return usageError(bad, "compare");
    }
    JointMatch match;
    std::string error;
    if (!matchJoints(a, b, joints, match, &error)) {
        std::cerr << b.sourceName() << ": error: " << error << '\n';
        return kExitInput;
    }
    warnOfUnits(a, b);
    const Comparison c = compareClips(a, b, match, align);
    std::cout << (t.json ? compareJson(a, b, match, align, c) : compareText(a, b, match, align, c));
    return 0;
}

}  // namespace skel::cli
