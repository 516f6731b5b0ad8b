// App: the pictures of a motion in the view - the onion skin, trails and
// footprints (MotionPictures.h) - composed as skeleton-cli render composes
// them (render::composePicture).
#include "app/App.h"

namespace skel::app {

bool App::drawsPicture() const {
    const MotionPictures& p = m_options.pictures;
    return m_cast.clock().hasClip() &&
           (p.onionSkin || p.footprints || p.trail != MotionPictures::Trail::kOff);
}

namespace {

// The trail's joints: the selected one, or every End Site.
std::vector<int> trailJoints(const SkeletalModel& m, MotionPictures::Trail trail, int selected) {
    std::vector<int> joints;
    if (trail == MotionPictures::Trail::kSelected && selected >= 0) {
        joints.push_back(selected);
    }
    for (std::size_t j = 0; trail == MotionPictures::Trail::kEndSites && j < m.jointCount(); ++j) {
        if (m.joint(j).endSite) {
            joints.push_back(static_cast<int>(j));
        }
    }
    return joints;
}

// The onion skin's moments around the frame `player` is on (none when it
// is off), the current one in the skeleton's colour.
std::vector<render::StrobeFigure> onionSkin(const MotionPictures& p, const Player& player,
                                            const glm::vec3& background) {
    if (!p.onionSkin) {
        return {};
    }
    return render::planOnionSkin(player.frame(), player.frames(), p.ghostsBefore, p.ghostsAfter,
                                 p.ghostStep, player.frameTime(), p.fade, render::kSkeletonColour,
                                 background);
}

}  // namespace

// The onion skin is framed as render --strobe frames it (every ghost in
// view, the ground under the current frame); trails and footprints alone
// keep the window's framing and guide lines.
void App::composeView(render::Picture& picture, const PixelRect& view) {
    const MotionPictures& p = m_options.pictures;
    const Player& player = session().player();
    render::PictureOptions options;
    options.up = up();
    options.ground = p.onionSkin && m_options.ground;
    options.trails = trailJoints(session().model(), p.trail, session().selected());
    options.trailWindow = p.trailSeconds;
    options.footprints = p.footprints;
    options.strobe = onionSkin(p, player, options.background);
    // Sampled again after the clip changed, once a drag or slider is let go.
    const bool wantsSamples = !options.trails.empty() || options.footprints;
    const bool stale = (m_motionClip != session().clipVersion() && !session().editing()) ||
                       m_motionLoad != m_cast.loads();
    if (wantsSamples && (stale || (options.footprints && !m_motionFootprints))) {
        session().sampleOther(
            [&](SkeletalModel& m) { m_motion = render::sampleMotion(m, options); });
        m_motionClip = session().clipVersion();
        m_motionLoad = m_cast.loads();
        m_motionFootprints = options.footprints;
    }
    const Bounds clip = clipBounds(session().model());
    const double now = player.frame() * player.frameTime();
    session().sampleOther([&](SkeletalModel& m) {
        render::composePicture(m, options, &m_motion, clip, m_controls.view(), view.width,
                               view.height, now, picture);
    });
    // The window's own guide lines: the axes, and the ground unless the
    // onion skin's picture drew it.
    const render::LineList extra = guideLines(!p.onionSkin);
    if (p.onionSkin) {
        m_pictureFit = picture.frame.fit;
        m_picturePivot = picture.frame.pivot;
    } else {
        m_pictureFit.reset();
        picture.frame.fit = fit();
        picture.frame.pivot = pivot();
    }
    picture.lines.insert(picture.lines.begin(), extra.begin(), extra.end());
    picture.frame.lines = picture.lines.data();
    picture.frame.lineCount = picture.lines.size();
}

// With several characters: the scene's picture, as skeleton-cli render
// draws one of the same files (render::composeScenePicture, each
// character's clip as edited: Cast::pictureScene). The onion skin's
// moments are the scene clock's frames; the trail of the selected joint is
// the selected character's, End Sites' trails every character's.
void App::composeScene(render::ScenePicture& picture, const PixelRect& view) {
    const MotionPictures& p = m_options.pictures;
    const Player& clock = m_cast.clock();
    render::ScenePictureOptions options;
    options.up = up();
    options.ground = m_options.ground;
    for (std::size_t i = 0; i < m_cast.size(); ++i) {
        const int selected = i == m_cast.selected() ? session().selected() : -1;
        options.trails.push_back(trailJoints(m_cast.session(i).model(), p.trail, selected));
    }
    options.trailWindow = p.trailSeconds;
    options.footprints = p.footprints;
    options.strobe = onionSkin(p, clock, options.background);
    skel::Scene& scene = m_cast.pictureScene();
    // Sampled again when a clip, placement or scale changed, once no edit
    // is under way.
    std::vector<double> key{double(m_cast.loads()), double(options.footprints)};
    bool editing = false;
    for (std::size_t i = 0; i < m_cast.size(); ++i) {
        const skel::Character& c = scene[i];
        key.insert(key.end(), {double(m_cast.session(i).clipVersion()), c.placement.x,
                               c.placement.y, c.placement.z, c.scale});
        editing = editing || m_cast.session(i).editing();
    }
    const bool wantsSamples = p.trail != MotionPictures::Trail::kOff || options.footprints;
    if (wantsSamples && key != m_sceneMotionKey && (!editing || m_sceneMotion.empty())) {
        m_sceneMotion = render::sampleSceneMotion(scene, options);
        m_sceneMotionKey = key;
    }
    render::composeScenePicture(scene, options, wantsSamples ? &m_sceneMotion : nullptr,
                                m_controls.view(), view.width, view.height,
                                clock.frame() * clock.frameTime(), picture);
    // The figures as the sessions show them (a picture without a strobe
    // points into the scene), for the names, picking and the next pass.
    m_cast.showSessions();
    if (p.onionSkin) {
        m_pictureFit = picture.frame.fit;
        m_picturePivot = picture.frame.pivot;
    }
}

}  // namespace skel::app
