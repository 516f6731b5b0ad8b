#include "cli/StatsCommand.h"

#include <charconv>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "cli/Commands.h"
#include "cli/StatsReport.h"
#include "cli/Usage.h"
#include "skeleton/analysis/Stats.h"

namespace skel::cli {

namespace {

// `text` as one finite number of at least `lo` into `out` ("" leaves it
// unset): "" when good, else the usage message, worded as Options.cpp words
// the render options'.
std::string parseValue(const char* option, const std::string& text, double lo,
                       const std::string& expected, std::optional<double>& out) {
    if (text.empty()) {
        return "";
    }
    double v = 0.0;
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, v);
    const bool number =
        r.ptr == end && (r.ec == std::errc() || r.ec == std::errc::result_out_of_range);
    if (!number || !(r.ec == std::errc() && std::isfinite(v) && v >= lo)) {
        return std::string(option) + " '" + text + "' is " + (number ? "out of range" : "invalid") +
               ": expected " + expected;
    }
    out = v;
    return "";
}

// Every option as text: "" when all are good, else the first one's message.
std::string parseOptions(const Args& args, StatsOptions& options) {
    Moment moment;
    if (std::string why = checkInputs(args.inputs); !why.empty()) {
        return why;
    }
    if (std::string why = parseMoment(args.moment, moment); !why.empty()) {
        return why;
    }
    options.up = moment.up == render::UpAxis::kZ ? 2 : 1;
    const StatsText& t = args.stats;
    constexpr double kAny = -std::numeric_limits<double>::infinity();
    std::string why =
        parseValue("--ground", t.ground, kAny, "a height along the up axis, in the figure's units",
                   options.ground);
    if (why.empty()) {
        why = parseValue("--contact-height", t.contactHeight, 0.0,
                         "a height of 0 or more above the ground, in the figure's units",
                         options.contactHeight);
    }
    if (why.empty()) {
        why =
            parseValue("--skate-speed", t.skateSpeed, 0.0,
                       "a speed of 0 or more, in the figure's units a second", options.skateSpeed);
    }
    return why;
}

}  // namespace

void declareStats(CLI::App& command, Args& args) {
    command
        .add_option("FILE", args.inputs.skelPath,
                    "BVH file with motion (told apart by content), or - for standard input")
        ->required();
    addGltfOptions(command, args);
    command.add_option("--up", args.moment.up, "The figure's up axis, y or z")
        ->capture_default_str();
    command.add_option("--ground", args.stats.ground,
                       "The ground's height along the up axis (default: estimated from the feet)");
    command.add_option("--feet", args.stats.feet,
                       "The feet, joint names separated by commas (default: the lowest leaf "
                       "joint on each side of the mirror plane at rest)");
    command.add_option("--contact-height", args.stats.contactHeight,
                       "A foot at most this high above the ground is in contact (default: 0.03 "
                       "of the figure's size)");
    command.add_option("--skate-speed", args.stats.skateSpeed,
                       "Skating above this speed, units a second (default: 0.3 of the figure's "
                       "size a second)");
    command.add_flag("--json", args.stats.json, "Print JSON instead of text");
}

int runStats(const Args& args) {
    StatsOptions options;
    if (const std::string why = parseOptions(args, options); !why.empty()) {
        return usageError(why, "stats");
    }
    SkeletalModel model;
    if (!loadSkeletonInput(args.inputs, model)) {
        return kExitInput;
    }
    if (model.clip().empty()) {
        std::cerr
            << model.sourceName()
            << ": error: no motion to measure: stats needs a clip with frames (BVH or glTF)\n";
        return kExitInput;
    }
    if (const std::string why = namedJoints("--feet", args.stats.feet, model, options.feet);
        !why.empty()) {
        return usageError(why, "stats");
    }
    MotionStats stats;
    Diagnostic diag;
    if (!computeStats(model, options, stats, &diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    std::cout << (args.stats.json ? statsJson(model, stats) : statsText(model, stats));
    return 0;
}

}  // namespace skel::cli
