// What render draws into each image besides the bare figure - the ground,
// trails, footprints - and the strobe image (--strobe), through
// render::composePicture, the picture the window draws too.
#pragma once

#include <string>

#include "cli/Inputs.h"
#include "cli/Options.h"
#include "cli/PictureOptions.h"
#include "headless/OffscreenRender.h"
#include "image/Image.h"
#include "render/Picture.h"

namespace skel::cli {

// render's picture options for one model: resolved, and the clip sampled
// once for trails and footprints.
struct PictureSetup {
    render::PictureOptions options;
    render::MotionSamples motion;
};

// Resolves `choice` for `model` and samples its clip when trails or
// footprints need it (the model is then left on the clip's last frame: set
// the moment after this). Prints the error and returns its exit status
// (kExitUsage for an unknown joint, kExitInput for a clip without the
// frames), or 0.
int preparePictures(const PictureChoice& choice, SkeletalModel& model, render::UpAxis up,
                    PictureSetup& out);

// Reads the skeleton, prepares its pictures (preparePictures), samples
// `moment` when given (not a sequence), then applies the pose file, if
// any. Prints the error and returns its exit status, or 0.
int loadForPictures(const Inputs& in, const PictureChoice& choice, render::UpAxis up,
                    const Moment* moment, SkeletalModel& model, PictureSetup& out);

// The model as it stands at `now` seconds (or the setup's strobe, each
// figure with `pose` applied when given) in one image, framed by the clip's
// box `clip`. Prints the error and returns false on failure.
bool drawPicture(headless::OffscreenRenderer& renderer, SkeletalModel& model,
                 const PictureSetup& setup, const Bounds& clip, const RenderSettings& settings,
                 double now, Image& image, const Pose* pose = nullptr);

// The moment a picture shows, in seconds: a strobe's last frame, or the
// moment asked for.
double pictureTime(const PictureSetup& setup, const Moment& moment, const Clip& clip);

// "" when the picture options go with the output and moment asked for,
// else the usage message (a strobe is one image of its own frames).
std::string checkPictureUse(const PictureChoice& choice, const Moment& moment, bool oneImage);

}  // namespace skel::cli
