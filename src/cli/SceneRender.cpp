#include "cli/SceneRender.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/Inputs.h"
#include "cli/Interrupt.h"
#include "cli/Progress.h"
#include "cli/Usage.h"
#include "cli/VideoPlan.h"
#include "headless/OffscreenRender.h"
#include "image/FrameWriter.h"
#include "render/Labels.h"
#include "render/SceneFrame.h"
#include "render/ScenePicture.h"
#include "skeleton/formats/Files.h"
#include "video/VideoWriter.h"

namespace skel::cli {

std::string parseLayout(const std::string& text, SceneLayout& out) {
    if (text == "overlay") {
        out = SceneLayout::kOverlay;
    } else if (text == "row") {
        out = SceneLayout::kRow;
    } else if (text == "grid") {
        out = SceneLayout::kGrid;
    } else {
        return "--layout '" + text + "' is invalid: expected overlay, row or grid";
    }
    return "";
}

std::string parseColours(const std::string& text, std::size_t files, std::vector<glm::vec3>& out) {
    out.clear();
    const std::string expected =
        "' is invalid: expected RRGGBB hex colours separated by commas, "
        "at most one per file (e.g. 0072B2,CC79A7)";
    std::size_t start = 0;
    while (!text.empty()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        std::string_view word(text.data() + start, comma - start);
        if (!word.empty() && word[0] == '#') {
            word.remove_prefix(1);
        }
        unsigned value = 0;
        const auto r = std::from_chars(word.data(), word.data() + word.size(), value, 16);
        if (word.size() != 6 || r.ptr != word.data() + word.size() || out.size() == files) {
            return "--colours '" + text + expected;
        }
        out.emplace_back(static_cast<float>(value >> 16 & 255u) / 255.0f,
                         static_cast<float>(value >> 8 & 255u) / 255.0f,
                         static_cast<float>(value & 255u) / 255.0f);
        if (comma == text.size()) {
            break;
        }
        start = comma + 1;
    }
    return "";
}

bool loadScene(const std::vector<std::string>& files, const GltfOptions& gltf, Scene& scene) {
    for (const std::string& path : files) {
        SkeletalModel model;
        if (!loadSkeletonInput(Inputs{path, "", gltf}, model)) {
            return false;
        }
        scene.add(std::move(model), path);
    }
    return true;
}

namespace {

std::string g(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// The scene's timeline as a clip of the first file's rate, for the frame
// checks and video plans of one clip (VideoPlan.h): frame k is at k times
// the first file's frame time, up to the scene's end.
Clip timeline(const Scene& scene) {
    Clip c;
    c.frameTime = scene[0].model.clip().frameTime;
    c.frameCount = static_cast<int>(std::floor(scene.duration() / c.frameTime + 1e-6)) + 1;
    return c;
}

// "" when the moment is in the scene, else the error.
std::string checkMoment(const Scene& scene, const Clip& line, const Moment& m) {
    const std::string span = "the scene lasts " + g(scene.duration()) + " s, " +
                             counted(static_cast<std::size_t>(line.frameCount), "frame") + " at " +
                             scene[0].name + "'s rate (0.." + std::to_string(line.frameCount - 1) +
                             ")";
    if ((m.kind == Moment::Kind::kFrame || m.kind == Moment::Kind::kSequence) &&
        (m.kind == Moment::Kind::kFrame ? m.frame : m.last) >= line.frameCount) {
        return (m.kind == Moment::Kind::kFrame
                    ? "frame " + std::to_string(m.frame)
                    : "--frames " + std::to_string(m.frame) + ":" + std::to_string(m.last)) +
               " is out of range: " + span;
    }
    if (m.kind == Moment::Kind::kTime && !(m.time <= scene.duration() + line.frameTime / 2)) {
        return "time " + g(m.time) + " s is out of range: " + span;
    }
    return "";
}

// Scene time of the moment (not a sequence).
double momentTime(const Clip& line, const Moment& m) {
    return m.kind == Moment::Kind::kTime    ? m.time
           : m.kind == Moment::Kind::kFrame ? m.frame * line.frameTime
                                            : 0.0;
}

// The picture options of a scene, resolved, and its clips sampled for
// trails and footprints.
struct ScenePictures {
    render::ScenePictureOptions options;
    std::vector<render::MotionSamples> motion;
    bool labels = false;  // --labels
};

// The trails' joints in every file (a usage message names the first file
// without one) and the strobe's frames on the timeline `line` (an input
// error); "" or the message, `usage` saying which.
std::string resolveScenePictures(Scene& scene, const SceneJob& job, const Clip& line,
                                 ScenePictures& out, bool& usage) {
    const PictureChoice& choice = job.pictures;
    render::ScenePictureOptions& o = out.options;
    o.up = job.moment.up;
    o.ground = job.ground >= 0 ? job.ground == 1 : render::sceneGroundByDefault(scene);
    o.footprints = choice.contacts;
    out.labels = choice.labels;
    o.trailWindow = choice.trailSeconds;
    usage = true;
    for (std::size_t i = 0; i < scene.size() && !choice.trailNames.empty(); ++i) {
        o.trails.emplace_back();
        const std::string why =
            namedJoints("--trail", choice.trailNames, scene[i].model, o.trails.back());
        if (!why.empty()) {
            return why;
        }
    }
    usage = false;
    bool moving = false;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        moving = moving || !scene[i].model.clip().empty();
    }
    if ((choice.strobe || choice.contacts || !o.trails.empty()) && !moving) {
        return "no motion: --strobe, --trail and --contacts need a clip with frames (BVH or glTF)";
    }
    if (choice.strobe) {
        if (choice.last >= line.frameCount) {
            return "--strobe asks for frame " + std::to_string(choice.last) +
                   ", but the scene has " +
                   counted(static_cast<std::size_t>(line.frameCount), "frame") + " at " +
                   scene[0].name + "'s rate (0.." + std::to_string(line.frameCount - 1) + ")";
        }
        o.strobe =
            render::planStrobe(choice.first, choice.last, choice.step, line.frameTime, choice.fade,
                               choice.spread, render::kSkeletonColour, o.background);
    }
    out.motion = render::sampleSceneMotion(scene, o);
    return "";
}

// --labels: each character's name over it (not over a strobe's many
// figures) and its joints' names; of a strobe, its newest figure's, which
// are the frame's last ones (poseSceneStrobe's order).
std::vector<render::GlyphQuad> sceneLabels(const Scene& scene,
                                           const render::ScenePictureOptions& options,
                                           const render::Frame& frame) {
    std::vector<render::Label> labels;
    render::Frame newest = frame;
    std::size_t drawn = 0;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        drawn += scene.drawn(i) ? 1 : 0;
    }
    if (newest.figures.size() > drawn) {
        newest.figures.erase(newest.figures.begin(), newest.figures.end() - drawn);
    }
    if (options.strobe.empty()) {
        render::appendCharacterNames(scene, frame, options.up, labels);
    }
    render::appendSceneLabels(scene, newest, labels);
    return render::labelGlyphs(labels);
}

// Draws the scene at scene time `now` (a strobe: its own moments) with its
// pictures; prints the error and returns false on failure.
bool drawScene(headless::OffscreenRenderer& renderer, Scene& scene, const ScenePictures& pictures,
               const RenderSettings& settings, double now, Image& image) {
    render::ScenePicture picture;
    render::composeScenePicture(scene, pictures.options, &pictures.motion, settings.view,
                                settings.width, settings.height, now, picture);
    std::vector<render::GlyphQuad> glyphs;
    if (pictures.labels) {
        glyphs = sceneLabels(scene, pictures.options, picture.frame);
        picture.frame.glyphs = glyphs.data();
        picture.frame.glyphCount = glyphs.size();
    }
    std::string error;
    if (!renderer.draw(picture.frame, render::Style{}, image, &error)) {
        std::cerr << "skeleton-cli: error: " << error << '\n';
        return false;
    }
    return true;
}

int writeImage(Scene& scene, const SceneJob& job, const Clip& line, const ScenePictures& pictures,
               headless::OffscreenRenderer& renderer) {
    Image image;
    Diagnostic diag;
    if (!drawScene(renderer, scene, pictures, job.settings, momentTime(line, job.moment), image)) {
        return kExitInput;
    }
    if (!writePng(job.path, image, diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    if (!isStandardOutput(job.path)) {
        std::cout << job.path << '\n';
    }
    return 0;
}

int writeSequence(Scene& scene, const SceneJob& job, const Clip& line,
                  const ScenePictures& pictures, headless::OffscreenRenderer& renderer) {
    Diagnostic diag;
    if (!makeOutputDirectory(job.path, diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    FrameWriter writer;
    const Moment& m = job.moment;
    int written = 0;
    for (int f = m.frame;; f += m.step) {
        Image image;
        if (!drawScene(renderer, scene, pictures, job.settings, f * line.frameTime, image)) {
            return kExitInput;
        }
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.png", f);
        if (!writer.write(joinPath(job.path, name), std::move(image))) {
            break;
        }
        ++written;
        if (m.last - f < m.step) {
            break;
        }
    }
    if (!writer.finish(diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    std::cout << job.path << ": " << counted(static_cast<std::size_t>(written), "frame") << '\n';
    return 0;
}

// Every frame of the plan into the encoder; false on failure (printed).
bool encodeScene(Scene& scene, const SceneJob& job, const Clip& line, const VideoPlan& plan,
                 const ScenePictures& pictures, headless::OffscreenRenderer& renderer,
                 video::VideoWriter& writer, const InterruptGuard& interrupt) {
    Progress progress(plan.frames);
    FrameWriter encoder([&writer](const std::string&, const Image& image, Diagnostic& d) {
        return writer.write(image.rgba.data(), d);
    });
    for (std::int64_t k = 0; k < plan.frames && interrupt.signal() == 0; ++k) {
        const double now = plan.byFrame
                               ? (plan.first + static_cast<double>(k) * plan.step) * line.frameTime
                               : plan.timeOf(k);
        Image image;
        if (!drawScene(renderer, scene, pictures, job.settings, now, image)) {
            return false;
        }
        if (!encoder.write("", std::move(image))) {
            break;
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

int writeVideo(Scene& scene, const SceneJob& job, const Clip& line, const ScenePictures& pictures,
               headless::OffscreenRenderer& renderer) {
    VideoPlan plan;
    if (const std::string why = planVideo(line, job.moment, job.video, plan); !why.empty()) {
        std::cerr << "skeleton-cli: error: " << why << '\n';
        return kExitInput;
    }
    return encodeVideo(job.path, job.video, job.settings, plan,
                       [&](video::VideoWriter& writer, const InterruptGuard& interrupt) {
                           return encodeScene(scene, job, line, plan, pictures, renderer, writer,
                                              interrupt);
                       });
}

}  // namespace

int renderScene(const SceneJob& job) {
    SceneLayout layout = SceneLayout::kOverlay;
    std::vector<glm::vec3> colours;
    std::string why = parseLayout(job.layout, layout);
    if (why.empty()) {
        why = parseColours(job.colours, std::max<std::size_t>(job.files.size(), 1), colours);
    }
    if (why.empty() && !job.posePath.empty()) {
        why = "--pose applies to one file drawn alone: give one FILE, without --colours";
    }
    if (why.empty() && std::count(job.files.begin(), job.files.end(), "-") > 1) {
        why = "FILE '-' is given more than once: standard input can be read once";
    }
    if (!why.empty()) {
        return usageError(why, "render");
    }
    Scene scene;
    if (!loadScene(job.files.empty() ? std::vector<std::string>{""} : job.files, job.gltf, scene)) {
        return kExitInput;
    }
    for (std::size_t i = 0; i < colours.size(); ++i) {
        scene[i].colour = colours[i];
    }
    scene.arrange(layout, job.moment.up == render::UpAxis::kZ ? 2 : 1);
    const Clip line = timeline(scene);
    if (const std::string bad = checkMoment(scene, line, job.moment); !bad.empty()) {
        std::cerr << "skeleton-cli: error: " << bad << '\n';
        return kExitInput;
    }
    if (job.output == SceneOutput::kVideo && !video::haveH264Encoder()) {
        std::cerr << "skeleton-cli: error: the installed libavcodec has no H.264 encoder "
                     "(libx264): cannot write "
                  << job.path << '\n';
        return kExitInput;
    }
    ScenePictures pictures;
    bool usage = false;
    if (const std::string bad = resolveScenePictures(scene, job, line, pictures, usage);
        !bad.empty()) {
        if (usage) {
            return usageError(bad, "render");
        }
        std::cerr << "skeleton-cli: error: " << bad << '\n';
        return kExitInput;
    }
    headless::OffscreenRenderer renderer;
    if (const int status = startRenderer(renderer, job.settings)) {
        return status;
    }
    switch (job.output) {
        case SceneOutput::kVideo:
            return writeVideo(scene, job, line, pictures, renderer);
        case SceneOutput::kFolder:
            return writeSequence(scene, job, line, pictures, renderer);
        case SceneOutput::kPng:
            break;
    }
    return writeImage(scene, job, line, pictures, renderer);
}

}  // namespace skel::cli
