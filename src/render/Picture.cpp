#include "render/Picture.h"

#include <algorithm>
#include <cmath>

#include "skeleton/model/SkeletalModel.h"

namespace skel::render {

bool groundByDefault(const SkeletalModel& model) {
    return model.format() == SkeletalModel::Format::kBvh;
}

MotionSamples sampleMotion(SkeletalModel& model, const PictureOptions& options) {
    MotionSamples m;
    if ((options.trails.empty() && !options.footprints) || model.clip().empty()) {
        return m;
    }
    m.positions = samplePositions(model);
    if (options.footprints) {
        StatsOptions stats;
        stats.up = options.up == UpAxis::kZ ? 2 : 1;
        m.stats = computeStats(model, m.positions, stats);
    }
    return m;
}

namespace {

glm::vec3 rootOf(const SkeletalModel& model) {
    return model.empty() ? glm::vec3(0.0f) : glm::vec3(model.jointMatList[model.rootIndex()][3]);
}

// The figures, fit and pivot of the frame; returns where the ground goes
// under and the box of what is drawn.
void placeFigures(SkeletalModel& model, const PictureOptions& options, const Bounds& clip,
                  const Pose* pose, Picture& out, glm::vec3& groundCentre, Bounds& drawn) {
    Frame& frame = out.frame;
    if (options.strobe.empty()) {
        Figure figure;
        figure.joints = model.jointMatList.data();
        figure.jointCount = model.jointMatList.size();
        figure.bones = model.boneMatList.data();
        figure.boneCount = model.boneMatList.size();
        frame.figures.push_back(figure);
        frame.fit = fitFor(model, options.up, clip);
        groundCentre = rootOf(model);
        frame.pivot = glm::vec3(frame.fit.matrix * glm::vec4(groundCentre, 1.0f));
        drawn = currentBounds(model);
        return;
    }
    out.strobe = poseStrobe(model, options.strobe, pose);
    frame.figures = out.strobe.figures();
    if (frame.figures.size() > 1) {
        frame.frontFrom = frame.figures.size() - 1;  // The newest in front.
    }
    frame.fit = strobeFit(model, options.up, clip, out.strobe);
    // Each figure as thick for its size as one figure alone (Frame::fit's
    // scale sets the thickness), however far the strobe's fit zooms out.
    frame.fit.scale = fitFor(model, options.up, clip).scale;
    groundCentre = rootOf(model) + options.strobe.back().offset;
    drawn = out.strobe.box;
    const glm::vec3 middle = frame.figures.size() == 1 ? groundCentre : drawn.center();
    frame.pivot = glm::vec3(frame.fit.matrix * glm::vec4(middle, 1.0f));
}

}  // namespace

void composePicture(SkeletalModel& model, const PictureOptions& options,
                    const MotionSamples* motion, const Bounds& clip, const ViewState& view,
                    int width, int height, double now, Picture& out, const Pose* pose) {
    out.lines.clear();
    out.frame = Frame{};
    glm::vec3 groundCentre(0.0f);
    Bounds drawn;
    placeFigures(model, options, clip, pose, out, groundCentre, drawn);
    const int up = options.up == UpAxis::kZ ? 2 : 1;
    const Ground ground = groundUnder(clip, drawn, out.frame.fit.scale, up);
    if (options.ground && !model.empty()) {
        appendGround(out.lines, ground, groundCentre);
    }
    const double frameTime = model.clip().frameTime;
    const int current = model.clip().empty()
                            ? 0
                            : std::clamp(static_cast<int>(std::lround(now / frameTime)), 0,
                                         model.clip().frameCount - 1);
    if (motion && !options.trails.empty()) {
        for (std::size_t k = 0; k < options.trails.size(); ++k) {
            appendTrail(out.lines, motion->positions, options.trails[k], current,
                        options.trailWindow, trailColour(static_cast<int>(k)), options.background);
        }
    }
    if (motion && options.footprints) {
        appendFootprints(out.lines, motion->positions, motion->stats, ground, current,
                         options.background);
    }
    Frame& frame = out.frame;
    frame.view = view;
    frame.width = width;
    frame.height = height;
    frame.lines = out.lines.data();
    frame.lineCount = out.lines.size();
    out.glyphs.clear();
    if (options.labels && !frame.figures.empty()) {
        std::vector<Label> labels;
        appendJointLabels(model, frame.figures.back(), frame, labels);
        out.glyphs = labelGlyphs(labels);
    }
    frame.glyphs = out.glyphs.data();
    frame.glyphCount = out.glyphs.size();
}

}  // namespace skel::render
