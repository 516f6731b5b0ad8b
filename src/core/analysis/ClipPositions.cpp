#include "skeleton/analysis/ClipPositions.h"

#include "skeleton/model/SkeletalModel.h"

namespace skel {

ClipPositions samplePositions(SkeletalModel& model) {
    ClipPositions out;
    const Clip& clip = model.clip();
    if (clip.empty() || model.empty()) {
        return out;
    }
    out.frames = clip.frameCount;
    out.joints = static_cast<int>(model.jointCount());
    out.frameTime = clip.frameTime;
    out.world.resize(static_cast<std::size_t>(out.frames) * model.jointCount());
    glm::vec3* p = out.world.data();
    for (int f = 0; f < out.frames; ++f) {
        model.setFrame(f);
        for (const glm::mat4& m : model.jointMatList) {
            *p++ = glm::vec3(m[3]);
        }
    }
    return out;
}

}  // namespace skel
