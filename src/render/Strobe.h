// Strobe: several moments of a motion drawn as figures of one picture (a
// strobe image, or the window's onion skin), with no GL in it.
//
// A strobe is a list of StrobeFigure, each a pose time, a colour and an
// offset, in drawing order: what a scene of several characters will list
// too, one entry per character and moment. planStrobe and planOnionSkin
// make the lists; poseStrobe samples a model at each entry into matrices the
// renderer draws (render::Figure); strobeFit frames all of them.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "render/Camera.h"
#include "render/Frame.h"
#include "skeleton/formats/Pose.h"
#include "skeleton/model/Bounds.h"

class SkeletalModel;

namespace skel::render {

// --fade's default: the oldest figure goes 70% of the way to the background.
inline constexpr float kDefaultFade = 0.7f;

struct StrobeFigure {
    double time = 0.0;       // Seconds after the clip's first frame.
    glm::vec3 colour{0.0f};  // As drawn (already faded).
    float fade = 0.0f;       // How far `colour` was blended towards the background.
    glm::vec3 offset{0.0f};  // Added to every joint, model units.
};

// `colour` blended towards `background` by `amount` (0: itself, 1: the background).
glm::vec3 fadeTowards(const glm::vec3& colour, const glm::vec3& background, float amount);

// Frames first, first + step, ..., up to last (step >= 1, first <= last) of
// a clip of `frameTime` seconds a frame, in time order. The last is in
// `colour`; the k-th of n is blended towards `background` by
// fade * (n - 1 - k) / (n - 1), so the oldest by `fade` (0..1). Each is
// `spread` model units further along x than the one before, the first at 0.
std::vector<StrobeFigure> planStrobe(int first, int last, int step, double frameTime, float fade,
                                     float spread, const glm::vec3& colour,
                                     const glm::vec3& background);

// The onion skin of frame `current` of a clip of `frames` frames: `before`
// ghosts before it and `after` after, `step` frames apart (those inside
// the clip), each blended towards the background by fade * distance / the
// larger count (distance 1.. in ghosts), then the current frame in
// `colour`, drawn last. Ghosts before are in time order, then those after.
// With no ghosts after, this is planStrobe of the same frames.
std::vector<StrobeFigure> planOnionSkin(int current, int frames, int before, int after, int step,
                                        double frameTime, float fade, const glm::vec3& colour,
                                        const glm::vec3& background);

// The matrices of each entry of a strobe: figures[i] is plan[i]'s pose.
struct PosedStrobe {
    std::vector<std::vector<glm::mat4>> joints;
    std::vector<std::vector<glm::mat4>> bones;
    std::vector<glm::vec3> colours;
    Bounds box;  // Every drawn joint, offsets included.

    // One render::Figure an entry, pointing into this object's lists.
    std::vector<Figure> figures() const;
};

// Samples `model` at each entry's time (on a frame exactly: setFrame; else
// setTime), applies `pose` after each when given, and copies its matrices,
// moved by the entry's offset. The model is left at the last entry's time.
PosedStrobe poseStrobe(SkeletalModel& model, const std::vector<StrobeFigure>& plan,
                       const Pose* pose = nullptr);

// The fit of a strobe `posed` just made from `model`: as render::fitFor,
// but sized by the larger of the figure's first frame and the box of every
// drawn joint, and centred on that box across the ground (on the clip's box
// `clip` along `up`), so that every figure is in view. For one figure this
// is fitFor at its pose, so a strobe of one frame is a render of it.
Fit strobeFit(const SkeletalModel& model, UpAxis up, const Bounds& clip, const PosedStrobe& posed);

}  // namespace skel::render
