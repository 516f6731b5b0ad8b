// Framing: how the window shows the open figure - its fit into the
// assignment's view, the ground it stands on, and the camera that follows
// its root as a clip moves it. Pure math on the model: tested without GL.
#pragma once

#include <glm/vec3.hpp>

#include "render/Camera.h"
#include "render/Lines.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel::app {

enum class FitTo {
    kOnLoad,  // BVH: render::fitFor, as skeleton-cli frames it. .skel: the
              // assignment's camera, unless the figure would not be seen in
              // it (far larger or smaller than a unit, or off to one side).
    kFigure,  // The figure as it stands now (the 'f' key).
    kPath,    // Every frame of the clip: the whole path it moves along.
};

struct Framing {
    render::Fit fit;
    render::UpAxis up = render::UpAxis::kY;
    // What the fit was made from: the figure's size (0: the assignment's
    // camera, no fit) and the centre it put in the middle, model units.
    float size = 0.0f;
    glm::vec3 centre{0.0f};
    float ground = 0.0f;  // Height of the ground along `up`, model units.
    float extent = 1.0f;  // Largest side of the clip's box, model units.
};

Framing frameModel(const SkeletalModel& model, render::UpAxis up, FitTo what);

// The fit that follows the figure as it moves: centred on its pose now
// across the ground, as when it was framed along the up axis (the ground
// stays still). For a figure framed on load this is exactly the fit
// `skeleton-cli render --frame N` draws frame N with (render::fitFor).
render::Fit followFigure(const Framing& framing, const SkeletalModel& model);

// Whether the clip moves its root across the ground by more than a tenth of
// the figure's size: such clips are followed by default.
bool hasRootMotion(const SkeletalModel& model, render::UpAxis up);

// The ground the figure was framed on (render::groundUnder of the clip and
// the pose it was framed in), for render::appendGround under its root.
render::Ground groundOf(const Framing& framing);

// 1 for y, 2 for z.
inline int upIndex(render::UpAxis up) {
    return up == render::UpAxis::kZ ? 2 : 1;
}

}  // namespace skel::app
