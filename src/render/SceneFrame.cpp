#include "render/SceneFrame.h"

#include <algorithm>

#include "render/Picture.h"

namespace skel::render {

namespace {

void addBox(Bounds& to, const Bounds& b) {
    if (!b.empty()) {
        to.add(b.min);
        to.add(b.max);
    }
}

// The scale a lone figure as large as the largest drawn one would be
// fitted with (its first frame's largest side): the fit's own scale for
// one character, or when nothing is fitted.
float thicknessScale(const Scene& scene, const Fit& fit) {
    if (fit.scale == 1.0f && fit.matrix == glm::mat4(1.0f)) {
        return fit.scale;
    }
    float largest = 0.0f;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        if (scene.drawn(i)) {
            const glm::vec3 size = scene.firstFrameBox(i).size();
            largest = std::max({largest, size.x, size.y, size.z});
        }
    }
    const Fit lone = fitToAssignmentFigure(largest, glm::vec3(0.0f), UpAxis::kY);
    return lone.matrix == glm::mat4(1.0f) ? fit.scale : lone.scale;
}

}  // namespace

Fit sceneFit(const Scene& scene, UpAxis up) {
    if (scene.size() == 1 && scene[0].model.format() == SkeletalModel::Format::kSkel) {
        return Fit{};
    }
    Bounds first, now, clip;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        if (scene.drawn(i)) {
            addBox(first, scene.firstFrameBox(i));
            addBox(now, scene.currentBox(i));
            addBox(clip, scene.clipBox(i));
        }
    }
    if (first.empty()) {
        return Fit{};
    }
    const glm::vec3 size = first.size();
    const int vertical = up == UpAxis::kZ ? 2 : 1;
    glm::vec3 centre = now.center();
    centre[vertical] = clip.center()[vertical];
    return fitToAssignmentFigure(std::max({size.x, size.y, size.z}), centre, up);
}

Frame sceneFrame(const Scene& scene, const ViewState& view, int width, int height, const Fit& fit) {
    Frame f;
    Bounds now;
    std::size_t lone = 0;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        if (!scene.drawn(i)) {
            continue;
        }
        const Character& c = scene[i];
        Figure figure;
        figure.joints = c.joints.data();
        figure.jointCount = c.joints.size();
        figure.bones = c.bones.data();
        figure.boneCount = c.bones.size();
        figure.colour = c.colour;
        f.figures.push_back(figure);
        addBox(now, scene.currentBox(i));
        lone = i;
    }
    f.view = view;
    f.fit = fit;
    f.fit.scale = thicknessScale(scene, fit);
    glm::vec3 pivot = now.empty() ? glm::vec3(0.0f) : now.center();
    if (f.figures.size() == 1 && !scene[lone].joints.empty()) {
        pivot = glm::vec3(
            scene[lone].joints[static_cast<std::size_t>(scene[lone].model.rootIndex())][3]);
    }
    f.pivot = glm::vec3(fit.matrix * glm::vec4(pivot, 1.0f));
    f.width = width;
    f.height = height;
    return f;
}

void appendSceneGround(const Scene& scene, const Frame& frame, UpAxis up, LineList& lines) {
    Bounds clip, now;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        if (!scene.drawn(i)) {
            continue;
        }
        for (const auto& [box, to] :
             {std::pair{scene.clipBox(i), &clip}, std::pair{scene.currentBox(i), &now}}) {
            if (!box.empty()) {
                to->add(box.min);
                to->add(box.max);
            }
        }
    }
    if (now.empty()) {
        return;
    }
    const int vertical = up == UpAxis::kZ ? 2 : 1;
    const Ground ground = groundUnder(clip.empty() ? now : clip, now, frame.fit.scale, vertical);
    appendGround(lines, ground, now.center());
}

bool sceneGroundByDefault(const Scene& scene) {
    for (std::size_t i = 0; i < scene.size(); ++i) {
        if (groundByDefault(scene[i].model)) {
            return true;
        }
    }
    return false;
}

}  // namespace skel::render
