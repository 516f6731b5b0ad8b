#include "render/Strobe.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "skeleton/model/SkeletalModel.h"

namespace skel::render {

glm::vec3 fadeTowards(const glm::vec3& colour, const glm::vec3& background, float amount) {
    return colour + (background - colour) * std::clamp(amount, 0.0f, 1.0f);
}

std::vector<StrobeFigure> planStrobe(int first, int last, int step, double frameTime, float fade,
                                     float spread, const glm::vec3& colour,
                                     const glm::vec3& background) {
    std::vector<StrobeFigure> plan;
    if (step < 1 || last < first) {
        return plan;
    }
    const int n = (last - first) / step + 1;
    plan.reserve(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
        StrobeFigure s;
        s.time = static_cast<double>(first + k * step) * frameTime;
        const float age = n > 1 ? static_cast<float>(n - 1 - k) / static_cast<float>(n - 1) : 0.0f;
        s.fade = std::clamp(fade * age, 0.0f, 1.0f);
        s.colour = fadeTowards(colour, background, s.fade);
        s.offset = glm::vec3(spread * static_cast<float>(k), 0.0f, 0.0f);
        plan.push_back(s);
    }
    return plan;
}

std::vector<StrobeFigure> planOnionSkin(int current, int frames, int before, int after, int step,
                                        double frameTime, float fade, const glm::vec3& colour,
                                        const glm::vec3& background) {
    std::vector<StrobeFigure> plan;
    const int most = std::max(before, after);
    const auto add = [&](int frame, int distance) {
        if (frame < 0 || frame >= frames) {
            return;
        }
        StrobeFigure s;
        s.time = static_cast<double>(frame) * frameTime;
        const float amount =
            most > 0 ? fade * static_cast<float>(distance) / static_cast<float>(most) : 0.0f;
        s.fade = std::clamp(amount, 0.0f, 1.0f);
        s.colour = fadeTowards(colour, background, s.fade);
        plan.push_back(s);
    };
    step = std::max(step, 1);
    for (int d = before; d >= 1; --d) {
        add(current - d * step, d);
    }
    for (int d = 1; d <= after; ++d) {
        add(current + d * step, d);
    }
    add(current, 0);
    return plan;
}

std::vector<Figure> PosedStrobe::figures() const {
    std::vector<Figure> out(joints.size());
    for (std::size_t i = 0; i < joints.size(); ++i) {
        out[i].joints = joints[i].data();
        out[i].jointCount = joints[i].size();
        out[i].bones = bones[i].data();
        out[i].boneCount = bones[i].size();
        out[i].colour = colours[i];
    }
    return out;
}

namespace {

// The model at `seconds`: exactly frame f when the time is on one.
void sampleAt(SkeletalModel& model, double seconds) {
    const double frameTime = model.clip().frameTime;
    const double u = seconds / frameTime;
    const double nearest = std::round(u);
    if (std::abs(u - nearest) < 1e-6 && nearest >= 0.0 &&
        nearest < static_cast<double>(model.clip().frameCount)) {
        model.setFrame(static_cast<int>(nearest));
    } else {
        model.setTime(seconds);
    }
}

}  // namespace

PosedStrobe poseStrobe(SkeletalModel& model, const std::vector<StrobeFigure>& plan,
                       const Pose* pose) {
    PosedStrobe out;
    for (const StrobeFigure& s : plan) {
        if (!model.clip().empty()) {
            sampleAt(model, s.time);
        }
        if (pose) {
            model.applyPose(*pose);
        }
        const glm::mat4 move = glm::translate(glm::mat4(1.0f), s.offset);
        std::vector<glm::mat4> joints = model.jointMatList;
        std::vector<glm::mat4> bones = model.boneMatList;
        for (glm::mat4& m : joints) {
            m = move * m;
            out.box.add(glm::vec3(m[3]));
        }
        for (glm::mat4& m : bones) {
            m = move * m;
        }
        out.joints.push_back(std::move(joints));
        out.bones.push_back(std::move(bones));
        out.colours.push_back(s.colour);
    }
    return out;
}

Fit strobeFit(const SkeletalModel& model, UpAxis up, const Bounds& clip, const PosedStrobe& posed) {
    const Bounds& drawn = posed.box;
    if (model.format() == SkeletalModel::Format::kSkel || model.empty() || drawn.empty() ||
        posed.joints.size() == 1) {
        return fitFor(model, up, clip);  // One figure: the model is at its pose.
    }
    const glm::vec3 first = skel::clipBounds(model, 0).size();
    const glm::vec3 all = drawn.size();
    const int vertical = up == UpAxis::kZ ? 2 : 1;
    glm::vec3 centre = drawn.center();
    centre[vertical] = clip.center()[vertical];
    const float size = std::max({first.x, first.y, first.z, all.x, all.y, all.z});
    return fitToAssignmentFigure(size, centre, up);
}

}  // namespace skel::render
