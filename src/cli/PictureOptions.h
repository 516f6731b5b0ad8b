// render's picture options: --ground/--no-ground, --strobe A:B:STEP with
// --spread and --fade, --trail NAMES[:SECONDS], --contacts and --labels; declared on
// the command, checked as text, then resolved against the loaded model into
// the render::PictureOptions both front ends draw from (render/Picture.h).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "cli/Options.h"
#include "render/Picture.h"

namespace skel::cli {

// As typed.
struct PictureText {
    bool ground = false;
    bool noGround = false;
    std::string strobe;
    std::string spread;
    std::string fade;
    std::string trail;
    bool contacts = false;
    bool labels = false;
    // Whether --strobe and --trail were given (an empty value is refused).
    const CLI::Option* strobeOption = nullptr;
    const CLI::Option* trailOption = nullptr;
};

// Checked, before the model is read.
struct PictureChoice {
    int ground = -1;  // -1: render::groundByDefault; 0 off; 1 on.
    bool strobe = false;
    int first = 0, last = 0, step = 1;  // strobe
    float spread = 0.0f;
    float fade = render::kDefaultFade;
    std::string trailNames;     // Comma-separated; empty: no trails.
    double trailSeconds = 0.0;  // 0: the whole clip.
    bool contacts = false;
    bool labels = false;
};

void declarePictureOptions(CLI::App& command, PictureText& text);

// "" when good, else the usage message naming the bad value.
std::string parsePictures(const PictureText& text, PictureChoice& out);

// `choice` for `model`: the trail's joints by name (an unknown name is a
// usage message naming it) and the strobe's frames within the clip (an
// input error). Returns "" or the message; `usage` says which it is.
std::string resolvePictures(const PictureChoice& choice, const SkeletalModel& model,
                            render::UpAxis up, render::PictureOptions& out, bool& usage);

}  // namespace skel::cli
