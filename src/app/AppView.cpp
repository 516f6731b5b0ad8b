// App: the view's geometry - its fit, pivot and pixels, picking, framing a
// newly opened model - and drawing it (see App.h).
#include <imgui.h>

#include "app/App.h"
#include "app/Screenshot.h"
#include "app/Terminal.h"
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
std::vector<render::GlyphQuad> viewGlyphs(const SkeletalModel& m, const render::Figure& figure,
                                          const render::Frame& frame, float scale) {
    std::vector<render::Label> labels;
    render::appendJointLabels(m, figure, frame, labels);
    return render::labelGlyphs(labels, scale);
}

}  // namespace

render::UpAxis App::up() const {
    return m_options.zUp ? render::UpAxis::kZ : render::UpAxis::kY;
}

// The fit the figure is drawn with now: the framing's, or one that follows
// the figure as it moves.
render::Fit App::fit() const {
    if (m_pictureFit) {
        return *m_pictureFit;  // The onion skin's, as drawn.
    }
    if (holdsFit()) {
        return m_heldFit->fit;  // After an IK drag: the figure does not slide.
    }
    return m_options.follow ? followFigure(m_framing, m_session.model()) : m_framing.fit;
}

// What the view turns about: the root after the fit.
glm::vec3 App::pivot() const {
    if (m_pictureFit) {
        return m_picturePivot;
    }
    return glm::vec3(fit().matrix * glm::vec4(rootOf(m_session.model()), 1.0f));
}

PixelRect App::viewPixels() const {
    return toFramebuffer(m_layout.view, m_windowSize, m_framebufferScale);
}

PickInput App::pickInput() const {
    const SkeletalModel& m = m_session.model();
    const PixelRect view = viewPixels();
    PickInput in;
    in.joints = m.jointMatList.data();
    in.jointCount = m.jointMatList.size();
    in.view = m_controls.view();
    in.fit = fit();
    in.pivot = pivot();
    in.framebufferSize = glm::vec2(view.width, view.height);
    in.skip = m_endSites.size() == m.jointCount() ? m_endSites.data() : nullptr;
    return in;
}

// Whether the mouse belongs to the panel (or a window over the view). Dear
// ImGui's WantCaptureMouse is only updated when a frame is built, and frames
// are built on events, so it can be a motion behind: the view's rectangle is
// checked as well.
bool App::overUi(glm::vec2 cursor) const {
    return ImGui::GetIO().WantCaptureMouse || !m_layout.view.contains(cursor);
}

// A window position in the view's framebuffer pixels.
glm::vec2 App::inView(glm::vec2 cursor) const {
    return (cursor - m_layout.view.origin) * m_framebufferScale;
}

// The joint under a window position, -1 for none.
int App::jointUnder(glm::vec2 cursor) const {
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
    return m_heldFit && m_options.follow && m_heldFit->frame == m_session.editFrame() &&
           m_heldFit->loads == m_session.loads() && !m_session.player().playing();
}

void App::reframe(FitTo what) {
    m_heldFit.reset();
    m_framing = frameModel(m_session.model(), up(), what);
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
    if (m_session.loads() == m_framedLoad) {
        return;
    }
    m_framedLoad = m_session.loads();
    const SkeletalModel& m = m_session.model();
    const bool bvh = m.format() == SkeletalModel::Format::kBvh;
    m_options.ground = bvh;
    m_options.follow = bvh && hasRootMotion(m, up());
    m_endSites.assign(m.jointCount(), 0);
    for (std::size_t j = 0; j < m.jointCount(); ++j) {
        m_endSites[j] = !m.joint(j).channels.hasRotation();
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
    const SkeletalModel& m = m_session.model();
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
    const SkeletalModel& m = m_session.model();
    const render::LineList lines = guideLines();
    render::Frame frame;
    render::Figure figure;
    figure.joints = m.jointMatList.data();
    figure.jointCount = m.jointMatList.size();
    figure.bones = m.boneMatList.data();
    figure.boneCount = m.boneMatList.size();
    figure.highlightJoint = m_session.selected();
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
        picture.frame.figures.back().highlightJoint = m_session.selected();
        frame = picture.frame;
    } else {
        m_pictureFit.reset();
    }
    render::Style style;
    style.showJoints = m_options.joints;
    style.showBones = m_options.bones;
    const std::vector<render::GlyphQuad> glyphs =
        m_options.labels ? viewGlyphs(m, figure, frame, m_framebufferScale)
                         : std::vector<render::GlyphQuad>{};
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
