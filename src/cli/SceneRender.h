// `skeleton-cli render A.bvh B.bvh ...`: a scene of several files
// (skeleton/scene/Scene.h), laid out by --layout, drawn one figure per
// file in its colour (render/SceneFrame.h), to a PNG, a folder of PNGs or
// a video, as render draws one file.
//
// Time is scene time: --time T is T seconds into the scene, --frame N and
// --frames count frames at the first file's rate (frame N is N times its
// frame time), over the scene's span (the clip that ends last). Every file
// is loaded before anything is drawn: one that fails is its usual message,
// exit 1, and nothing is written. One file keeps render's own path, unless
// --colours asks for its colour (none: the built-in figure).
//
// --strobe A:B:STEP, --trail and --contacts draw as for one file
// (render/ScenePicture.h): the strobe's frames are scene frames (at the
// first file's rate, as --frame counts them), each character in its colour
// faded the same way; every --trail name must be a joint of every file;
// each character's trails and footprints are its own.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cli/Interrupt.h"
#include "cli/Options.h"
#include "cli/PictureOptions.h"
#include "cli/VideoPlan.h"
#include "headless/OffscreenRender.h"
#include "skeleton/formats/GltfFile.h"
#include "skeleton/scene/Scene.h"

namespace skel::cli {

// --layout as typed: "" or the usage message.
std::string parseLayout(const std::string& text, SceneLayout& out);

// --colours as typed: one RRGGBB hex colour (an optional leading #) per
// file, comma-separated, at most `files` of them; "" or the usage message.
std::string parseColours(const std::string& text, std::size_t files, std::vector<glm::vec3>& out);

enum class SceneOutput { kPng, kFolder, kVideo };

// What runRender checked, for a scene.
struct SceneJob {
    std::vector<std::string> files;
    std::string layout;
    std::string colours;   // --colours: RRGGBB,... in file order ("": the scene's)
    std::string posePath;  // Refused: a pose is one file's.
    Moment moment;
    SceneOutput output = SceneOutput::kPng;
    VideoOptions video;
    std::string path;  // --output
    RenderSettings settings;
    int ground = -1;         // --ground 1, --no-ground 0, -1: on when a character has a clip.
    PictureChoice pictures;  // --strobe, --trail, --contacts, --labels (its ground is `ground`).
    GltfOptions gltf;        // --skin, --animation, --rate: for every glTF file of the scene.
};

// Renders the scene and prints what it wrote; the exit status.
int renderScene(const SceneJob& job);

// The renderer, ready, with the size checked against what it can draw
// (Commands.cpp; both render paths start theirs with it). Prints the error
// and returns its exit status, or 0.
int startRenderer(headless::OffscreenRenderer& renderer, const RenderSettings& settings);

// A video of `plan`'s frames at `output` (Commands.cpp; both render paths
// write theirs with it): the container by --format or the extension, the
// sound of --audio, written atomically. `encode` draws and writes every
// frame (false: it failed, and said why); a failure or a signal leaves
// nothing at `output`. Prints what was written (unless to standard output)
// and returns the exit status.
int encodeVideo(const std::string& output, const VideoOptions& options,
                const RenderSettings& settings, const VideoPlan& plan,
                const std::function<bool(video::VideoWriter&, const InterruptGuard&)>& encode);

// Loads every file (at most one "-") as a character of `scene`, in order,
// each glTF file with `gltf`'s choices: false, having printed the first
// failure, when any fails.
bool loadScene(const std::vector<std::string>& files, const GltfOptions& gltf, Scene& scene);

}  // namespace skel::cli
