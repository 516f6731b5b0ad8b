#include "cli/Commands.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "cli/FrameWriter.h"
#include "cli/Interrupt.h"
#include "cli/JsonDump.h"
#include "cli/Progress.h"
#include "cli/Usage.h"
#include "cli/VideoPlan.h"
#include "headless/OffscreenRender.h"
#include "image/Image.h"
#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/Export.h"
#include "skeleton/formats/Files.h"
#include "skeleton/model/Bounds.h"
#include "skeleton/posing/Mirror.h"
#include "video/VideoWriter.h"

namespace skel::cli {

namespace {

// ---- Options shared by several commands.

constexpr const char* kFileHelp =
    "Skeleton file (.skel or .bvh, told apart by content), or - for standard input";

// FILE: required, or else the built-in figure when left out.
void addFile(CLI::App& command, Args& args, bool required) {
    if (required) {
        command.add_option("FILE", args.inputs.skelPath, kFileHelp)->required();
    } else {
        command.add_option(
            "FILE", args.inputs.skelPath,
            std::string(kFileHelp) + " (default: the built-in 13-joint human figure)");
    }
}

void addOutput(CLI::App& command, Args& args, const char* help) {
    command.add_option("-o,--output", args.output, help)->required();
}

void addPose(CLI::App& command, Args& args) {
    command.add_option("--pose", args.inputs.posePath,
                       "Pose file (.pose) to apply after the frame is sampled, or - for standard "
                       "input");
}

void addFrame(CLI::App& command, Args& args) {
    command.add_option("--frame", args.moment.frame, "Frame of the clip, from 0 (default 0)");
}

void addTime(CLI::App& command, Args& args) {
    command.add_option("--time", args.moment.time,
                       "Time in seconds from the first frame (interpolated)");
}

// FILE and --pose, then the moment's options (filling `moment`): the usage
// message of the first that is bad, or "".
std::string checkCommon(const Args& args, Moment& moment) {
    const std::string why = checkInputs(args.inputs);
    return why.empty() ? parseMoment(args.moment, moment) : why;
}

// As checkCommon, and then that --output is not empty.
std::string checkWithOutput(const Args& args, Moment& moment) {
    const std::string why = checkCommon(args, moment);
    if (why.empty() && args.output.empty()) {
        return "--output is empty: give a file name, or - for standard output";
    }
    return why;
}

// Prints the written file's path, unless the file is standard output.
int printWritten(const std::string& output) {
    if (!isStandardOutput(output)) {
        std::cout << output << '\n';
    }
    return 0;
}

// "" when `output`'s extension is one `command` writes (or it has none, or
// is standard output: the command's default), else the usage message.
std::string checkExtension(const std::string& output, const std::string& command,
                           const std::string& writes, const std::string& expected) {
    const std::string ext = extensionOf(output);
    if (ext.empty() || ext == writes || isStandardOutput(output)) {
        return "";
    }
    return "--output '" + output + "' has an extension " + command + " does not write (." + ext +
           "): expected " + expected;
}

// A number as %g prints it: "0.0083333", "22.925".
std::string g(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// ---- check [FILE]: a summary line and a symmetry line.

void declareCheck(CLI::App& command, Args& args) {
    addFile(command, args, false);
}

int runCheck(const Args& args) {
    Moment moment;
    if (const std::string why = checkCommon(args, moment); !why.empty()) {
        return usageError(why, "check");
    }
    SkeletalModel model;
    if (!loadSkeletonInput(args.inputs, model)) {
        return kExitInput;
    }
    std::cout << model.sourceName() << ": " << counted(model.jointCount(), "joint") << ", "
              << counted(model.boneCount(), "bone") << ", depth " << model.maxDepth()
              << ", root joint " << model.rootIndex();
    if (model.format() == SkeletalModel::Format::kBvh) {
        std::size_t ends = 0;
        for (std::size_t j = 0; j < model.jointCount(); ++j) {
            ends += model.joint(j).endSite ? 1 : 0;
        }
        const Clip& clip = model.clip();
        std::cout << " (" << model.jointName(model.rootIndex()) << "); "
                  << counted(ends, "End Site") << ", "
                  << counted(static_cast<std::size_t>(clip.channelCount), "channel") << ", "
                  << counted(static_cast<std::size_t>(clip.frameCount), "frame") << " of "
                  << g(clip.frameTime) << " s (" << g(1.0 / clip.frameTime) << " fps), "
                  << g(clip.duration()) << " s";
    }
    std::cout << '\n' << model.sourceName() << ": " << findSymmetry(model).describe() << '\n';
    return 0;
}

// ---- dump [FILE]: the world matrices as JSON.

void declareDump(CLI::App& command, Args& args) {
    addFile(command, args, false);
    addPose(command, args);
    addFrame(command, args);
    addTime(command, args);
}

int runDump(const Args& args) {
    Moment moment;
    if (const std::string why = checkCommon(args, moment); !why.empty()) {
        return usageError(why, "dump");
    }
    SkeletalModel model;
    if (!loadInputs(args.inputs, moment, model)) {
        return kExitInput;
    }
    if (!dumpJson(model, stdout)) {
        std::cerr << kStdoutName << ": error: cannot write: " << std::strerror(errno) << '\n';
        return kExitInput;
    }
    return 0;
}

// ---- render [FILE] -o OUT.png, or --frames A:B[:STEP] -o DIR.

void declareRender(CLI::App& command, Args& args) {
    addFile(command, args, false);
    addOutput(command, args,
              "File to write, its format by its extension: .png (the default, and for -, "
              "standard output), or a video, .mp4 or .mkv (H.264); with --frames, a folder of "
              "PNGs or a video");
    addPose(command, args);
    addFrame(command, args);
    addTime(command, args);
    command.add_option("--frames", args.moment.frames,
                       "Frames FIRST:LAST[:STEP] (LAST included), one PNG each in the --output "
                       "folder (frame_00000.png, ...), or a video of them at the clip's rate / "
                       "STEP");
    command.add_option("--up", args.moment.up, "The figure's up axis, y or z (BVH figures)")
        ->capture_default_str();
    command.add_option("--size", args.render.size, kSizeHelp)->capture_default_str();
    command.add_option("--rotate", args.render.rotate, kRotateHelp)->capture_default_str();
    command.add_option("--zoom", args.render.zoom, kZoomHelp)->capture_default_str();
    command.add_option("--pan", args.render.pan, kPanHelp)->capture_default_str();
    command.add_option("--view", args.render.view, kViewHelp);
    command.add_flag("--ortho", args.render.ortho, kOrthoHelp);
    command.add_option("--fps", args.video.fps,
                       "Video: frames a second, 1 to 240 (default: the clip's rate, at most 60)");
    command.add_option("--time-range", args.video.timeRange,
                       "Video: START:END in seconds from the first frame (default: the whole "
                       "clip)");
    command.add_option("--quality", args.video.quality,
                       "Video: x264's CRF, 0 (lossless) to 51 (worst); default 20");
}

// The renderer, ready, with the size checked against what it can draw.
// Prints the error and returns its exit status, or 0.
int startRenderer(headless::OffscreenRenderer& renderer, const RenderSettings& settings) {
    std::string error;
    if (!renderer.init(&error)) {
        std::cerr << "skeleton-cli: error: " << error << '\n';
        return kExitInput;
    }
    const int maxSize = renderer.maxImageSize();
    if (settings.width > maxSize || settings.height > maxSize) {
        return usageError(sizeError(settings.sizeText, maxSize), "render");
    }
    return 0;
}

// One frame, framed by the clip's box `clip` (render::fitFor).
// Prints the error and returns false on failure.
bool renderFrame(headless::OffscreenRenderer& renderer, const SkeletalModel& model,
                 render::UpAxis up, const Bounds& clip, const RenderSettings& settings,
                 Image& image) {
    std::string error;
    const render::Fit fit = render::fitFor(model, up, clip);
    if (!renderer.render(model, settings.view, settings.width, settings.height, render::Style{},
                         image, &error, -1, &fit)) {
        std::cerr << "skeleton-cli: error: " << error << '\n';
        return false;
    }
    return true;
}

// One PNG of the model at the moment asked for.
int renderImage(const Inputs& in, const Moment& moment, const std::string& output,
                const RenderSettings& settings) {
    SkeletalModel model;
    if (!loadInputs(in, moment, model)) {
        return kExitInput;
    }
    headless::OffscreenRenderer renderer;
    if (const int status = startRenderer(renderer, settings)) {
        return status;
    }
    Image image;
    if (!renderFrame(renderer, model, moment.up, clipBounds(model), settings, image)) {
        return kExitInput;
    }
    Diagnostic diag;
    if (!writePng(output, image, diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    return printWritten(output);  // Unless the PNG itself went to standard output.
}

// One PNG a frame, DIR/frame_00000.png and on, numbered by frame. One
// context renders every frame while a second thread encodes and writes the
// one before.
int renderSequence(const Inputs& in, const Moment& moment, const std::string& dir,
                   const RenderSettings& settings) {
    SkeletalModel model;
    if (!loadSkeletonInput(in, model) || !loadPoseInput(in, model)) {
        return kExitInput;
    }
    const Pose pose = model.pose();
    if (const std::string why = checkFrames(model.clip(), moment); !why.empty()) {
        std::cerr << model.sourceName() << ": error: " << why << '\n';
        return kExitInput;
    }
    Diagnostic diag;
    if (!makeOutputDirectory(dir, diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    headless::OffscreenRenderer renderer;
    if (const int status = startRenderer(renderer, settings)) {
        return status;
    }
    FrameWriter writer;
    const Bounds clip = clipBounds(model);  // Measured once for every frame's fit.
    int written = 0;
    for (int f = moment.frame;; f += moment.step) {
        if (!model.clip().empty()) {
            model.setFrame(f);  // In range: checked above.
            if (!in.posePath.empty()) {
                model.applyPose(pose);
            }
        }
        Image image;
        if (!renderFrame(renderer, model, moment.up, clip, settings, image)) {
            return kExitInput;
        }
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.png", f);
        if (!writer.write(joinPath(dir, name), std::move(image))) {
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

// Renders every frame of `plan` into `writer`, on this thread, while a
// second one encodes the frame before. Stops early when a signal arrives.
// Prints the error and returns false on failure.
bool encodeFrames(SkeletalModel& model, const Inputs& in, const Moment& moment,
                  const VideoPlan& plan, headless::OffscreenRenderer& renderer,
                  const RenderSettings& settings, video::VideoWriter& writer,
                  const InterruptGuard& interrupt) {
    const Pose pose = model.pose();
    const Bounds clip = clipBounds(model);  // Measured once for every frame's fit.
    Progress progress(plan.frames);
    FrameWriter encoder([&writer](const std::string&, const Image& image, Diagnostic& d) {
        return writer.write(image.rgba.data(), d);
    });
    for (std::int64_t k = 0; k < plan.frames && interrupt.signal() == 0; ++k) {
        if (!model.clip().empty()) {
            if (plan.byFrame) {
                model.setFrame(plan.first + static_cast<int>(k) * plan.step);  // Checked.
            } else {
                model.setTime(plan.timeOf(k));
            }
            if (!in.posePath.empty()) {
                model.applyPose(pose);
            }
        }
        Image image;
        if (!renderFrame(renderer, model, moment.up, clip, settings, image)) {
            return false;
        }
        if (!encoder.write("", std::move(image))) {
            break;  // finish() says why.
        }
        progress.update(k + 1);
    }
    Diagnostic diag;
    if (!encoder.finish(diag)) {
        std::cerr << diag.str() << '\n';
        return false;
    }
    return true;
}

// A video of the motion (VideoPlan.h says which moments), written
// atomically: a failure or a signal leaves nothing at `output`.
int renderVideo(const Inputs& in, const Moment& moment, const VideoOptions& options,
                const std::string& output, const RenderSettings& settings) {
    SkeletalModel model;
    if (!loadSkeletonInput(in, model) || !loadPoseInput(in, model)) {
        return kExitInput;
    }
    VideoPlan plan;
    if (const std::string why = planVideo(model.clip(), moment, options, plan); !why.empty()) {
        std::cerr << model.sourceName() << ": error: " << why << '\n';
        return kExitInput;
    }
    if (!video::haveH264Encoder()) {
        std::cerr << "skeleton-cli: error: the installed libavcodec has no H.264 encoder "
                     "(libx264): cannot write "
                  << output << '\n';
        return kExitInput;
    }
    headless::OffscreenRenderer renderer;
    if (const int status = startRenderer(renderer, settings)) {
        return status;
    }
    const InterruptGuard interrupt;  // From here a signal removes the temporary file.
    video::VideoWriter writer;
    video::Settings encoding;
    encoding.container =
        extensionOf(output) == "mkv" ? video::Container::kMkv : video::Container::kMp4;
    encoding.width = settings.width;
    encoding.height = settings.height;
    encoding.rate = plan.rate;
    encoding.crf = options.crf;
    Diagnostic diag;
    if (!writer.open(output, encoding, diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    const bool encoded =
        encodeFrames(model, in, moment, plan, renderer, settings, writer, interrupt);
    if (interrupt.signal() != 0) {
        writer.discard();
        interrupt.endAsSignalled();
    }
    if (!encoded || !writer.finish(diag)) {
        if (encoded) {
            std::cerr << diag.str() << '\n';
        }
        return kExitInput;
    }
    std::cout << output << ": " << counted(static_cast<std::size_t>(plan.frames), "frame") << " at "
              << g(plan.rate.fps()) << " fps, "
              << g(static_cast<double>(plan.frames) / plan.rate.fps()) << " s\n";
    return 0;
}

enum class RenderOutput { kPng, kFolder, kVideo };

// What render writes, by --output's extension and --frames: "" or the usage
// message.
std::string renderOutput(const Args& args, const Moment& moment, RenderOutput& kind) {
    const std::string ext = extensionOf(args.output);
    const bool sequence = moment.kind == Moment::Kind::kSequence;
    if (ext == "mp4" || ext == "mkv") {
        kind = RenderOutput::kVideo;
        if (moment.kind == Moment::Kind::kFrame || moment.kind == Moment::Kind::kTime) {
            return "--frame and --time pick one moment, a video shows a span: give --time-range "
                   "or --frames";
        }
        if (sequence && (!args.video.fps.empty() || !args.video.timeRange.empty())) {
            return "--frames plays those frames at the clip's rate / STEP: give --frames, or "
                   "--time-range and --fps, not both";
        }
        return "";
    }
    if (!args.video.fps.empty() || !args.video.timeRange.empty() || !args.video.quality.empty()) {
        return "--fps, --time-range and --quality are for a video: give -o OUT.mp4 or OUT.mkv";
    }
    if (sequence && isStandardOutput(args.output)) {
        return "--frames writes one PNG a frame: --output must be a folder";
    }
    if (sequence && ext == "png") {
        return "--frames writes a folder of PNGs or a video, not one PNG: give a folder, or an "
               ".mp4 or .mkv file, not '" +
               args.output + "'";
    }
    kind = sequence ? RenderOutput::kFolder : RenderOutput::kPng;
    return sequence ? "" : checkExtension(args.output, "render", "png", ".png, .mp4 or .mkv");
}

int runRender(const Args& args) {
    Moment moment;
    RenderSettings settings;
    VideoOptions videoOptions;
    RenderOutput kind = RenderOutput::kPng;
    std::string why = checkWithOutput(args, moment);
    if (why.empty()) {
        why = parseRender(args.render, settings);
    }
    if (why.empty()) {
        why = renderOutput(args, moment, kind);
    }
    if (why.empty() && kind == RenderOutput::kVideo) {
        why = parseVideo(args.video, videoOptions);
    }
    if (why.empty() && kind == RenderOutput::kVideo &&
        (settings.width % 2 != 0 || settings.height % 2 != 0)) {
        why = "--size '" + settings.sizeText +
              "' is odd: H.264 in yuv420p needs an even width and height (e.g. " +
              std::to_string(settings.width + settings.width % 2) + "x" +
              std::to_string(settings.height + settings.height % 2) + ")";
    }
    if (why.empty() && kind == RenderOutput::kPng && isStandardOutput(args.output) &&
        ::isatty(STDOUT_FILENO)) {
        why = "will not write a PNG to a terminal: redirect standard output";
    }
    if (!why.empty()) {
        return usageError(why, "render");
    }
    switch (kind) {
        case RenderOutput::kVideo:
            return renderVideo(args.inputs, moment, videoOptions, args.output, settings);
        case RenderOutput::kFolder:
            return renderSequence(args.inputs, moment, args.output, settings);
        case RenderOutput::kPng:
            break;
    }
    return renderImage(args.inputs, moment, args.output, settings);
}

// ---- convert FILE -o OUT.bvh: a BVH file of the model, written atomically.

void declareConvert(CLI::App& command, Args& args) {
    addFile(command, args, true);
    addOutput(command, args, "BVH file to write, or - for standard output");
    addPose(command, args);
    addFrame(command, args);
    // The README lists it, to be refused with its reason.
    command.add_option("--time", args.moment.time,
                       "Refused: a BVH frame cannot hold a moment between frames (give --frame)");
}

int runConvert(const Args& args) {
    Moment moment;
    const std::string picked =
        args.moment.time.empty()
            ? checkWithOutput(args, moment)
            : "--time picks a moment between frames, which a BVH frame cannot hold: give --frame";
    const std::string why =
        picked.empty() ? checkExtension(args.output, "convert", "bvh", ".bvh") : picked;
    if (!why.empty()) {
        return usageError(why, "convert");
    }
    SkeletalModel model;
    if (!loadInputs(args.inputs, moment, model)) {
        return kExitInput;
    }
    // A BVH goes out as read, unless a pose or a moment picks one frame.
    const bool oneFrame = !args.inputs.posePath.empty() || moment.kind != Moment::Kind::kFirstFrame;
    SkelData data;
    Clip clip;
    exportRecords(model, oneFrame ? ExportMotion::kCurrentPose : ExportMotion::kAsLoaded, data,
                  clip);
    Diagnostic diag;
    if (!writeFileAtomically(args.output, formatBvh(data, clip), diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    return printWritten(args.output);
}

// ---- mirror FILE -o OUT.pose: the pose mirrored across the figure's
// symmetry plane, written atomically as a .pose file.

void declareMirror(CLI::App& command, Args& args) {
    addFile(command, args, true);
    addOutput(command, args, ".pose file to write, or - for standard output");
    addPose(command, args);
    addFrame(command, args);
    command
        .add_option("--mode", args.mode,
                    "left-to-right (copy the left side onto the right), right-to-left, or flip "
                    "(swap the sides)")
        ->capture_default_str();
}

// --mode as typed: "" or the usage message.
std::string parseMode(const std::string& text, MirrorMode& mode) {
    if (text == "left-to-right") {
        mode = MirrorMode::kLeftToRight;
    } else if (text == "right-to-left") {
        mode = MirrorMode::kRightToLeft;
    } else if (text == "flip") {
        mode = MirrorMode::kFlip;
    } else {
        return "--mode '" + text + "' is not a mode: expected left-to-right, right-to-left or flip";
    }
    return "";
}

int runMirror(const Args& args) {
    Moment moment;
    MirrorMode mode = MirrorMode::kFlip;
    std::string why = checkWithOutput(args, moment);
    if (why.empty()) {
        why = parseMode(args.mode, mode);
    }
    if (why.empty()) {
        why = checkExtension(args.output, "mirror", "pose", ".pose");
    }
    if (!why.empty()) {
        return usageError(why, "mirror");
    }
    SkeletalModel model;
    if (!loadInputs(args.inputs, moment, model)) {
        return kExitInput;
    }
    Diagnostic diag;
    Pose pose;
    if (!mirrorPose(model, findSymmetry(model), mode, pose, &diag) ||
        !model.applyPose(pose, &diag) ||
        !writeFileAtomically(args.output, model.poseText(), diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    return printWritten(args.output);
}

}  // namespace

const std::vector<Command>& commands() {
    static const std::vector<Command> table = {
        {"check", "Validate a skeleton file and print a summary line (for BVH: its motion too)",
         declareCheck, runCheck},
        {"dump", "Print every joint's and bone's world matrix as JSON (column-major)", declareDump,
         runDump},
        {"render",
         "Render to a PNG, a folder of PNGs or a video (.mp4, .mkv) headless (OSMesa, no display "
         "needed); prints what it wrote",
         declareRender, runRender},
        {"convert",
         "Write the skeleton and its motion as BVH: a .bvh as read, a .skel (or a --pose or "
         "--frame) as one frame",
         declareConvert, runConvert},
        {"mirror",
         "Write the pose mirrored across the figure's symmetry plane (found from its rest "
         "geometry) as a .pose file",
         declareMirror, runMirror},
        {"stats",
         "Print the numbers of a motion: foot contacts and skating, ground penetration, jitter, "
         "bone length drift, the root's path",
         declareStats, runStats},
    };
    return table;
}

}  // namespace skel::cli
