// Picture: everything `skeleton-cli render` and the window's view draw for
// one model at one moment, as a render::Frame - the figure (or a strobe of
// figures), the ground, trails and footprints - with no GL in it, so both
// front ends draw the same picture from the same options.
#pragma once

#include <vector>

#include "render/Frame.h"
#include "render/Labels.h"
#include "render/Lines.h"
#include "render/Strobe.h"
#include "render/Trails.h"
#include "skeleton/formats/Pose.h"

class SkeletalModel;

namespace skel::render {

struct PictureOptions {
    UpAxis up = UpAxis::kY;
    bool ground = true;
    std::vector<StrobeFigure> strobe;  // Empty: the model as it stands, one figure.
    std::vector<int> trails;           // Joints whose paths are drawn.
    double trailWindow = 0.0;          // Seconds before and after the moment; 0: the whole clip.
    bool footprints = false;
    bool labels = false;  // The joints' names beside them (Labels.h), over everything.
    glm::vec3 background = Style{}.background;
};

// The ground is drawn by default for clips (BVH figures), as the window does.
bool groundByDefault(const SkeletalModel& model);

// What trails and footprints are made from, sampled once for any number of
// pictures of the clip: every frame's positions (when trails or footprints
// are asked for) and the stats' contacts (footprints).
struct MotionSamples {
    ClipPositions positions;
    MotionStats stats;
};

// Samples the clip for `options`; leaves the model on the clip's last frame.
MotionSamples sampleMotion(SkeletalModel& model, const PictureOptions& options);

// The frame and what it points to. Not copied: the frame points into it.
struct Picture {
    Picture() = default;
    Picture(const Picture&) = delete;
    Picture& operator=(const Picture&) = delete;

    PosedStrobe strobe;
    LineList lines;
    std::vector<GlyphQuad> glyphs;
    Frame frame;
};

// The picture of `model` as it stands at `now` seconds of its clip (for
// trails and footprints), or of options.strobe, each posed with `pose`
// applied when given, seen through `view` at width x height. The fit is
// render::fitFor (the clip's box `clip`), or strobeFit for a strobe; the
// pivot is the root after it (a strobe of several: the middle of what it
// draws). A strobe's figures are drawn as thick for their size as one
// figure alone: the frame's fit.scale (which sets the thickness and the
// ground's cells) is fitFor's, its matrix strobeFit's. The ground (when
// asked) lies under the root (a strobe: the last figure's) as groundUnder
// of `clip` and what is drawn makes it; trails and footprints come from
// `motion` (which may be null when neither is asked for). A strobe leaves
// the model at its last entry's time; the picture points into `model` when
// there is no strobe. Labels (when asked) name the joints of the last
// figure drawn (a strobe's newest), at the framebuffer's scale 1.
void composePicture(SkeletalModel& model, const PictureOptions& options,
                    const MotionSamples* motion, const Bounds& clip, const ViewState& view,
                    int width, int height, double now, Picture& out, const Pose* pose = nullptr);

}  // namespace skel::render
