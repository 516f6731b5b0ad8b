// ScenePicture: what `skeleton-cli render A.bvh B.bvh ...` draws for a
// scene of characters (skeleton/scene/Scene.h) besides the bare figures -
// a strobe, trails, footprints, the ground - as one render::Frame, with no
// GL in it: the scene's counterpart of Picture.h, built from the same
// pieces (Strobe.h, Trails.h, SceneFrame.h).
//
// A scene's strobe draws every drawn character at each moment of one plan
// (planStrobe, in scene seconds): at moment k, character i is its pose at
// Scene::localTime of that moment, in scene units (scaled and placed as the
// scene places it), moved by the moment's offset, in its own colour blended
// towards the background by the moment's fade. So character i's figures
// are exactly its one-file strobe's (poseStrobe at the same local times),
// scaled and placed. Trails and footprints are each character's, in scene
// units, at the moment's local time of its clip.
#pragma once

#include <vector>

#include "render/Picture.h"
#include "render/SceneFrame.h"
#include "render/Strobe.h"
#include "skeleton/scene/Scene.h"

namespace skel::render {

struct ScenePictureOptions {
    UpAxis up = UpAxis::kY;
    bool ground = true;
    // In scene seconds; the entries' colours are unused (each character's
    // own, faded by the entry's fade). Empty: the scene as it stands.
    std::vector<StrobeFigure> strobe;
    std::vector<std::vector<int>> trails;  // Per character, the joints whose paths are drawn.
    double trailWindow = 0.0;              // Seconds before and after the moment; 0: whole clips.
    bool footprints = false;
    glm::vec3 background = Style{}.background;
};

// Every character's MotionSamples for `options` (sampleMotion), their
// positions and sizes in scene units: sample after the scene is arranged.
// Leaves each model on its clip's last frame.
std::vector<MotionSamples> sampleSceneMotion(Scene& scene, const ScenePictureOptions& options);

// The strobe of `plan`: for each entry in order, each drawn character as
// the top of this file says. The scene is left at the last entry's time.
PosedStrobe poseSceneStrobe(Scene& scene, const std::vector<StrobeFigure>& plan,
                            const glm::vec3& background);

// The frame and what it points to. Not copied: the frame points into it.
struct ScenePicture {
    ScenePicture() = default;
    ScenePicture(const ScenePicture&) = delete;
    ScenePicture& operator=(const ScenePicture&) = delete;

    PosedStrobe strobe;
    LineList lines;
    Frame frame;
};

// The picture of the scene at scene time `now` (a strobe: its last
// entry's, whatever `now` is), seen through `view` at width x height. Without a strobe the
// figures, fit and ground are sceneFrame's, sceneFit's and
// appendSceneGround's; a strobe is fitted as strobeFit fits one figure's
// (sized by the larger of the drawn characters' first frames and the box of
// everything drawn, centred on that box), its figures as thick as the
// scene's, the ground under all of it. `motion` is sampleSceneMotion's (may
// be null when no trails or footprints are asked for). The picture points
// into the scene when there is no strobe.
void composeScenePicture(Scene& scene, const ScenePictureOptions& options,
                         const std::vector<MotionSamples>* motion, const ViewState& view, int width,
                         int height, double now, ScenePicture& out);

}  // namespace skel::render
