// What a command reads: the skeleton (a file, standard input or the built-in
// figure), the moment of its clip, and a pose. Each loader prints its
// warnings and, when it fails, its error (FILE[:LINE[:COL]]: error: WHAT) on
// standard error, and returns false; the caller exits with kExitInput.
#pragma once

#include <string>
#include <vector>

#include "cli/Options.h"
#include "skeleton/formats/GltfFile.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel::cli {

// A skeleton (empty: the built-in figure) and an optional pose, either of
// which may be "-" for standard input.
struct Inputs {
    std::string skelPath;
    std::string posePath;
    GltfOptions gltf;  // --skin, --animation, --rate (a glTF FILE's choices)
};

// The usage error of the two paths (both "-"), or "".
std::string checkInputs(const Inputs& in);

// Reads the skeleton into `model`, its matrices computed.
bool loadSkeletonInput(const Inputs& in, SkeletalModel& model);

// Samples the moment asked for (not a sequence); false when the clip has no
// such frame or time.
bool applyMoment(const Moment& moment, SkeletalModel& model);

// Applies the pose file, if any, after the moment.
bool loadPoseInput(const Inputs& in, SkeletalModel& model);

// The joints a comma-separated list of names (`option`'s value, e.g.
// stats --feet, compare --joints) names in `model`, in order: "" when each
// names exactly one joint, once, else the usage message naming the first
// that does not ("--feet 'a,b': no joint of FILE is called 'b'").
std::string namedJoints(const std::string& option, const std::string& text,
                        const SkeletalModel& model, std::vector<int>& out);

// The skeleton, at the moment asked for, with the pose applied. A --time
// moment of a glTF file is made one of its clip's frames (GltfOptions::
// exactTime), so that it is sampled exactly.
bool loadInputs(const Inputs& in, const Moment& moment, SkeletalModel& model);

}  // namespace skel::cli
