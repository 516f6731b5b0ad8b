// App: the view's geometry - its fit, pivot and pixels, picking, framing a
// newly opened model - and drawing it (see App.h).
#include <imgui.h>

#include "app/App.h"
#include "app/Screenshot.h"
#include "app/Terminal.h"
#include "render/SceneFrame.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel::app {

namespace {

// The root in model units.
glm::vec3 rootOf(const SkeletalModel& m) {
    return m.empty() ? glm::vec3(0.0f) : glm::vec3(m.jointMatList[m.rootIndex()][3]);
}

// The view's labels, as skeleton-cli render --labels draws them: the
// figure's joints, placed so that none covers another, at `scale`
// framebuffer pixels a window pixel. Every kind of label goes into the one
// list, so all of them are placed together.
}  // namespace

render::UpAxis App::up() const {
    return m_options.zUp ? render::UpAxis::kZ : render::UpAxis::kY;
}

// The fit the selected figure is drawn with now, for its model's own
// matrices: the view's (baseFit), and with several characters its place in
// the scene after it (Cast::placementMatrix).
render::Fit App::fit() const {
    render::Fit f = baseFit();
    if (m_cast.several()) {
        f.matrix = f.matrix * m_cast.placementMatrix(m_cast.selected());
        f.scale *= m_cast.character(m_cast.selected()).scale;
    }
    return f;
}

// The fit of the view: the framing's, or one that follows the figure (with
// several, the whole scene: render::sceneFit) as it moves.
render::Fit App::baseFit() const {
    if (m_pictureFit) {
        return *m_pictureFit;  // The onion skin's, as drawn.
    }
    if (holdsFit()) {
        return m_heldFit->fit;  // After an IK drag: the figure does not slide.
    }
    if (m_cast.several()) {
        return m_options.follow ? render::sceneFit(m_cast.scene(), up()) : m_sceneFit;
    }
    return m_options.follow ? followFigure(m_framing, session().model()) : m_framing.fit;
}

// What the view turns about: the root after the fit.
glm::vec3 App::pivot() const {
    if (m_pictureFit) {
        return m_picturePivot;
    }
    if (m_cast.several()) {
        return render::sceneFrame(m_cast.scene(), m_controls.view(), 1, 1, baseFit()).pivot;
    }
    return glm::vec3(fit().matrix * glm::vec4(rootOf(session().model()), 1.0f));
}

PixelRect App::viewPixels() const {
    return toFramebuffer(m_layout.view, m_windowSize, m_framebufferScale);
}

PickInput App::pickInput() const {
    const SkeletalModel& m = session().model();
    const PixelRect view = viewPixels();
    PickInput in;
    in.joints = m.jointMatList.data();
    in.jointCount = m.jointMatList.size();
    in.view = m_controls.view();
    in.fit = fit();
    in.pivot = pivot();
    in.framebufferSize = glm::vec2(view.width, view.height);
    const std::vector<std::uint8_t>& skip = m_cast.unpickable(m_cast.selected());
    in.skip = skip.size() == m.jointCount() ? skip.data() : nullptr;
    return in;
}

// Whether the mouse belongs to the panel (or a window over the view). Dear
// ImGui's WantCaptureMouse is only updated when a frame is built, and frames
// are built on events, so it can be a motion behind: the view's rectangle is
// checked as well.
// Outside the view (the panel's column), on a window drawn over it, or while
// a widget is held or a popup (the recent files) is open: decided by the
// last pass's layout, not by Dear ImGui's hover state, which is as old as
// that pass (a press right after a quick move from the panel to a joint
// would go to the panel).
bool App::overUi(glm::vec2 cursor) const {
    return !m_layout.view.contains(cursor) || m_panel.windowAt(cursor) ||
           ImGui::IsAnyItemActive() || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
}

// A window position in the view's framebuffer pixels.
glm::vec2 App::inView(glm::vec2 cursor) const {
    return (cursor - m_layout.view.origin) * m_framebufferScale;
}

// The selected character's joint under a window position, -1 for none
// (with several, also when another character's joint is in front).
int App::jointUnder(glm::vec2 cursor) const {
    if (m_cast.several()) {
        const Cast::Hit hit = m_cast.pick(scenePickInput(), inView(cursor));
        return hit.character == static_cast<int>(m_cast.selected()) ? hit.joint : -1;
    }
    return pickJoint(pickInput(), inView(cursor));
}

void App::updateControlsWindow() {
    render::ViewState unzoomed;
    const PixelRect view = viewPixels();
    m_controls.setWindow(m_layout.view.size,
                         render::pixelsPerUnitAtPivot(unzoomed, pivot(), view.height),
                         m_framebufferScale);
}

bool App::holdsFit() const {
    return m_heldFit && m_options.follow && m_heldFit->frame == session().editFrame() &&
           m_heldFit->loads == m_cast.loads() && !session().player().playing();
}

void App::reframe(FitTo what) {
    m_heldFit.reset();
    m_framing = frameModel(session().model(), up(), what);
    m_sceneFit = render::sceneFit(m_cast.scene(), up());
    m_controls.reset();
    m_frames.touch();
}

// 'f': the figure, or its whole path.
void App::frameFigure() {
    reframe(m_options.fitPath ? FitTo::kPath : FitTo::kFigure);
}

// A newly opened model is framed, and gets the ground and the follow camera
// when it moves.
void App::adoptOpenModel() {
    if (m_cast.loads() == m_framedLoad) {
        return;
    }
    m_framedLoad = m_cast.loads();
    m_options.ground = false;
    m_options.follow = false;
    for (std::size_t i = 0; i < m_cast.size(); ++i) {
        const SkeletalModel& m = m_cast.session(i).model();
        const bool bvh = m.format() == SkeletalModel::Format::kBvh;
        m_options.ground = m_options.ground || bvh;
        m_options.follow = m_options.follow || (bvh && hasRootMotion(m, up()));
    }
    m_hovered = -1;
    if (m_prompt.active()) {
        m_prompt.cancel();  // It asked about the joints of another model.
        say("\nAnother skeleton was opened: the 'c' prompt is cancelled.\n");
    }
    reframe(FitTo::kOnLoad);
}

// The guide lines the panel's toggles ask for, in model units (the fit
// draws them with the figure).
render::LineList App::guideLines(bool ground) const {
    render::LineList lines;
    const SkeletalModel& m = session().model();
    const float unit = 1.0f / m_framing.fit.scale;
    if (m_options.ground && ground && !m.empty()) {
        render::appendGround(lines, groundOf(m_framing), rootOf(m));
    }
    if (m_options.worldAxes) {
        render::appendAxes(lines, 0.25f * unit);
    }
    if (m_options.localAxes) {
        render::appendJointAxes(lines, m.jointMatList.data(), m.jointMatList.size(), 0.05f * unit);
    }
    return lines;
}

// The 3-D view into the render target; with `screenshot`, saved as the
// view alone (what skeleton-cli render draws).
void App::drawView(const PixelRect& view, bool screenshot) {
    if (m_cast.several()) {
        drawScene(view, screenshot);
        return;
    }
    const SkeletalModel& m = session().model();
    const render::LineList lines = guideLines();
    render::Frame frame;
    render::Figure figure;
    figure.joints = m.jointMatList.data();
    figure.jointCount = m.jointMatList.size();
    figure.bones = m.boneMatList.data();
    figure.boneCount = m.boneMatList.size();
    figure.highlightJoint = session().selected();
    frame.figures.push_back(figure);
    frame.view = m_controls.view();
    frame.fit = fit();
    frame.pivot = pivot();
    frame.width = view.width;
    frame.height = view.height;
    frame.lines = lines.data();
    frame.lineCount = lines.size();
    render::Picture picture;
    if (drawsPicture()) {
        composeView(picture, view);
        picture.frame.figures.back().highlightJoint = session().selected();
        frame = picture.frame;
    } else {
        m_pictureFit.reset();
    }
    std::vector<render::Label> labels;
    if (m_options.labels) {
        render::appendJointLabels(m, frame.figures.back(), frame, labels);
    }
    drawFrame(frame, labels, screenshot);
}

void App::drawFrame(render::Frame frame, const std::vector<render::Label>& labels,
                    bool screenshot) {
    render::Style style;
    style.showJoints = m_options.joints;
    style.showBones = m_options.bones;
    const std::vector<render::GlyphQuad> glyphs = render::labelGlyphs(labels, m_framebufferScale);
    // A screenshot without the labels is taken before they are drawn.
    const bool bare = screenshot && !m_options.labelsInScreenshots;
    if (!bare) {
        frame.glyphs = glyphs.data();
        frame.glyphCount = glyphs.size();
    }
    m_target.bind();
    m_renderer.draw(frame, style);
    if (screenshot) {
        writeScreenshot(m_screenshotDir, ++m_screenshots,
                        Image{m_target.width(), m_target.height(), m_target.readPixels()});
    }
    if (bare && !glyphs.empty()) {
        frame.glyphs = glyphs.data();
        frame.glyphCount = glyphs.size();
        m_renderer.draw(frame, style);
    }
}

}  // namespace skel::app
