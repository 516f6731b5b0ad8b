#include "cli/Commands.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "cli/Interrupt.h"
#include "cli/JsonDump.h"
#include "cli/Progress.h"
#include "cli/SceneRender.h"
#include "cli/StrobeRender.h"
#include "cli/Usage.h"
#include "cli/VideoPlan.h"
#include "headless/OffscreenRender.h"
#include "image/FrameWriter.h"
#include "image/Image.h"
#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/Export.h"
#include "skeleton/formats/Files.h"
#include "skeleton/formats/GltfExport.h"
#include "skeleton/formats/GltfFile.h"
#include "skeleton/model/Bounds.h"
#include "skeleton/posing/Mirror.h"
#include "video/VideoWriter.h"

namespace skel::cli {

namespace {

// ---- Options shared by several commands.

constexpr const char* kFileHelp =
    "Skeleton file (.skel, .bvh, .gltf or .glb, told apart by content), or - for standard input";

}  // namespace

void addGltfOptions(CLI::App& command, Args& args) {
    command
        .add_option("--skin", args.inputs.gltf.skin,
                    "glTF: the skin whose joints are the skeleton, from 0 (default: the first "
                    "the animation moves)")
        ->check(CLI::NonNegativeNumber);
    command.add_option("--animation", args.inputs.gltf.animation,
                       "glTF: the animation, by index from 0 or by name (default: the first)");
    command
        .add_option("--rate", args.inputs.gltf.rate,
                    "glTF: frames per second when the keys are not evenly spaced, up to 1000 "
                    "(default 30)")
        ->check(CLI::Range(1e-3, kGltfMaxRate));
}

namespace {

// FILE: required, or else the built-in figure when left out; and a glTF
// FILE's choices.
void addFile(CLI::App& command, Args& args, bool required) {
    addGltfOptions(command, args);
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

// A glTF file's summary (not standard input, read once): false, with the
// error printed, when it cannot be read; `gltf` false when it is no glTF.
bool readSummary(const Inputs& in, GltfSummary& summary, bool& gltf) {
    gltf = false;
    if (in.skelPath.empty() || in.skelPath == "-") {
        return true;
    }
    Diagnostic diag;
    gltf = readGltfSummary(in.skelPath, in.gltf, summary, diag);
    if (!gltf && !diag.message.empty()) {
        std::cerr << diag.str() << '\n';
        return false;
    }
    return true;
}

// The line of what a glTF file holds: its skins and animations, which of
// them was read, the end joints.
void printGltfSummary(const GltfSummary& summary, const SkeletalModel& model) {
    const auto quoted = [](const std::string& name, std::size_t i) {
        return name.empty() ? "#" + std::to_string(i) : "#" + std::to_string(i) + " '" + name + "'";
    };
    std::cout << model.sourceName() << ": glTF: " << counted(summary.skins.size(), "skin");
    for (std::size_t s = 0; s < summary.skins.size(); ++s) {
        std::cout << (s ? ", " : " (") << quoted(summary.skins[s], s)
                  << (static_cast<int>(s) == summary.skin ? " read" : "")
                  << (s + 1 == summary.skins.size() ? ")" : "");
    }
    std::cout << (summary.skin < 0 ? ", the scene's node tree read" : "") << "; "
              << counted(summary.animations.size(), "animation");
    for (std::size_t a = 0; a < summary.animations.size(); ++a) {
        std::cout << (a ? ", " : " (") << quoted(summary.animations[a].name, a) << ' '
                  << g(summary.animations[a].duration) << " s"
                  << (static_cast<int>(a) == summary.animation ? " read" : "")
                  << (a + 1 == summary.animations.size() ? ")" : "");
    }
    std::size_t ends = 0;
    for (std::size_t j = 0; j < model.jointCount(); ++j) {
        ends += model.joint(j).children.empty() ? 1 : 0;
    }
    std::cout << "; " << counted(ends, "end joint") << "; frames "
              << (summary.animation < 0 ? "of the rest pose"
                  : summary.keyRate     ? "at the keys' own rate"
                                        : "at --rate (the keys are uneven)")
              << '\n';
}

void declareCheck(CLI::App& command, Args& args) {
    command.add_option("FILE", args.files,
                       std::string(kFileHelp) +
                           "; several are checked one by one (default: the built-in 13-joint "
                           "human figure)");
    addGltfOptions(command, args);
}

// One file's block: its two lines, or its error.
int checkFile(const Inputs& in) {
    SkeletalModel model;
    GltfSummary summary;
    bool gltf = false;
    if (!loadSkeletonInput(in, model) || !readSummary(in, summary, gltf)) {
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
        // glTF has no End Sites: its line below counts the end joints.
        std::cout << " (" << model.jointName(model.rootIndex()) << "); "
                  << (gltf ? "" : counted(ends, "End Site") + ", ")
                  << counted(static_cast<std::size_t>(clip.channelCount), "channel") << ", "
                  << counted(static_cast<std::size_t>(clip.frameCount), "frame") << " of "
                  << g(clip.frameTime) << " s (" << g(1.0 / clip.frameTime) << " fps), "
                  << g(clip.duration()) << " s";
    }
    std::cout << '\n';
    if (gltf) {
        printGltfSummary(summary, model);
    }
    std::cout << model.sourceName() << ": " << findSymmetry(model).describe() << '\n';
    return 0;
}

// Every file, even after one fails; exit 1 when any did.
int runCheck(const Args& args) {
    if (std::count(args.files.begin(), args.files.end(), "-") > 1) {
        return usageError("FILE '-' is given more than once: standard input can be read once",
                          "check");
    }
    int status = 0;
    for (std::size_t i = 0; i < std::max<std::size_t>(args.files.size(), 1); ++i) {
        std::cout.flush();        // Each block before the next one's errors.
        Inputs in = args.inputs;  // --skin, --animation and --rate, for each glTF file.
        in.skelPath = args.files.empty() ? "" : args.files[i];
        status = std::max(status, checkFile(in));
    }
    return status;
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
    command.add_option("FILE", args.files,
                       std::string(kFileHelp) +
                           "; several make a scene, one figure each in its colour (default: the "
                           "built-in 13-joint human figure)");
    command
        .add_option("--layout", args.layout,
                    "Several files: overlay (each where its motion puts it), row (side by side "
                    "along x) or grid")
        ->capture_default_str();
    command.add_option("--colours", args.colours,
                       "Several files: their colours in order, RRGGBB hex separated by commas "
                       "(default: green, then the Okabe-Ito colours)");
    addGltfOptions(command, args);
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
    declareEach(command, args.each);
    command.add_option("--format", args.video.format,
                       "With -o -: png (the default), or a video stream, mp4 (fragmented) or mkv");
    command.add_option("--audio", args.video.audio,
                       "Video: a sound file (WAV, or anything FFmpeg reads), as AAC, cut or "
                       "padded with silence to the motion's length");
    command.add_option("--audio-offset", args.video.audioOffset,
                       "Video: the video time in seconds at which the sound starts; negative "
                       "skips its beginning (default 0)");
    declarePictureOptions(command, args.picture);
}

}  // namespace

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

int encodeVideo(const std::string& output, const VideoOptions& options,
                const RenderSettings& settings, const VideoPlan& plan,
                const std::function<bool(video::VideoWriter&, const InterruptGuard&)>& encode) {
    if (!video::haveH264Encoder()) {
        std::cerr << "skeleton-cli: error: the installed libavcodec has no H.264 encoder "
                     "(libx264): cannot write "
                  << output << '\n';
        return kExitInput;
    }
    const InterruptGuard interrupt;  // From here a signal removes the temporary file.
    video::VideoWriter writer;
    video::Settings encoding;
    encoding.container = outputFormat(output, options.format) == "mkv" ? video::Container::kMkv
                                                                       : video::Container::kMp4;
    encoding.width = settings.width;
    encoding.height = settings.height;
    encoding.rate = plan.rate;
    encoding.crf = options.crf;
    encoding.audioPath = options.audio;
    encoding.audioOffset = options.audioOffset;
    Diagnostic diag;
    if (!writer.open(output, encoding, diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    const bool encoded = encode(writer, interrupt);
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
    if (isStandardOutput(output)) {
        return 0;  // The stream is standard output.
    }
    std::cout << output << ": " << counted(static_cast<std::size_t>(plan.frames), "frame") << " at "
              << g(plan.rate.fps()) << " fps, "
              << g(static_cast<double>(plan.frames) / plan.rate.fps()) << " s\n";
    return 0;
}

namespace {

// One PNG of the model at the moment asked for, or of its strobe.
int renderImage(const Inputs& in, const Moment& moment, const PictureChoice& pictures,
                const std::string& output, const RenderSettings& settings) {
    SkeletalModel model;
    PictureSetup setup;
    if (const int status = loadForPictures(in, pictures, moment.up, &moment, model, setup)) {
        return status;
    }
    const Pose pose = model.pose();  // Each figure of a strobe gets it.
    headless::OffscreenRenderer renderer;
    if (const int status = startRenderer(renderer, settings)) {
        return status;
    }
    Image image;
    if (!drawPicture(renderer, model, setup, clipBounds(model), settings,
                     pictureTime(setup, moment, model.clip()), image,
                     in.posePath.empty() ? nullptr : &pose)) {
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
int renderSequence(const Inputs& in, const Moment& moment, const PictureChoice& pictures,
                   const std::string& dir, const RenderSettings& settings) {
    SkeletalModel model;
    PictureSetup setup;
    if (const int status = loadForPictures(in, pictures, moment.up, nullptr, model, setup)) {
        return status;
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
        if (!drawPicture(renderer, model, setup, clip, settings, f * model.clip().frameTime,
                         image)) {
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
bool encodeFrames(SkeletalModel& model, const Inputs& in, const PictureSetup& setup,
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
        double now = 0.0;
        if (!model.clip().empty()) {
            if (plan.byFrame) {
                const int frame = plan.first + static_cast<int>(k) * plan.step;
                model.setFrame(frame);  // Checked.
                now = frame * model.clip().frameTime;
            } else {
                now = plan.timeOf(k);
                model.setTime(now);
            }
            if (!in.posePath.empty()) {
                model.applyPose(pose);
            }
        }
        Image image;
        if (!drawPicture(renderer, model, setup, clip, settings, now, image)) {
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
                const PictureChoice& pictures, const std::string& output,
                const RenderSettings& settings) {
    SkeletalModel model;
    PictureSetup setup;
    if (const int status = loadForPictures(in, pictures, moment.up, nullptr, model, setup)) {
        return status;
    }
    VideoPlan plan;
    if (const std::string why = planVideo(model.clip(), moment, options, plan); !why.empty()) {
        std::cerr << model.sourceName() << ": error: " << why << '\n';
        return kExitInput;
    }
    headless::OffscreenRenderer renderer;
    if (const int status = startRenderer(renderer, settings)) {
        return status;
    }
    return encodeVideo(output, options, settings, plan,
                       [&](video::VideoWriter& writer, const InterruptGuard& interrupt) {
                           return encodeFrames(model, in, setup, plan, renderer, settings, writer,
                                               interrupt);
                       });
}

enum class RenderOutput { kPng, kFolder, kVideo };

// What render writes, by --output's extension and --frames: "" or the usage
// message.
std::string renderOutput(const Args& args, const Moment& moment, RenderOutput& kind) {
    if (const std::string why = checkFormat(args.output, args.video.format); !why.empty()) {
        return why;
    }
    const std::string ext = outputFormat(args.output, args.video.format);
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
    if (!args.video.fps.empty() || !args.video.timeRange.empty() || !args.video.quality.empty() ||
        !args.video.audio.empty() || !args.video.audioOffset.empty()) {
        return "--fps, --time-range, --quality, --audio and --audio-offset are for a video: give "
               "-o OUT.mp4 or OUT.mkv";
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

int runRender(const Args& given) {
    if (!given.each.files.empty() || !given.each.video.empty()) {
        return runEach(given, runRender);  // Which runs this again for each file.
    }
    Args args = given;  // One FILE is render's own; several, a scene (SceneRender.h).
    args.inputs.skelPath = given.files.size() == 1 ? given.files[0] : "";
    Moment moment;
    RenderSettings settings;
    VideoOptions videoOptions;
    PictureChoice pictures;
    RenderOutput kind = RenderOutput::kPng;
    std::string why = checkWithOutput(args, moment);
    if (why.empty()) {
        why = parseRender(args.render, settings);
    }
    if (why.empty()) {
        why = parsePictures(args.picture, pictures);
    }
    if (SceneLayout layout{}; why.empty()) {
        why = parseLayout(args.layout, layout);  // With one file too: a typo is said.
    }
    if (why.empty()) {
        why = renderOutput(args, moment, kind);
    }
    if (why.empty()) {
        why = checkPictureUse(pictures, moment, kind == RenderOutput::kPng);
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
    if (why.empty() && kind != RenderOutput::kFolder && isStandardOutput(args.output) &&
        ::isatty(STDOUT_FILENO)) {
        why = std::string("will not write a ") + (kind == RenderOutput::kPng ? "PNG" : "video") +
              " to a terminal: redirect standard output";
    }
    if (!why.empty()) {
        return usageError(why, "render");
    }
    if (args.files.size() > 1 || !args.colours.empty()) {
        return renderScene({args.files, args.layout, args.colours, args.inputs.posePath, moment,
                            kind == RenderOutput::kVideo    ? SceneOutput::kVideo
                            : kind == RenderOutput::kFolder ? SceneOutput::kFolder
                                                            : SceneOutput::kPng,
                            videoOptions, args.output, settings, pictures.ground, pictures,
                            args.inputs.gltf});
    }
    switch (kind) {
        case RenderOutput::kVideo:
            return renderVideo(args.inputs, moment, videoOptions, pictures, args.output, settings);
        case RenderOutput::kFolder:
            return renderSequence(args.inputs, moment, pictures, args.output, settings);
        case RenderOutput::kPng:
            break;
    }
    return renderImage(args.inputs, moment, pictures, args.output, settings);
}

// ---- convert FILE -o OUT.bvh|OUT.glb|OUT.gltf: a BVH or glTF file of the
// model, written atomically.

void declareConvert(CLI::App& command, Args& args) {
    addFile(command, args, true);
    addOutput(command, args,
              "File to write: .bvh (or - for standard output), or glTF 2.0 as .glb or .gltf");
    addPose(command, args);
    addFrame(command, args);
    // The README lists it, to be refused with its reason.
    command.add_option("--time", args.moment.time,
                       "Refused: a BVH frame cannot hold a moment between frames (give --frame)");
    declareClipOptions(command, args.clip);
}

int runConvert(const Args& args) {
    Moment moment;
    const std::string picked =
        args.moment.time.empty()
            ? checkWithOutput(args, moment)
            : "--time picks a moment between frames, which a BVH frame cannot hold: give --frame";
    const std::string ext = extensionOf(args.output);
    const bool gltf = (ext == "glb" || ext == "gltf") && !isStandardOutput(args.output);
    std::string why = !picked.empty() || gltf
                          ? picked
                          : checkExtension(args.output, "convert", "bvh", ".bvh, .glb or .gltf");
    ClipPlan plan;
    if (why.empty()) {
        why = parseClipOptions(args.clip, plan);
    }
    if (!why.empty()) {
        return usageError(why, "convert");
    }
    SkeletalModel model;
    if (!loadInputs(args.inputs, moment, model)) {
        return kExitInput;
    }
    // A BVH goes out as read, unless a pose or a moment picks one frame.
    const bool oneFrame = !args.inputs.posePath.empty() || moment.kind != Moment::Kind::kFirstFrame;
    const ExportMotion motion = oneFrame ? ExportMotion::kCurrentPose : ExportMotion::kAsLoaded;
    SkelData data;
    Clip clip;
    exportRecords(model, motion, data, clip);
    why = applyClipOptions(plan, data.channels, clip);
    if (!why.empty()) {
        return usageError(why, "convert");
    }
    Diagnostic diag;
    std::string bytes;
    if (gltf) {
        // The glTF writer reads the model: it gets the trimmed, reversed or
        // resampled clip as its own.
        const bool edited = plan.trim || plan.reverse || plan.fps > 0.0;
        if (edited && !model.replaceClip(std::move(clip), &diag)) {
            std::cerr << diag.str() << '\n';
            return kExitInput;
        }
        const GltfContainer container =
            ext == "glb" ? GltfContainer::kBinary : GltfContainer::kText;
        if (!formatGltf(model, edited ? ExportMotion::kAsLoaded : motion, container, args.output,
                        bytes, diag)) {
            std::cerr << diag.str() << '\n';
            return kExitInput;
        }
    } else {
        bytes = formatBvh(data, clip);
    }
    if (!writeFileAtomically(args.output, bytes, diag)) {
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
    addTime(command, args);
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
         "Write the skeleton and its motion as BVH, or as glTF 2.0 (.glb, .gltf: joints, "
         "animation, skin and a figure mesh): a .bvh as read, a .skel (or a --pose or --frame) "
         "as one frame",
         declareConvert, runConvert},
        {"mirror",
         "Write the pose mirrored across the figure's symmetry plane (found from its rest "
         "geometry) as a .pose file",
         declareMirror, runMirror},
        {"stats",
         "Print the numbers of a motion: foot contacts and skating, ground penetration, jitter, "
         "bone length drift, the root's path",
         declareStats, runStats},
        {"compare",
         "Print how far apart two clips are: per joint the mean and largest position distance "
         "and the mean rotation difference, and the MPJPE",
         declareCompare, runCompare},
    };
    return table;
}

}  // namespace skel::cli
