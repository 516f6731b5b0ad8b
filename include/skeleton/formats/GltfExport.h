// GltfExport: a loaded model, its motion and a figure to see it by, as a
// glTF 2.0 asset (a .glb, or a .gltf with its buffer embedded), built and
// serialised with tinygltf.
//
// What is written (docs/formats.md, "Writing glTF"), from the records that a
// BVH file is written from (Export.h's exportRecords, joints depth-first,
// children in file order):
//   - node i is record joint i, named as it, with its rest offset as its
//     translation and no rotation (the rest pose); the scene's roots are the
//     root joint and the figure's node;
//   - one animation, "motion": a translation sampler for every joint with
//     position channels (its offset with each channel's value in place), a
//     rotation sampler for every joint with rotation channels (the product of
//     its channels as a unit quaternion, each key on the same side as the one
//     before, so LINEAR's slerp takes the shorter arc), all LINEAR, one key per
//     frame at time frame * frameTime;
//   - a skin over every joint node, its inverse bind matrices those of the rest
//     pose, skeleton = the root;
//   - the figure: one mesh of a sphere at every joint (radius 1/42 of the
//     figure's size in the clip's first frame, the renderer's 0.02 for the
//     assignment's 0.84-unit human) and a cylinder along every bone of
//     nonzero length (half that radius), in the rest pose, each vertex
//     weighted 1 to the joint it moves with (a bone: its parent joint), in
//     the assignment's colour (0.6, 1, 0.6).
// Units and axes are the model's (BVH is y-up as glTF is).
#pragma once

#include <cstddef>
#include <string>

#include "skeleton/formats/Diagnostic.h"
#include "skeleton/formats/Export.h"

class SkeletalModel;

namespace skel {

enum class GltfContainer {
    kBinary,  // .glb: the JSON chunk and the buffer in one binary file.
    kText,    // .gltf: JSON, the buffer embedded as a base64 data URI.
};

// Most joints a figure can be skinned to: JOINTS_0 holds unsigned shorts.
inline constexpr std::size_t kMaxGltfJoints = 65'536;

// The model as a glTF asset, in `out`. `motion` as exportRecords takes it
// (the clip as loaded, or one frame of the current pose). False, with `diag`
// naming `name` and `out` left as it was, for a model without joints, one
// with more than kMaxGltfJoints joints, a joint whose name is not UTF-8
// (glTF's JSON is), or an asset beyond a GLB's 4 GiB.
bool formatGltf(const SkeletalModel& model, ExportMotion motion, GltfContainer container,
                const std::string& name, std::string& out, Diagnostic& diag);

}  // namespace skel
