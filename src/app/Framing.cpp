#include "app/Framing.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "skeleton/model/Bounds.h"

namespace skel::app {

namespace {

float largestSide(const skel::Bounds& b) {
    const glm::vec3 s = b.size();
    return std::max({s.x, s.y, s.z});
}

// A .skel figure is left in the assignment's view when it is between a
// quarter and four units large and its middle within a unit of the origin.
bool fitsTheAssignmentView(const skel::Bounds& b) {
    const float size = largestSide(b);
    return !b.empty() && size >= 0.25f && size <= 4.0f && glm::length(b.center()) <= 1.0f;
}

}  // namespace

Framing frameModel(const SkeletalModel& model, render::UpAxis up, FitTo what) {
    Framing f;
    f.up = up;
    if (model.empty()) {
        return f;
    }
    const int vertical = upIndex(up);
    const skel::Bounds clip = skel::clipBounds(model);
    const skel::Bounds now = skel::currentBounds(model);
    f.centre = now.center();
    if (what == FitTo::kOnLoad) {
        // As render::fitFor: sized by the first frame, centred on the pose now
        // across the ground and on the clip along the up axis.
        if (model.format() == SkeletalModel::Format::kBvh) {
            f.size = largestSide(skel::clipBounds(model, 0));
            f.centre[vertical] = clip.center()[vertical];
        } else if (!fitsTheAssignmentView(now)) {
            f.size = largestSide(now);
        }
    } else {
        const skel::Bounds& box = what == FitTo::kPath ? clip : now;
        f.size = largestSide(box);
        f.centre = box.center();
        f.centre[vertical] = clip.center()[vertical];  // The ground stays where it is.
    }
    f.fit = render::fitToAssignmentFigure(f.size, f.centre, up);
    const render::Ground ground = render::groundUnder(clip, now, f.fit.scale, vertical);
    f.ground = ground.height;
    f.extent = ground.extent;
    return f;
}

render::Fit followFigure(const Framing& framing, const SkeletalModel& model) {
    if (model.empty()) {
        return framing.fit;
    }
    const int vertical = upIndex(framing.up);
    glm::vec3 centre = skel::currentBounds(model).center();
    centre[vertical] = framing.centre[vertical];
    if (framing.size > 0.0f) {
        return render::fitToAssignmentFigure(framing.size, centre, framing.up);
    }
    render::Fit fit = framing.fit;  // The assignment's camera, moved along.
    fit.matrix = glm::translate(fit.matrix, framing.centre - centre);
    return fit;
}

bool hasRootMotion(const SkeletalModel& model, render::UpAxis up) {
    if (model.clip().frameCount < 2) {
        return false;
    }
    // The root's own path: the box of its positions over the clip.
    const Joint& root = *model.rootJoint();
    if (!root.channels.hasPosition()) {
        return false;
    }
    skel::Bounds path;
    const int vertical = upIndex(up);
    for (int f = 0; f < model.clip().frameCount; ++f) {
        glm::vec3 t = root.offset, unused(0.0f);
        skel::readChannelValues(root.channels, model.clip().frame(f) + root.firstChannel, t,
                                unused);
        t[vertical] = 0.0f;
        path.add(t);
    }
    const float figure = largestSide(skel::clipBounds(model, 0));
    return largestSide(path) > 0.1f * figure;
}

render::Ground groundOf(const Framing& framing) {
    return render::Ground{upIndex(framing.up), framing.ground, framing.extent, framing.fit.scale};
}

}  // namespace skel::app
