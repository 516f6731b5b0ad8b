// App: its making, the loop's steps and the frame (see App.h). The view's
// geometry is in AppView.cpp, what input does in AppInput.cpp.
#include "app/App.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "app/Screenshot.h"
#include "app/Terminal.h"
#include "render/Gl.h"
#include "skeleton/formats/Diagnostic.h"

namespace skel::app {

std::string windowTitle(const SkeletalModel& model) {
    return "Hierarchical Skeleton - " + model.sourceName();
}

App::App(Session session, const AppSettings& settings, std::function<void()> wake)
    : m_cast(std::move(session)),
      m_panel(settings.traceUi),
      m_terminal(std::move(wake)),
      m_screenshotDir(settings.screenshotDir),
      m_toldMessage(m_cast.selectedSession().message()),
      m_title(windowTitle(m_cast.selectedSession().model())) {
    m_options.zUp = settings.zUp;
    m_panel.setCharactersSection([this](const Panel::Trace& trace) { castSection(trace); });
}

App::~App() = default;

std::unique_ptr<App> App::create(Session session, const AppSettings& settings,
                                 std::function<void()> wake, std::string* error) {
    std::unique_ptr<App> app(new App(std::move(session), settings, std::move(wake)));
    if (!app->m_renderer.init(error)) {
        return nullptr;
    }
    return app;
}

double App::sleepSeconds(double now) const {
    if (m_recorder.progress().active) {
        return 0.0;  // A frame each pass until it ends.
    }
    return m_frames.sleepSeconds(now, m_cast.clock().playing());
}

void App::update(double now) {
    const bool playing = m_cast.clock().playing();
    // Time runs from the moment play was pressed.
    m_cast.tick(m_wasPlaying && playing ? now - m_lastTick : 0.0);
    m_now = m_lastTick = now;
    m_wasPlaying = playing;
    applyTerminalInput();
}

bool App::frameDue() const {
    return m_recorder.progress().active || m_frames.due(m_cast.clock().playing());
}

void App::resize(glm::vec2 window, glm::ivec2 framebuffer) {
    m_windowSize = window;
    m_framebuffer = framebuffer;
    m_framebufferScale = window.x > 0.0f ? static_cast<float>(framebuffer.x) / window.x : 1.0f;
    m_layout = layoutWindow(m_windowSize, m_options.panel, Panel::kWidth);
}

bool App::beginFrame(double now) {
    m_frames.begin(m_now);
    m_frameStarted = now;
    if (m_framebuffer.x <= 0 || m_framebuffer.y <= 0) {
        return false;  // Minimised.
    }
    adoptOpenModel();
    m_versionAtPass = session().version();
    m_loadsAtPass = m_cast.loads();
    m_askedAtPass = m_ask.asked();
    m_askingAtPass = m_ask.pending();
    return true;
}

void App::buildUi() {
    PanelActions actions;
    m_panel.clearWindows();
    if (m_options.panel) {
        const std::string waiting = m_prompt.active() ? m_prompt.status() : "";
        m_panel.setClock(m_cast.several() ? &m_cast.clock() : nullptr);
        m_panel.setCharacterName(m_cast.several() ? m_cast.character(m_cast.selected()).name : "");
        actions = m_panel.build(session(), m_options, m_layout.panel, waiting, m_ask);
    }
    applyCastRequest();
    if (!actions.add.empty()) {
        addCharacter(actions.add);
    }
    adoptOpenModel();  // The panel may have opened another model.
    const bool busy = m_input.gesture() != Gesture::kNone;
    m_panel.drawOverlay(session(), pickInput(), m_layout.view, m_framebufferScale,
                        busy || overUi(m_input.cursor()) ? -1 : m_hovered, m_options, m_ik.chain);
    const std::string answered = m_panel.question(m_ask, session(), m_layout.view);
    adoptOpenModel();  // Its answer may have opened another model.
    if (!answered.empty()) {
        // Both are said: the saves, then what followed (if it said anything).
        const bool followed = !session().messageIsError() && !session().message().empty() &&
                              answered.find(session().message()) == std::string::npos;
        session().note(followed ? answered + "\n" + session().message() : answered);
    }
    // What a press over the panel landed on, now that a pass has seen it.
    m_keyFocus.passBuilt(ImGui::IsMouseClicked(ImGuiMouseButton_Left), ImGui::IsAnyItemActive());
    if (actions.refit) {
        reframe(FitTo::kOnLoad);
    }
    if (actions.preset >= 0) {
        m_controls.showPreset(static_cast<render::ViewPreset>(actions.preset));
    }
    m_controls.setOrthographic(m_options.orthographic);
    if (actions.frame) {
        frameFigure();
    }
    updateRecording(actions.record);
    // A button's effect shows in the widgets above it only in the next pass
    // (a question asked or answered in it too).
    m_frames.passBuilt(session().version() != m_versionAtPass || m_cast.loads() != m_loadsAtPass ||
                       actions.refit || actions.frame || m_ask.asked() != m_askedAtPass ||
                       m_ask.pending() != m_askingAtPass);
    m_panel.endPass();
}

bool App::render() {
    const PixelRect view = viewPixels();
    const bool hasView = view.width > 0 && view.height > 0;
    std::string error;
    if (hasView && !m_target.resize(view.width, view.height, &error)) {
        std::cerr << "skeleton: " << error << '\n';
        return false;
    }
    const bool screenshot = m_wantScreenshot && hasView;
    m_wantScreenshot = false;
    if (hasView) {
        recordFrame(true);
        drawView(view, screenshot);
        recordFrame(false);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, m_framebuffer.x, m_framebuffer.y);
    if (hasView) {
        m_target.resolveTo(0, view.x, view.y);
    }
    // What the view does not cover is the panel's: cleared under it.
    const PixelRect panel = toFramebuffer(m_layout.panel, m_windowSize, m_framebufferScale);
    if (!hasView || panel.width > 0) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, hasView ? view.x : m_framebuffer.x, m_framebuffer.y);
        glClearColor(0.94f, 0.94f, 0.94f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
    }
    glViewport(0, 0, m_framebuffer.x, m_framebuffer.y);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    return true;
}

void App::frameShown(double now) {
    if (m_frameSeconds.size() < 100000) {
        m_frameSeconds.push_back(now - m_frameStarted);
    }
    // Once the first picture is settled (the tests wait for this line).
    if (!m_greeted && m_frames.settled()) {
        m_greeted = true;
        const SkeletalModel& m = session().model();
        say("skeleton: showing " + m.sourceName() + " (" + skel::counted(m.jointCount(), "joint") +
            "); press h in the window for help\n");
    }
}

std::optional<std::string> App::takeNewTitle() {
    std::string title = windowTitle(session().model());
    if (title == m_title) {
        return std::nullopt;
    }
    m_title = title;
    return title;
}

// What the panel says is said on the terminal too, and so is each question.
void App::sayNewMessage() {
    if (m_ask.asked() != m_askedSaid) {
        m_askedSaid = m_ask.asked();
        if (m_ask.pending()) {
            say(m_ask.terminalLine() + "\n");
        }
    }
    if (session().message() != m_toldMessage) {
        m_toldMessage = session().message();
        std::ostream& out = session().messageIsError() ? std::cerr : std::cout;
        out << m_toldMessage << std::endl;
    }
}

void App::printFrameStats() const {
    if (m_frameSeconds.empty()) {
        return;
    }
    std::vector<double> sorted = m_frameSeconds;
    std::sort(sorted.begin(), sorted.end());
    double total = 0.0;
    for (const double s : sorted) {
        total += s;
    }
    std::printf("frame-stats: %zu frames, mean %.2f ms, median %.2f ms\n", sorted.size(),
                1e3 * total / static_cast<double>(sorted.size()), 1e3 * sorted[sorted.size() / 2]);
}

}  // namespace skel::app
