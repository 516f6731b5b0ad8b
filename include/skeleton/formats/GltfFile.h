// GltfFile: glTF 2.0 (.gltf JSON or .glb binary, read with tinygltf) into
// the plain records every reader produces: SkelData for the hierarchy and a
// Clip for the motion, as BVH gives them (docs/formats.md, "glTF").
//
// The skeleton is the joints of one skin (GltfOptions::skin; by default the
// first skin whose joints the chosen animation moves, else the first skin),
// or, for a file without skins, every node of the scene. Joints are stored
// parents first (depth-first pre-order of the node tree, root 0); each is
// named after its node (control characters as spaces), or node<i>. A skin
// whose joints have several roots, or a scene of several root nodes, gets
// one joint above them: the skin's `skeleton` node when that is no joint,
// else "root" at the origin. Every node between or above the joints (joint
// or not) contributes its transform, from `matrix` or TRS, scale included.
//
// The model's joints are rigid (a translation and Euler rotation channels),
// so each joint gets six channels (Xposition Yposition Zposition Zrotation
// Xrotation Yrotation) whose values put it at its exact glTF world position:
// the world matrices are computed in double precision with every scale, and
// each joint's frame is its world matrix's nearest rotation (the polar
// factor; a mirroring matrix has one axis flipped first). Bone lengths and
// positions are exact (to float rounding), scale shows in where children
// are, and nothing of the scale is lost to the picture: a joint is a point.
//
// The motion is one animation (GltfOptions::animation), sampled as
// GltfSampler.h says, into frames of one rate from its first key time to its
// last (clip time 0 = the first key): the keys' own spacing when every
// sampler's keys are evenly spaced on one grid, else 1/rate (30 fps when no
// rate is given); the last frame may lie past the last key, and samples the
// clamped value. With exactTime >= 0 the spacing is adjusted (by less than
// half a frame) so that exactTime is a frame: the model's setTime then
// shows exactly the glTF pose at that time. A file without animations gives
// a one-frame clip of the rest pose (a joint's rest rotation lives in the
// clip, since the model's rest has none).
//
// Content decides: isGltfText. Buffers are read from data URIs, from the
// GLB's binary chunk, or from files beside the .gltf (baseDir; regular files
// only, within kMaxFileBytes). Images are never decoded (external ones never
// read). Limits: kMaxJoints, kMaxDepth, kMaxFrames, kMaxClipValues,
// kMaxGltfSamples, and
// kMaxCoordinate for every world position.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "skeleton/formats/Diagnostic.h"
#include "skeleton/formats/SkelData.h"
#include "skeleton/model/Clip.h"

namespace skel {

// What to take from a glTF file; the defaults are the documented choices.
struct GltfOptions {
    int skin = -1;          // Skin index; -1: the default skin.
    std::string animation;  // Index (digits) or name; "": the first.
    double rate = 0.0;      // Frames per second for uneven keys; 0: 30.
    double exactTime = -1;  // Seconds (clip time) that must be a frame; < 0: none.
};

// Default frame rate for animations whose keys are not evenly spaced.
inline constexpr double kGltfDefaultRate = 30.0;
// The --rate range.
inline constexpr double kGltfMaxRate = 1000.0;
// Most joint samples (joints times frames) one animation is resampled into:
// the work a small file can ask for is bounded (8 million is a 100-joint
// capture of 22 minutes at 60 fps).
inline constexpr double kMaxGltfSamples = 8e6;

// What a glTF file holds, for `check`.
struct GltfSummary {
    struct Animation {
        std::string name;       // As in the file ("" when unnamed).
        double duration = 0.0;  // Last key time minus first; NaN when unreadable.
    };
    std::vector<std::string> skins;  // Names ("" when unnamed).
    std::vector<Animation> animations;
    int skin = -1;         // The skin read; -1: the scene's node tree.
    int animation = -1;    // The animation read; -1: none.
    bool keyRate = false;  // The frames are the keys' own spacing.
};

// True when `text` is glTF by content: it starts with the GLB magic "glTF",
// or (after an optional UTF-8 byte order mark and JSON blanks) with '{' (a
// JSON object; without an `asset` the reader says so).
bool isGltfText(std::string_view text);

// True when `head`, the start of a text, tells isGltfText's answer for the
// whole text.
bool isGltfTextKnown(std::string_view head);

// Reads a glTF file's bytes by the rules above. On failure returns false,
// fills diag (file = fileName, no line: FILE: error: WHAT, naming the node,
// skin, accessor, sampler or animation at fault) and leaves out, clip and
// summary untouched. `baseDir` is where relative buffer URIs are found ("" for
// the working directory).
bool parseGltf(std::string_view bytes, std::string_view fileName, const std::string& baseDir,
               const GltfOptions& options, SkelData& out, Clip& clip, Diagnostic& diag,
               GltfSummary* summary = nullptr);

// parseGltf on the input `path` (read as Files.h reads inputs, within
// kMaxFileBytes) for its summary alone. False with diag filled when it cannot
// be read, and false with an empty diag.message when it is no glTF.
bool readGltfSummary(const std::string& path, const GltfOptions& options, GltfSummary& summary,
                     Diagnostic& diag);

// The folder part of a path, for parseGltf's baseDir ("" when there is none).
std::string gltfBaseDir(const std::string& path);

}  // namespace skel
