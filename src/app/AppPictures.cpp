// App: the pictures of a motion in the view - the onion skin, trails and
// footprints (MotionPictures.h) - composed as skeleton-cli render composes
// them (render::composePicture).
#include "app/App.h"

namespace skel::app {

bool App::drawsPicture() const {
    const MotionPictures& p = m_options.pictures;
    return session().player().hasClip() &&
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
    if (p.onionSkin) {
        options.strobe = render::planOnionSkin(player.frame(), player.frames(), p.ghostsBefore,
                                               p.ghostsAfter, p.ghostStep, player.frameTime(),
                                               p.fade, render::kSkeletonColour, options.background);
    }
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

}  // namespace skel::app
