// Labels.h's appendJointLabels, beside the Renderer's Frame and Figure (the
// rest of Labels.h is in the GL-free skeleton_render_math).
#include <algorithm>

#include "render/Labels.h"
#include "render/Renderer.h"
#include "skeleton/model/SkeletalModel.h"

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

}  // namespace skel::render
