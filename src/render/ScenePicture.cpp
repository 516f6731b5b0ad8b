#include "render/ScenePicture.h"

#include <algorithm>
#include <cmath>

namespace skel::render {

std::vector<MotionSamples> sampleSceneMotion(Scene& scene, const ScenePictureOptions& options) {
    std::vector<MotionSamples> out(scene.size());
    for (std::size_t i = 0; i < scene.size(); ++i) {
        PictureOptions one;
        one.up = options.up;
        one.footprints = options.footprints;
        if (i < options.trails.size()) {
            one.trails = options.trails[i];
        }
        Character& c = scene[i];
        out[i] = sampleMotion(c.model, one);
        // Into scene units, as Scene::update moves the joints.
        for (glm::vec3& p : out[i].positions.world) {
            p = p * c.scale + c.placement;
        }
        out[i].stats.size *= c.scale;
    }
    return out;
}

PosedStrobe poseSceneStrobe(Scene& scene, const std::vector<StrobeFigure>& plan,
                            const glm::vec3& background) {
    PosedStrobe out;
    for (const StrobeFigure& s : plan) {
        scene.setTime(s.time);
        for (std::size_t i = 0; i < scene.size(); ++i) {
            if (!scene.drawn(i)) {
                continue;
            }
            std::vector<glm::mat4> joints = scene[i].joints;
            std::vector<glm::mat4> bones = scene[i].bones;
            for (glm::mat4& m : joints) {
                m[3] += glm::vec4(s.offset, 0.0f);
                out.box.add(glm::vec3(m[3]));
            }
            for (glm::mat4& m : bones) {
                m[3] += glm::vec4(s.offset, 0.0f);
            }
            out.joints.push_back(std::move(joints));
            out.bones.push_back(std::move(bones));
            out.colours.push_back(fadeTowards(scene[i].colour, background, s.fade));
        }
    }
    return out;
}

namespace {

// The union of `box` (one of Scene's boxes) over the drawn characters.
Bounds drawnUnion(const Scene& scene, Bounds (Scene::*box)(std::size_t) const) {
    Bounds all;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        const Bounds b = scene.drawn(i) ? (scene.*box)(i) : Bounds{};
        if (!b.empty()) {
            all.add(b.min);
            all.add(b.max);
        }
    }
    return all;
}

// The ground under `drawn`, laid as appendSceneGround lays it under the
// scene as it stands: footprints and a strobe's ground lie on it.
Ground groundOf(const Scene& scene, const Bounds& drawn, float fitScale, UpAxis up) {
    const Bounds clip = drawnUnion(scene, &Scene::clipBox);
    return groundUnder(clip.empty() ? drawn : clip, drawn, fitScale, up == UpAxis::kZ ? 2 : 1);
}

// The fit of a scene's strobe: strobeFit's rule with the drawn characters'
// first frames and clips.
Fit sceneStrobeFit(const Scene& scene, UpAxis up, const Bounds& drawn) {
    const Bounds first = drawnUnion(scene, &Scene::firstFrameBox);
    if (first.empty() || drawn.empty()) {
        return sceneFit(scene, up);
    }
    const glm::vec3 a = first.size();
    const glm::vec3 b = drawn.size();
    const int vertical = up == UpAxis::kZ ? 2 : 1;
    glm::vec3 centre = drawn.center();
    centre[vertical] = drawnUnion(scene, &Scene::clipBox).center()[vertical];
    return fitToAssignmentFigure(std::max({a.x, a.y, a.z, b.x, b.y, b.z}), centre, up);
}

// The frame of the strobe in out.strobe, its ground under all of it.
void placeSceneStrobe(const Scene& scene, const ScenePictureOptions& options, const ViewState& view,
                      int width, int height, ScenePicture& out) {
    const Fit fit = sceneStrobeFit(scene, options.up, out.strobe.box);
    // sceneFrame gives the thickness a lone figure of this size would have.
    out.frame = sceneFrame(scene, view, width, height, fit);
    out.frame.figures = out.strobe.figures();
    std::size_t drawn = 0;  // The newest moment's figures, one a drawn character, in front.
    for (std::size_t i = 0; i < scene.size(); ++i) {
        drawn += scene.drawn(i) ? 1 : 0;
    }
    if (out.frame.figures.size() > drawn) {
        out.frame.frontFrom = out.frame.figures.size() - drawn;
    }
    out.frame.pivot = glm::vec3(fit.matrix * glm::vec4(out.strobe.box.center(), 1.0f));
    if (options.ground) {
        appendGround(out.lines, groundOf(scene, out.strobe.box, out.frame.fit.scale, options.up),
                     out.strobe.box.center());
    }
}

// Character c's frame of its clip at scene time `now`.
int frameAt(const Character& c, double now) {
    const Clip& clip = c.model.clip();
    if (clip.empty()) {
        return 0;
    }
    const double local = Scene::localTime(c, now);
    return std::clamp(static_cast<int>(std::lround(local / clip.frameTime)), 0,
                      clip.frameCount - 1);
}

}  // namespace

void composeScenePicture(Scene& scene, const ScenePictureOptions& options,
                         const std::vector<MotionSamples>* motion, const ViewState& view, int width,
                         int height, double now, ScenePicture& out) {
    out.lines.clear();
    out.strobe = PosedStrobe{};
    Bounds drawn;
    if (!options.strobe.empty()) {
        now = options.strobe.back().time;
        out.strobe = poseSceneStrobe(scene, options.strobe, options.background);
        placeSceneStrobe(scene, options, view, width, height, out);
        drawn = out.strobe.box;
    } else {
        scene.setTime(now);
        out.frame = sceneFrame(scene, view, width, height, sceneFit(scene, options.up));
        if (options.ground) {
            appendSceneGround(scene, out.frame, options.up, out.lines);
        }
        drawn = drawnUnion(scene, &Scene::currentBox);
    }
    if (motion && !drawn.empty()) {
        const Ground ground = groundOf(scene, drawn, out.frame.fit.scale, options.up);
        int k = 0;  // Trail colours run on across the characters.
        for (std::size_t i = 0; i < scene.size() && i < motion->size(); ++i) {
            if (!scene.drawn(i)) {
                continue;
            }
            const int current = frameAt(scene[i], now);
            const MotionSamples& m = (*motion)[i];
            if (i < options.trails.size()) {
                for (const int joint : options.trails[i]) {
                    appendTrail(out.lines, m.positions, joint, current, options.trailWindow,
                                trailColour(k++), options.background);
                }
            }
            if (options.footprints) {
                appendFootprints(out.lines, m.positions, m.stats, ground, current,
                                 options.background);
            }
        }
    }
    out.frame.lines = out.lines.data();
    out.frame.lineCount = out.lines.size();
}

}  // namespace skel::render
