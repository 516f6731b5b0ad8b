// skeleton-cli: check, dump, render, convert and mirror skeletons (.skel, BVH) from the shell.
//
// Exit status: 0 success; 1 bad input, reported as FILE[:LINE[:COL]]: error:
// WHAT; 2 bad usage, reported on one line as skeleton-cli: error: WHAT.
//
// main() declares the commands and their options (CLI11 splits the words),
// each command's options are checked here as text (Options.h's table of
// ranges), and then one function per command runs it. A new command is one
// more add_subcommand block in main() and one more run function.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "cli/FrameWriter.h"
#include "cli/JsonDump.h"
#include "cli/Options.h"
#include "headless/OffscreenRender.h"
#include "image/Image.h"
#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/DefaultSkeleton.h"
#include "skeleton/formats/Export.h"
#include "skeleton/formats/Files.h"
#include "skeleton/model/Bounds.h"
#include "skeleton/model/SkeletalModel.h"
#include "skeleton/posing/Mirror.h"

namespace {

constexpr int kExitInput = 1;
constexpr int kExitUsage = 2;

// Prints a usage error on one line, pointing to the command's help.
int usageError(const std::string& what, const std::string& command) {
    std::cerr << "skeleton-cli: error: " << what << " (see 'skeleton-cli "
              << (command.empty() ? "" : command + " ") << "--help')\n";
    return kExitUsage;
}

// What a command reads: a skeleton (empty: the built-in figure) and an
// optional pose, either of which may be "-" for standard input.
struct Inputs {
    std::string skelPath;
    std::string posePath;
};

// Usage errors of the input paths, or an empty string.
std::string checkInputs(const Inputs& in) {
    if (in.skelPath == "-" && in.posePath == "-") {
        return "FILE and --pose cannot both be '-': standard input can be read once";
    }
    return "";
}

// Reads the skeleton into `model` (its matrices computed), printing its
// warnings. Prints the error and returns false when it fails.
bool loadSkeletonInput(const Inputs& in, SkeletalModel& model) {
    skel::Diagnostic diag;
    bool ok = true;
    if (in.skelPath.empty()) {
        ok = model.loadSkeletonFromText(skel::defaultSkeletonText(), skel::kDefaultSkeletonName,
                                        &diag);
    } else {
        ok = model.loadSkeleton(in.skelPath.c_str(), &diag);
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

// Samples the moment a command asked for (not a sequence). Prints the error
// and returns false when the clip has no such frame or time.
bool applyMoment(const skel::cli::Moment& moment, SkeletalModel& model) {
    using Kind = skel::cli::Moment::Kind;
    skel::Diagnostic diag;
    const skel::Clip& clip = model.clip();
    if (moment.kind == Kind::kFrame && !(moment.frame == 0 && clip.empty()) &&
        !model.setFrame(moment.frame, &diag)) {
        std::cerr << diag.str() << '\n';
        return false;
    }
    if (moment.kind == Kind::kTime) {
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

// Applies the pose file, if any, printing its warnings (a pose saved for
// another skeleton). Prints the error and returns false when it fails.
bool loadPoseInput(const Inputs& in, SkeletalModel& model) {
    if (in.posePath.empty()) {
        return true;
    }
    skel::Diagnostic diag;
    std::string text;
    std::vector<std::string> warnings;
    if (!skel::readFile(in.posePath, skel::kMaxPoseFileBytes, text, diag) ||
        !model.loadPoseFromText(text, skel::inputName(in.posePath), &diag, &warnings)) {
        std::cerr << diag.str() << '\n';
        return false;
    }
    for (const std::string& warning : warnings) {
        std::cerr << warning << '\n';
    }
    return true;
}

// The skeleton, at the moment asked for, with the pose applied.
bool loadInputs(const Inputs& in, const skel::cli::Moment& moment, SkeletalModel& model) {
    return loadSkeletonInput(in, model) && applyMoment(moment, model) && loadPoseInput(in, model);
}

// "1 joint", "2 joints", "0 bones".
std::string counted(std::size_t n, const char* noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

// A number as %g prints it: "0.0083333", "22.925".
std::string g(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

int runCheck(const Inputs& in) {
    SkeletalModel model;
    if (!loadSkeletonInput(in, model)) {
        return kExitInput;
    }
    std::cout << model.sourceName() << ": " << counted(model.jointCount(), "joint") << ", "
              << counted(model.boneCount(), "bone") << ", depth " << model.maxDepth()
              << ", root joint " << model.rootIndex();
    if (model.format() == SkeletalModel::Format::kBvh) {
        std::size_t ends = 0;
        for (const Joint* j : model.joints()) {
            ends += j->endSite ? 1 : 0;
        }
        const skel::Clip& clip = model.clip();
        std::cout << " (" << model.jointName(model.rootIndex()) << "); "
                  << counted(ends, "End Site") << ", "
                  << counted(static_cast<std::size_t>(clip.channelCount), "channel") << ", "
                  << counted(static_cast<std::size_t>(clip.frameCount), "frame") << " of "
                  << g(clip.frameTime) << " s (" << g(1.0 / clip.frameTime) << " fps), "
                  << g(clip.duration()) << " s";
    }
    std::cout << '\n' << model.sourceName() << ": " << skel::findSymmetry(model).describe() << '\n';
    return 0;
}

int runDump(const Inputs& in, const skel::cli::Moment& moment) {
    SkeletalModel model;
    if (!loadInputs(in, moment, model)) {
        return kExitInput;
    }
    if (!skel::cli::dumpJson(model, stdout)) {
        std::cerr << skel::kStdoutName << ": error: cannot write: " << std::strerror(errno) << '\n';
        return kExitInput;
    }
    return 0;
}

// The renderer, ready, with the size checked against what it can draw.
// Prints the error and returns its exit status, or 0.
int startRenderer(skel::headless::OffscreenRenderer& renderer,
                  const skel::cli::RenderSettings& settings) {
    std::string error;
    if (!renderer.init(&error)) {
        std::cerr << "skeleton-cli: error: " << error << '\n';
        return kExitInput;
    }
    const int maxSize = renderer.maxImageSize();
    if (settings.width > maxSize || settings.height > maxSize) {
        return usageError(skel::cli::sizeError(settings.sizeText, maxSize), "render");
    }
    return 0;
}

int runRender(const Inputs& in, const skel::cli::Moment& moment, const std::string& output,
              const skel::cli::RenderSettings& settings) {
    SkeletalModel model;
    if (!loadInputs(in, moment, model)) {
        return kExitInput;
    }
    skel::headless::OffscreenRenderer renderer;
    if (const int status = startRenderer(renderer, settings)) {
        return status;
    }
    std::string error;
    skel::Image image;
    const skel::render::Fit fit = skel::render::fitFor(model, moment.up);
    if (!renderer.render(model, settings.view, settings.width, settings.height,
                         skel::render::Style{}, image, &error, -1, &fit)) {
        std::cerr << "skeleton-cli: error: " << error << '\n';
        return kExitInput;
    }
    skel::Diagnostic diag;
    if (!skel::writePng(output, image, diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    if (!skel::isStandardOutput(output)) {  // The PNG itself went there.
        std::cout << output << '\n';
    }
    return 0;
}

// render --frames A:B[:STEP] -o DIR: one PNG a frame, DIR/frame_00000.png
// and on, numbered by frame. One context renders every frame while a second
// thread encodes and writes the one before.
int runRenderSequence(const Inputs& in, const skel::cli::Moment& moment, const std::string& dir,
                      const skel::cli::RenderSettings& settings) {
    SkeletalModel model;
    if (!loadSkeletonInput(in, model) || !loadPoseInput(in, model)) {
        return kExitInput;
    }
    const skel::Pose pose = model.pose();
    const int frames = std::max(1, model.clip().frameCount);
    if (moment.last >= frames) {
        std::cerr << model.sourceName() << ": error: --frames " << moment.frame << ":"
                  << moment.last << " is out of range: "
                  << (model.clip().empty() ? std::string("the model has no motion (only frame 0)")
                                           : "the clip has " + std::to_string(frames) +
                                                 " frames (0.." + std::to_string(frames - 1) + ")")
                  << '\n';
        return kExitInput;
    }
    skel::Diagnostic diag;
    if (!skel::makeOutputDirectory(dir, diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    skel::headless::OffscreenRenderer renderer;
    if (const int status = startRenderer(renderer, settings)) {
        return status;
    }
    skel::cli::FrameWriter writer;
    const skel::Bounds clip = skel::clipBounds(model);  // Measured once for every frame's fit.
    std::string error;
    int written = 0;
    for (int f = moment.frame;; f += moment.step) {
        if (!model.clip().empty()) {
            model.setFrame(f);  // In range: checked above.
            if (!in.posePath.empty()) {
                model.applyPose(pose);
            }
        }
        skel::Image image;
        const skel::render::Fit fit = skel::render::fitFor(model, moment.up, clip);
        if (!renderer.render(model, settings.view, settings.width, settings.height,
                             skel::render::Style{}, image, &error, -1, &fit)) {
            std::cerr << "skeleton-cli: error: " << error << '\n';
            return kExitInput;
        }
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.png", f);
        if (!writer.write(skel::joinPath(dir, name), std::move(image))) {
            break;
        }
        ++written;
        if (moment.last - f < moment.step) {
            break;  // The last frame asked for (and no int overflow past it).
        }
    }
    if (!writer.finish(diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    std::cout << dir << ": " << counted(static_cast<std::size_t>(written), "frame") << '\n';
    return 0;
}

// convert IN -o OUT.bvh: a BVH file of the model, written atomically.
int runConvert(const Inputs& in, const skel::cli::Moment& moment, const std::string& output) {
    SkeletalModel model;
    if (!loadInputs(in, moment, model)) {
        return kExitInput;
    }
    // A BVH goes out as read, unless a pose or a moment picks one frame.
    const bool oneFrame =
        !in.posePath.empty() || moment.kind != skel::cli::Moment::Kind::kFirstFrame;
    skel::SkelData data;
    skel::Clip clip;
    skel::exportRecords(model,
                        oneFrame ? skel::ExportMotion::kCurrentPose : skel::ExportMotion::kAsLoaded,
                        data, clip);
    skel::Diagnostic diag;
    if (!skel::writeFileAtomically(output, skel::formatBvh(data, clip), diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    if (!skel::isStandardOutput(output)) {
        std::cout << output << '\n';
    }
    return 0;
}

// mirror IN -o OUT.pose: the current pose mirrored across the figure's
// symmetry plane, written atomically as a .pose file.
int runMirror(const Inputs& in, const skel::cli::Moment& moment, skel::MirrorMode mode,
              const std::string& output) {
    SkeletalModel model;
    if (!loadInputs(in, moment, model)) {
        return kExitInput;
    }
    skel::Diagnostic diag;
    skel::Pose pose;
    if (!skel::mirrorPose(model, skel::findSymmetry(model), mode, pose, &diag) ||
        !model.applyPose(pose, &diag) ||
        !skel::writeFileAtomically(output, model.poseText(), diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    if (!skel::isStandardOutput(output)) {
        std::cout << output << '\n';
    }
    return 0;
}

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// CLI11's message on one line, in this program's words where they differ.
std::string parseErrorText(const CLI::ParseError& e, int argc, char** argv) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    while (!what.empty() && what.back() == ' ') {
        what.pop_back();
    }
    if (what.rfind("A subcommand is required", 0) == 0) {
        if (argc > 1 && argv[1][0] != '-') {
            return std::string("unknown command '") + argv[1] +
                   "': expected check, dump, render, convert or mirror";
        }
        return "a command is required: check, dump, render, convert or mirror";
    }
    // "--pose: 1 required TEXT missing"
    const auto colon = what.find(": ");
    if (colon != std::string::npos && what.find(' ') == colon + 1 &&
        what.find(" required ", colon) != std::string::npos && endsWith(what, " missing")) {
        return what.substr(0, colon) + " needs a value";
    }
    // "The following argument(s) was (were) not expected: --bogus"
    for (const std::string form : {"was", "were"}) {
        const std::string prefix = std::string("The following argument") +
                                   (form == "were" ? "s " : " ") + form + " not expected: ";
        if (what.rfind(prefix, 0) == 0) {
            return "unexpected argument" + std::string(form == "were" ? "s" : "") + " '" +
                   what.substr(prefix.size()) + "'";
        }
    }
    if (!what.empty()) {
        what[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(what[0])));
    }
    return what;
}

// The name of the command CLI11 was parsing when it failed ("" for none).
std::string failingCommand(const CLI::App& app) {
    for (const CLI::App* sub : app.get_subcommands()) {
        return sub->get_name();
    }
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "skeleton-cli: check, dump, render, convert and mirror hierarchical skeletons (.skel and "
        "BVH files)."};
    app.require_subcommand(1);
    const std::string fileHelp =
        "Skeleton file (.skel or .bvh, told apart by content), or - for standard input "
        "(default: the built-in 13-joint human figure)";
    const std::string poseHelp =
        "Pose file (.pose) to apply after the frame is sampled, or - for standard input";
    const std::string frameHelp = "Frame of the clip, from 0 (default 0)";
    const std::string timeHelp = "Time in seconds from the first frame (interpolated)";

    Inputs inputs;
    skel::cli::MomentText momentText;
    const auto addMoment = [&](CLI::App* command) {
        command->add_option("--frame", momentText.frame, frameHelp);
        command->add_option("--time", momentText.time, timeHelp);
    };

    CLI::App* check = app.add_subcommand(
        "check", "Validate a skeleton file and print a summary line (for BVH: its motion too)");
    check->add_option("FILE", inputs.skelPath, fileHelp);

    CLI::App* dump = app.add_subcommand(
        "dump", "Print every joint's and bone's world matrix as JSON (column-major)");
    dump->add_option("FILE", inputs.skelPath, fileHelp);
    dump->add_option("--pose", inputs.posePath, poseHelp);
    addMoment(dump);

    std::string output;
    skel::cli::RenderText renderText;
    CLI::App* render = app.add_subcommand(
        "render", "Render to a PNG headless (OSMesa, no display needed); prints the PNG's path");
    render->add_option("FILE", inputs.skelPath, fileHelp);
    render
        ->add_option("-o,--output", output,
                     "PNG file to write, or - for standard output; with --frames, a folder")
        ->required();
    render->add_option("--pose", inputs.posePath, poseHelp);
    addMoment(render);
    render->add_option("--frames", momentText.frames,
                       "Frames FIRST:LAST[:STEP] (LAST included), one PNG each in the --output "
                       "folder: frame_00000.png, ...");
    render->add_option("--up", momentText.up, "The figure's up axis, y or z (BVH figures)")
        ->capture_default_str();
    render->add_option("--size", renderText.size, skel::cli::kSizeHelp)->capture_default_str();
    render->add_option("--rotate", renderText.rotate, skel::cli::kRotateHelp)
        ->capture_default_str();
    render->add_option("--zoom", renderText.zoom, skel::cli::kZoomHelp)->capture_default_str();
    render->add_option("--pan", renderText.pan, skel::cli::kPanHelp)->capture_default_str();

    CLI::App* convert = app.add_subcommand(
        "convert",
        "Write the skeleton and its motion as BVH: a .bvh as read, a .skel (or a --pose or "
        "--frame) as one frame");
    convert->add_option("FILE", inputs.skelPath, fileHelp)->required();
    convert->add_option("-o,--output", output, "BVH file to write, or - for standard output")
        ->required();
    convert->add_option("--pose", inputs.posePath, poseHelp);
    convert->add_option("--frame", momentText.frame, frameHelp);

    std::string modeText = "flip";
    CLI::App* mirror = app.add_subcommand(
        "mirror",
        "Write the pose mirrored across the figure's symmetry plane (found from its rest "
        "geometry) as a .pose file");
    mirror->add_option("FILE", inputs.skelPath, fileHelp)->required();
    mirror->add_option("-o,--output", output, ".pose file to write, or - for standard output")
        ->required();
    mirror->add_option("--pose", inputs.posePath, poseHelp);
    mirror->add_option("--frame", momentText.frame, frameHelp);
    mirror
        ->add_option("--mode", modeText,
                     "left-to-right (copy the left side onto the right), right-to-left, or flip "
                     "(swap the sides)")
        ->capture_default_str();

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return usageError(parseErrorText(e, argc, argv), failingCommand(app));
    }

    const CLI::App* command = app.get_subcommands().front();
    const std::string name = command->get_name();
    if (const std::string why = checkInputs(inputs); !why.empty()) {
        return usageError(why, name);
    }
    skel::cli::Moment moment;
    if (const std::string why = skel::cli::parseMoment(momentText, moment); !why.empty()) {
        return usageError(why, name);
    }
    if (command == check) {
        return runCheck(inputs);
    }
    if (command == dump) {
        return runDump(inputs, moment);
    }
    if (output.empty()) {
        return usageError("--output is empty: give a file name, or - for standard output", name);
    }
    if (command == convert) {
        if (moment.kind == skel::cli::Moment::Kind::kTime) {
            return usageError(
                "--time picks a moment between frames, which a BVH frame cannot hold: give "
                "--frame",
                name);
        }
        return runConvert(inputs, moment, output);
    }
    if (command == mirror) {
        skel::MirrorMode mode = skel::MirrorMode::kFlip;
        if (modeText == "left-to-right") {
            mode = skel::MirrorMode::kLeftToRight;
        } else if (modeText == "right-to-left") {
            mode = skel::MirrorMode::kRightToLeft;
        } else if (modeText != "flip") {
            return usageError("--mode '" + modeText +
                                  "' is not a mode: expected left-to-right, right-to-left or flip",
                              name);
        }
        return runMirror(inputs, moment, mode, output);
    }
    skel::cli::RenderSettings settings;
    if (const std::string why = skel::cli::parseRender(renderText, settings); !why.empty()) {
        return usageError(why, "render");
    }
    if (moment.kind == skel::cli::Moment::Kind::kSequence) {
        if (skel::isStandardOutput(output)) {
            return usageError("--frames writes one PNG a frame: --output must be a folder",
                              "render");
        }
        return runRenderSequence(inputs, moment, output, settings);
    }
    if (skel::isStandardOutput(output) && ::isatty(STDOUT_FILENO)) {
        return usageError("will not write a PNG to a terminal: redirect standard output", "render");
    }
    return runRender(inputs, moment, output, settings);
}
