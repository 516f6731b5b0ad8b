// Labels.h's appendJointLabels, appendSceneLabels and appendCharacterNames, beside the Renderer's
// Frame and Figure (the rest of Labels.h is in the GL-free skeleton_render_math).
#include <algorithm>

#include "render/Frame.h"
#include "render/Labels.h"
#include "skeleton/model/SkeletalModel.h"
#include "skeleton/scene/Scene.h"

namespace skel::render {

void appendJointLabels(const SkeletalModel& model, const Figure& figure, const Frame& frame,
                       std::vector<Label>& out) {
    const glm::vec2 size(static_cast<float>(frame.width), static_cast<float>(frame.height));
    const std::size_t count = std::min({figure.jointCount, model.jointCount(), kMaxJointLabels});
    for (std::size_t i = 0; i < count; ++i) {
        const glm::vec3 p = projectToPixels(frame.view, frame.fit, frame.pivot, size,
                                            glm::vec3(figure.joints[i][3]));
        if (p.z > 0.0f) {
            Label label;
            label.anchor = glm::vec2(p);
            label.text = jointLabelText(model, static_cast<int>(i));
            out.push_back(std::move(label));
        }
    }
}

void appendSceneLabels(const Scene& scene, const Frame& frame, std::vector<Label>& out) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < scene.size() && k < frame.figures.size(); ++i) {
        if (scene.drawn(i)) {
            appendJointLabels(scene[i].model, frame.figures[k++], frame, out);
        }
    }
}

void appendCharacterNames(const Scene& scene, const Frame& frame, UpAxis up,
                          std::vector<Label>& out) {
    const glm::vec2 size(static_cast<float>(frame.width), static_cast<float>(frame.height));
    const int axis = up == UpAxis::kZ ? 2 : 1;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        if (!scene.drawn(i)) {
            continue;
        }
        const Bounds box = scene.currentBox(i);
        glm::vec3 top = box.center();
        top[axis] = box.max[axis] + 0.08f * box.size()[axis];
        const glm::vec3 p = projectToPixels(frame.view, frame.fit, frame.pivot, size, top);
        if (p.z > 0.0f) {
            Label label;
            label.anchor = glm::vec2(p);
            label.text = scene[i].name;
            label.colour = glm::vec4(0.4f * scene[i].colour, 1.0f);
            out.push_back(std::move(label));
        }
    }
}

}  // namespace skel::render
