#include "cli/StrobeRender.h"

#include <iostream>

#include "cli/Usage.h"

namespace skel::cli {

int preparePictures(const PictureChoice& choice, SkeletalModel& model, render::UpAxis up,
                    PictureSetup& out) {
    bool usage = false;
    if (const std::string why = resolvePictures(choice, model, up, out.options, usage);
        !why.empty()) {
        if (usage) {
            return usageError(why, "render");
        }
        std::cerr << model.sourceName() << ": error: " << why << '\n';
        return kExitInput;
    }
    out.motion = render::sampleMotion(model, out.options);
    return 0;
}

int loadForPictures(const Inputs& in, const PictureChoice& choice, render::UpAxis up,
                    const Moment* moment, SkeletalModel& model, PictureSetup& out) {
    if (!loadSkeletonInput(in, model)) {
        return kExitInput;
    }
    if (const int status = preparePictures(choice, model, up, out)) {
        return status;
    }
    if ((moment && !applyMoment(*moment, model)) || !loadPoseInput(in, model)) {
        return kExitInput;
    }
    return 0;
}

bool drawPicture(headless::OffscreenRenderer& renderer, SkeletalModel& model,
                 const PictureSetup& setup, const Bounds& clip, const RenderSettings& settings,
                 double now, Image& image, const Pose* pose) {
    render::Picture picture;
    render::composePicture(model, setup.options, &setup.motion, clip, settings.view, settings.width,
                           settings.height, now, picture, pose);
    std::string error;
    if (!renderer.draw(picture.frame, render::Style{}, image, &error)) {
        std::cerr << "skeleton-cli: error: " << error << '\n';
        return false;
    }
    return true;
}

double pictureTime(const PictureSetup& setup, const Moment& moment, const Clip& clip) {
    if (!setup.options.strobe.empty()) {
        return setup.options.strobe.back().time;
    }
    switch (moment.kind) {
        case Moment::Kind::kFrame:
            return static_cast<double>(moment.frame) * clip.frameTime;
        case Moment::Kind::kTime:
            return moment.time;
        default:
            return 0.0;
    }
}

std::string checkPictureUse(const PictureChoice& choice, const Moment& moment, bool oneImage) {
    if (!choice.strobe) {
        return "";
    }
    if (moment.kind != Moment::Kind::kFirstFrame) {
        return "--strobe chooses its own frames: give no --frame, --time or --frames with it";
    }
    return oneImage ? "" : "--strobe draws one image: give -o OUT.png";
}

}  // namespace skel::cli
