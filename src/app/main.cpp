// skeleton: the interactive viewer. Loads a .skel file (or the built-in human
// figure), shows it in a GLFW window with a Dear ImGui panel, and lets you
// pose it: sliders, clicking and Ctrl-dragging joints, the terminal's 'c'
// prompt, pose files, undo and redo.
//
// Reads top to bottom like Dear ImGui's example: parse arguments, load the
// model, create the window, GL and ImGui, then one straight loop (wait for
// events -> apply terminal commands -> build the UI -> draw -> swap), then
// shut down in reverse order.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

// clang-format off
#include "render/Gl.h"  // glad before GLFW, which then includes no GL header
#include <GLFW/glfw3.h>
// clang-format on

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/Framing.h"
#include "app/Help.h"
#include "app/JointDrag.h"
#include "app/Layout.h"
#include "app/Panel.h"
#include "app/Picking.h"
#include "app/PosePrompt.h"
#include "app/Session.h"
#include "app/StdinReader.h"
#include "app/ViewControls.h"
#include "image/Image.h"
#include "render/Lines.h"
#include "render/RenderTarget.h"
#include "render/Renderer.h"
#include "skeleton/formats/DefaultSkeleton.h"
#include "skeleton/model/Bounds.h"
#include "skeleton/model/SkeletalModel.h"
#include "skeleton/posing/Ik.h"

namespace {

using skel::app::PosePrompt;
using skel::app::ViewControls;

// The panel beside an 800 x 600 view: the view is the size skeleton-cli
// renders by default.
constexpr int kWindowWidth = 800 + static_cast<int>(skel::app::Panel::kWidth);
constexpr int kWindowHeight = 600;
// While playing, frames are drawn at most this often.
constexpr double kPlaybackFrameSeconds = 1.0 / 60.0;

// Everything the callbacks and the loop share; one per window.
struct App {
    skel::app::Session session;
    ViewControls controls;
    PosePrompt prompt;
    skel::app::ViewOptions options;
    skel::app::StdinReader* terminal = nullptr;
    skel::render::Renderer* renderer = nullptr;
    skel::render::RenderTarget* target = nullptr;
    skel::app::Panel* panel = nullptr;
    std::string screenshotDir = ".";
    int screenshots = 0;
    glm::vec2 cursor{0.0f};       // From motion events, in event order (window pixels).
    glm::vec2 pressedAt{0.0f};    // Where the left button went down.
    bool clickCandidate = false;  // Pressed and not yet moved more than kClickSlop.
    bool turningJoint = false;    // A Ctrl drag of the selected joint.
    // An IK drag (Alt + left drag, or a left drag with the panel's IK drag
    // on): the joint, the chain that follows it, the point it started from
    // (its plane faces the camera) and the solver's tolerance.
    int ikJoint = -1;
    std::vector<int> ikChain;
    glm::vec3 ikAnchor{0.0f};
    float ikTolerance = 1e-4f;
    int hovered = -1;
    bool dirty = true;  // The window needs drawing again.
    bool wantScreenshot = false;
    bool askQuit = false;  // Esc with unsaved changes: the window asks first.
    // How the open model is framed, made when it is opened (or 'f' is
    // pressed), so that posing it never moves the view.
    skel::app::Framing framing;
    std::uint64_t framedLoad = ~std::uint64_t{0};
    std::vector<std::uint8_t> endSites;  // Per joint: not pickable.
    skel::app::Layout layout;
    glm::vec2 windowSize{0.0f};
    float framebufferScale = 1.0f;
    std::vector<double> frameSeconds;  // --frame-stats: each drawn frame's time.
    std::string toldMessage;           // The session's message last said on the terminal.
};

void say(const std::string& text) {
    std::fputs(text.c_str(), stdout);
    std::fflush(stdout);
}

skel::render::UpAxis upOf(const App& app) {
    return app.options.zUp ? skel::render::UpAxis::kZ : skel::render::UpAxis::kY;
}

// The root in model units.
glm::vec3 rootOf(const SkeletalModel& m) {
    return m.empty() ? glm::vec3(0.0f) : glm::vec3(m.jointMatList[m.rootIndex()][3]);
}

// The fit the figure is drawn with now: the framing's, or one that follows
// the figure as it moves.
skel::render::Fit fitOf(const App& app) {
    return app.options.follow ? skel::app::followFigure(app.framing, app.session.model())
                              : app.framing.fit;
}

// What the view turns about: the root after the fit.
glm::vec3 pivotOf(const App& app) {
    return glm::vec3(fitOf(app).matrix * glm::vec4(rootOf(app.session.model()), 1.0f));
}

void reframe(App& app, skel::app::FitTo what) {
    app.framing = skel::app::frameModel(app.session.model(), upOf(app), what);
    app.controls.reset();
    app.dirty = true;
}

// A newly opened model is framed, and gets the ground and the follow camera
// when it moves.
void adoptOpenModel(App& app) {
    if (app.session.loads() == app.framedLoad) {
        return;
    }
    app.framedLoad = app.session.loads();
    const SkeletalModel& m = app.session.model();
    const bool bvh = m.format() == SkeletalModel::Format::kBvh;
    app.options.ground = bvh;
    app.options.follow = bvh && skel::app::hasRootMotion(m, upOf(app));
    app.endSites.assign(m.jointCount(), 0);
    for (std::size_t j = 0; j < m.jointCount(); ++j) {
        app.endSites[j] = !m.joint(j).channels.hasRotation();
    }
    app.hovered = -1;
    if (app.prompt.active()) {
        app.prompt.cancel();  // It asked about the joints of another model.
        say("\nAnother skeleton was opened: the 'c' prompt is cancelled.\n");
    }
    reframe(app, skel::app::FitTo::kOnLoad);
}

// A press and release closer than this (window pixels) is a click, not a drag.
constexpr float kClickSlop = 4.0f;

// One line from standard input, read byte by byte so that nothing past the
// newline is buffered away from the terminal thread that reads on later.
// Returns false at end of input.
bool readRawLine(std::string& line) {
    line.clear();
    char c;
    ssize_t n;
    while ((n = ::read(STDIN_FILENO, &c, 1)) == 1) {
        if (c == '\n') {
            return true;
        }
        if (line.size() < 4096) {
            line += c;
        }
    }
    return !line.empty();
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    const auto e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

bool loadDefault(skel::app::Session& session) {
    return session.openSkeletonText(skel::defaultSkeletonText(), skel::kDefaultSkeletonName);
}

// The assignment's start: ask for a file on the terminal. An empty answer, end
// of input or no terminal loads the built-in figure; a file that fails prints
// why and asks again.
bool promptForSkeleton(skel::app::Session& session) {
    if (!::isatty(STDIN_FILENO)) {
        say("No terminal to ask for a file: showing the built-in human figure.\n");
        return loadDefault(session);
    }
    for (;;) {
        say("Please enter filename.skel: ");
        std::string answer;
        if (!readRawLine(answer) || trim(answer).empty()) {
            say("Showing the built-in human figure.\n");
            return loadDefault(session);
        }
        if (session.openSkeleton(trim(answer))) {
            return true;
        }
        std::cerr << session.message() << '\n';
    }
}

// The panel and the view, for the window's size now.
void updateLayout(GLFWwindow* window, App& app) {
    int w = 0, h = 0, fw = 0, fh = 0;
    glfwGetWindowSize(window, &w, &h);
    glfwGetFramebufferSize(window, &fw, &fh);
    app.windowSize = glm::vec2(w, h);
    app.framebufferScale = w > 0 ? static_cast<float>(fw) / static_cast<float>(w) : 1.0f;
    app.layout =
        skel::app::layoutWindow(app.windowSize, app.options.panel, skel::app::Panel::kWidth);
}

skel::app::PixelRect viewPixels(const App& app) {
    return skel::app::toFramebuffer(app.layout.view, app.windowSize, app.framebufferScale);
}

void updateControlsWindow(App& app) {
    skel::render::ViewState unzoomed;
    const skel::app::PixelRect view = viewPixels(app);
    app.controls.setWindow(app.layout.view.size,
                           skel::render::pixelsPerUnitAtPivot(unzoomed, pivotOf(app), view.height),
                           app.framebufferScale);
}

skel::app::PickInput pickInput(const App& app) {
    const SkeletalModel& m = app.session.model();
    const skel::app::PixelRect view = viewPixels(app);
    skel::app::PickInput in;
    in.joints = m.jointMatList.data();
    in.jointCount = m.jointMatList.size();
    in.view = app.controls.view();
    in.fit = fitOf(app);
    in.pivot = pivotOf(app);
    in.framebufferSize = glm::vec2(view.width, view.height);
    in.skip = app.endSites.size() == m.jointCount() ? app.endSites.data() : nullptr;
    return in;
}

// Whether the mouse belongs to the panel (or a window over the view). ImGui's
// WantCaptureMouse is only updated when a frame is built, and frames are
// built on events, so it can be a motion behind: the view's rectangle is
// checked as well.
bool mouseOverUi(const App& app) {
    return ImGui::GetIO().WantCaptureMouse || !app.layout.view.contains(app.cursor);
}

// The joint under a window position, -1 for none.
int jointUnder(const App& app, glm::vec2 cursor) {
    return skel::app::pickJoint(pickInput(app),
                                (cursor - app.layout.view.origin) * app.framebufferScale);
}

void writeScreenshot(App& app, const skel::Image& image) {
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    const std::string path =
        app.screenshotDir + "/skeleton-" + stamp + "-" + std::to_string(++app.screenshots) + ".png";
    skel::Diagnostic diag;
    if (skel::writePng(path, image, diag)) {
        say("screenshot: " + path + "\n");
    } else {
        std::cerr << diag.str() << '\n';
    }
}

// The view's pixels as the window shows them (labels included), from the
// back buffer: RGBA8, rows top to bottom.
skel::Image readView(const skel::app::PixelRect& v) {
    skel::Image image{v.width, v.height, {}};
    const std::size_t row = static_cast<std::size_t>(v.width) * 4;
    std::vector<std::uint8_t> pixels(row * static_cast<std::size_t>(v.height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(v.x, v.y, v.width, v.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    image.rgba.resize(pixels.size());
    for (int y = 0; y < v.height; ++y) {
        std::memcpy(image.rgba.data() + row * static_cast<std::size_t>(y),
                    pixels.data() + row * static_cast<std::size_t>(v.height - 1 - y), row);
    }
    return image;
}

// --- GLFW callbacks: they only record what happened --------------------------

void error_callback(int code, const char* description) {
    std::cerr << "skeleton: GLFW error " << code << ": " << description << '\n';
}

App& appOf(GLFWwindow* window) {
    return *static_cast<App*>(glfwGetWindowUserPointer(window));
}

// Esc or the window's close button: quit, or ask first when the pose or
// motion has changes that were not saved.
void requestQuit(GLFWwindow* window, App& app) {
    if (!app.session.unsaved() || app.askQuit) {
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        return;
    }
    glfwSetWindowShouldClose(window, GLFW_FALSE);
    app.askQuit = true;
    say("Unsaved changes: press Enter in the window to quit without saving, Esc to stay.\n");
}

void window_close_callback(GLFWwindow* window) {
    requestQuit(window, appOf(window));
}

// Keys for the clip's timeline; false for any other key.
bool timelineKey(App& app, int key, bool shift) {
    skel::app::Player& player = app.session.player();
    if (!player.hasClip()) {
        return false;
    }
    switch (key) {
        case GLFW_KEY_SPACE:
            player.toggle();
            say(player.playing() ? "playing from frame " + std::to_string(player.frame()) + "\n"
                                 : "paused at frame " + std::to_string(player.frame()) + "\n");
            break;
        case GLFW_KEY_LEFT:
            player.step(shift ? -10 : -1);
            break;
        case GLFW_KEY_RIGHT:
            player.step(shift ? 10 : 1);
            break;
        case GLFW_KEY_HOME:
            player.seek(0);
            break;
        case GLFW_KEY_END:
            player.seek(player.frames() - 1);
            break;
        default:
            return false;
    }
    app.session.showFrame();
    return true;
}

void key_callback(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
    App& app = appOf(window);
    app.dirty = true;  // Dear ImGui sees keys only in a frame built after them.
    const bool repeat = action == GLFW_REPEAT &&
                        (key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT);  // Held: keep stepping.
    if ((action != GLFW_PRESS && !repeat) || ImGui::GetIO().WantCaptureKeyboard) {
        return;
    }
    const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    if (app.askQuit) {
        if (key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER) {
            glfwSetWindowShouldClose(window, GLFW_TRUE);
        } else if (key == GLFW_KEY_ESCAPE) {
            app.askQuit = false;
            say("Not quitting.\n");
        }
        return;
    }
    if (ctrl) {
        if (key == GLFW_KEY_Z && !shift) {
            app.session.undo();
        } else if ((key == GLFW_KEY_Z && shift) || key == GLFW_KEY_Y) {
            app.session.redo();
        } else if (key == GLFW_KEY_M) {
            app.session.mirror(skel::MirrorMode::kFlip);
        }
        return;
    }
    if (timelineKey(app, key, shift)) {
        return;
    }
    switch (key) {
        case GLFW_KEY_ESCAPE:
            if (app.options.help) {
                app.options.help = false;
            } else {
                requestQuit(window, app);
            }
            break;
        case GLFW_KEY_C:
            if (app.terminal->ended()) {
                say("Standard input is closed: the 'c' prompt cannot read an answer.\n");
            } else if (const std::string text =
                           app.prompt.start(skel::app::promptJoints(app.session.model()));
                       !text.empty()) {
                say("\n" + text);
            }
            break;
        case GLFW_KEY_P:
            // Not onto the line where the prompt waits; then it is reminded.
            say(std::string(app.prompt.active() ? "\n" : "") + app.session.model().poseText() +
                (app.prompt.active() ? "(The terminal still waits: " + app.prompt.status() + ") "
                                     : ""));
            break;
        case GLFW_KEY_S:
            app.wantScreenshot = true;
            break;
        case GLFW_KEY_R:
            reframe(app, skel::app::FitTo::kOnLoad);
            break;
        case GLFW_KEY_G:
            app.options.ground = !app.options.ground;
            break;
        case GLFW_KEY_F:
            reframe(app, app.options.fitPath ? skel::app::FitTo::kPath : skel::app::FitTo::kFigure);
            break;
        case GLFW_KEY_M:
            app.session.mirror(shift ? skel::MirrorMode::kRightToLeft
                                     : skel::MirrorMode::kLeftToRight);
            break;
        case GLFW_KEY_0:
            app.session.resetAll();  // The loop says the session's message.
            break;
        case GLFW_KEY_H:
            if (shift) {
                app.options.panel = !app.options.panel;
            } else {
                app.options.help = !app.options.help;
                if (app.options.help) {
                    say(skel::app::kControlsHelp);
                }
            }
            break;
        default:
            break;
    }
}

// Moves the IK drag's joint to the point under the cursor; the chain follows.
void solveIkDrag(App& app) {
    const glm::vec2 cursor = (app.cursor - app.layout.view.origin) * app.framebufferScale;
    const glm::vec3 target = skel::app::pointUnderCursor(pickInput(app), cursor, app.ikAnchor);
    skel::IkResult result;
    if (skel::solveIk(app.session.model(), app.ikChain, target, app.ikTolerance, result)) {
        app.session.editPose(result.pose);
    }
}

// The chain an IK drag of `joint` turns: the panel's number of bones, or up
// to the nearest branch.
std::vector<int> ikChainFor(const App& app, int joint, int bones) {
    const SkeletalModel& m = app.session.model();
    return bones > 0 ? skel::ikChain(m, joint, bones) : skel::defaultIkChain(m, joint);
}

// Starts an IK drag of the joint under the cursor; false when there is none
// or it is the root (nothing above it to follow).
bool startIkDrag(App& app) {
    const int joint = jointUnder(app, app.cursor);
    std::vector<int> chain =
        joint >= 0 ? ikChainFor(app, joint, app.options.ikBones) : std::vector<int>();
    if (chain.size() < 2) {
        return false;
    }
    const SkeletalModel& m = app.session.model();
    app.ikJoint = joint;
    app.ikChain = std::move(chain);
    app.ikAnchor = glm::vec3(m.jointMatList[joint][3]);
    const glm::vec3 size = skel::currentBounds(m).size();
    app.ikTolerance = 1e-4f * std::max({size.x, size.y, size.z, 1e-6f});
    app.session.select(joint);
    app.session.beginEdit();
    return true;
}

void mouse_button_callback(GLFWwindow* window, int button, int action, int mods) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) {
        return;
    }
    App& app = appOf(window);
    app.dirty = true;
    if (action == GLFW_PRESS) {
        if (mouseOverUi(app) || app.askQuit) {
            return;
        }
        // The position of the last motion event, not glfwGetCursorPos: on X11
        // that asks the server, where the pointer may already have moved on.
        updateLayout(window, app);
        updateControlsWindow(app);
        app.pressedAt = app.cursor;
        app.clickCandidate = true;
        const bool alt = (mods & GLFW_MOD_ALT) != 0;
        if ((alt || (app.options.ikDrag && !(mods & (GLFW_MOD_CONTROL | GLFW_MOD_SHIFT)))) &&
            startIkDrag(app)) {
            app.clickCandidate = false;
            return;
        }
        if (alt) {
            return;  // Alt on empty space (or the root): nothing to drag.
        }
        if ((mods & GLFW_MOD_CONTROL) && app.session.selected() >= 0) {
            app.turningJoint = true;
            app.session.beginEdit();
            return;
        }
        app.controls.press(app.cursor, (mods & GLFW_MOD_SHIFT) ? ViewControls::Drag::kPan
                                                               : ViewControls::Drag::kRotate);
    } else if (action == GLFW_RELEASE) {
        if (app.ikJoint >= 0) {
            app.ikJoint = -1;
            app.ikChain.clear();
            app.session.endEdit();  // The whole drag: one undo step.
        } else if (app.turningJoint) {
            app.turningJoint = false;
            app.session.endEdit();
        } else if (app.clickCandidate && app.controls.dragging() == ViewControls::Drag::kRotate) {
            // A click: select the joint under the cursor, or deselect.
            const int joint = jointUnder(app, app.cursor);
            app.session.select(joint);
            const SkeletalModel& m = app.session.model();
            say(joint < 0 ? std::string("selection cleared\n")
                : m.format() == SkeletalModel::Format::kBvh
                    ? "selected joint " + std::to_string(joint) + " " + m.jointName(joint) + "\n"
                    : "selected joint " + std::to_string(joint) + "\n");
        }
        app.clickCandidate = false;
        app.controls.release();
    }
}

// Ctrl drag: turn the selected joint about the view axis by the angle the
// cursor sweeps around the joint's projected centre.
void turnSelectedJoint(App& app, glm::vec2 from, glm::vec2 to) {
    const SkeletalModel& m = app.session.model();
    const int joint = app.session.selected();
    const skel::app::PickInput in = pickInput(app);
    const glm::vec3 centre = skel::app::projectToScreen(in, glm::vec3(m.jointMatList[joint][3]));
    const glm::vec2 onWindow = glm::vec2(centre) / app.framebufferScale + app.layout.view.origin;
    const float angle = skel::app::sweptAngle(onWindow, from, to);
    const int parent = m.parent(joint);
    const glm::mat3 parentWorld = parent >= 0 ? glm::mat3(m.jointMatList[parent]) : glm::mat3(1.0f);
    // The view's rotation composed with the fit's (a Z-up figure is turned).
    const glm::mat3 fitRotation = glm::mat3(app.framing.fit.matrix) / app.framing.fit.scale;
    const glm::mat3 viewRotation = glm::mat3_cast(app.controls.view().rotation) * fitRotation;
    app.session.editJoint(joint, skel::app::twistJoint(parentWorld, m.joint(joint).channels,
                                                       m.jointAngles(joint), viewRotation, angle));
}

void cursor_position_callback(GLFWwindow* window, double x, double y) {
    App& app = appOf(window);
    const glm::vec2 previous = app.cursor;
    app.cursor = glm::vec2(x, y);
    if (app.clickCandidate && glm::length(app.cursor - app.pressedAt) > kClickSlop) {
        app.clickCandidate = false;
    }
    if (app.ikJoint >= 0) {
        solveIkDrag(app);
        app.dirty = true;
    } else if (app.turningJoint) {
        turnSelectedJoint(app, previous, app.cursor);
        app.dirty = true;
    } else if (app.controls.dragging() != ViewControls::Drag::kNone) {
        app.controls.move(app.cursor);
        app.dirty = true;
    } else if (!mouseOverUi(app)) {
        updateLayout(window, app);
        const int hovered = jointUnder(app, app.cursor);
        if (hovered != app.hovered) {
            app.hovered = hovered;
            app.dirty = true;
        }
    } else {
        app.hovered = -1;
        app.dirty = true;  // The panel shows hover states too.
    }
}

void scroll_callback(GLFWwindow* window, double /*dx*/, double dy) {
    App& app = appOf(window);
    app.dirty = true;
    if (app.ikJoint >= 0) {
        // A longer or shorter chain for this drag.
        const int bones = static_cast<int>(app.ikChain.size()) - 1 + (dy > 0 ? 1 : dy < 0 ? -1 : 0);
        std::vector<int> chain = ikChainFor(app, app.ikJoint, std::max(bones, 1));
        if (chain.size() >= 2) {
            app.ikChain = std::move(chain);
            solveIkDrag(app);
        }
    } else if (!mouseOverUi(app)) {
        app.controls.scroll(static_cast<float>(dy));
    }
}

void drop_callback(GLFWwindow* window, int count, const char** paths) {
    App& app = appOf(window);
    // Each file's outcome is shown in the panel and said on the terminal.
    for (int i = 0; i < count; ++i) {
        app.session.openFile(paths[i]);
    }
    app.dirty = true;
}

void char_callback(GLFWwindow* window, unsigned int /*codepoint*/) {
    appOf(window).dirty = true;  // Typed into a panel field: show it.
}

void refresh_callback(GLFWwindow* window) {
    appOf(window).dirty = true;
}

void cursor_enter_callback(GLFWwindow* window, int /*entered*/) {
    appOf(window).dirty = true;
}

void framebuffer_size_callback(GLFWwindow* window, int, int) {
    appOf(window).dirty = true;
}

// --- The loop's steps ----------------------------------------------------------

// Lines typed on the terminal, applied on this (the main) thread.
void applyTerminalInput(App& app) {
    while (std::optional<std::string> line = app.terminal->poll()) {
        const PosePrompt::Reply reply = app.prompt.answer(*line);
        if (reply.command && !app.session.setJoint(reply.command->joint, reply.command->angles)) {
            say(app.session.message() + "; nothing changed.\n");
            continue;
        }
        say(reply.text);
        if (reply.command) {
            // The panel says it too; the terminal has just been told.
            std::string text = reply.text;
            text.erase(text.find_last_not_of('\n') + 1);
            app.session.note(text);
            app.toldMessage = text;
        }
        app.dirty = true;
    }
    if (app.prompt.active() && app.terminal->ended()) {
        app.prompt.cancel();
        say("\nStandard input closed: prompt cancelled, nothing changed.\n");
    }
}

// The guide lines the panel's toggles ask for, in model units (the fit
// draws them with the figure).
skel::render::LineList guideLines(const App& app) {
    skel::render::LineList lines;
    const SkeletalModel& m = app.session.model();
    const float unit = 1.0f / app.framing.fit.scale;
    if (app.options.ground && !m.empty()) {
        skel::app::appendGround(lines, app.framing, rootOf(m));
    }
    if (app.options.worldAxes) {
        skel::render::appendAxes(lines, 0.25f * unit);
    }
    if (app.options.localAxes) {
        skel::render::appendJointAxes(lines, m.jointMatList.data(), m.jointMatList.size(),
                                      0.05f * unit);
    }
    return lines;
}

// The panel and overlays as one Dear ImGui frame. After input it is built
// again while a pass changed the pose or the view (a button press shows in
// the sliders above it only in the next pass), at most three times; only
// the last is drawn. A frame of playback alone needs one pass.
void buildUi(GLFWwindow* window, App& app, bool afterInput) {
    for (int pass = 0; pass < 3; ++pass) {
        const std::uint64_t version = app.session.version();
        const std::uint64_t loads = app.session.loads();
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGuiIO& io = ImGui::GetIO();
        io.DeltaTime = std::max(io.DeltaTime, 1e-6f);  // Passes may follow in one tick.
        ImGui::NewFrame();
        skel::app::PanelActions actions;
        if (app.options.panel) {
            const std::string waiting = app.prompt.active() ? app.prompt.status() : "";
            actions = app.panel->build(app.session, app.options, app.layout.panel, waiting);
        }
        adoptOpenModel(app);  // The panel may have opened another model.
        const bool busy = app.controls.dragging() != ViewControls::Drag::kNone ||
                          app.turningJoint || app.ikJoint >= 0;
        const skel::app::PanelActions overlay = app.panel->drawOverlay(
            app.session, pickInput(app), app.layout.view, app.framebufferScale,
            busy || mouseOverUi(app) ? -1 : app.hovered, app.options, app.askQuit, app.ikChain);
        if (actions.refit) {
            reframe(app, skel::app::FitTo::kOnLoad);
        }
        if (actions.frame) {
            reframe(app, app.options.fitPath ? skel::app::FitTo::kPath : skel::app::FitTo::kFigure);
        }
        if (overlay.quit) {
            glfwSetWindowShouldClose(window, GLFW_TRUE);
        }
        const bool settled = (pass > 0 || !afterInput) && version == app.session.version() &&
                             loads == app.session.loads() && !actions.refit && !actions.frame;
        if (settled || pass == 2) {
            ImGui::Render();
            return;
        }
        ImGui::EndFrame();
    }
}

void drawFrame(GLFWwindow* window, App& app, bool afterInput) {
    const double started = glfwGetTime();
    updateLayout(window, app);
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    if (fw <= 0 || fh <= 0) {
        return;  // Minimised.
    }
    adoptOpenModel(app);
    buildUi(window, app, afterInput);  // It may change the pose, the view or the model.

    const skel::app::PixelRect view = viewPixels(app);
    const bool drawView = view.width > 0 && view.height > 0;
    std::string error;
    if (drawView && !app.target->resize(view.width, view.height, &error)) {
        std::cerr << "skeleton: " << error << '\n';
        return;
    }
    const SkeletalModel& m = app.session.model();
    const bool screenshot = app.wantScreenshot && drawView;
    app.wantScreenshot = false;
    if (drawView) {
        const skel::render::LineList lines = guideLines(app);
        skel::render::Frame frame;
        frame.joints = m.jointMatList.data();
        frame.jointCount = m.jointMatList.size();
        frame.bones = m.boneMatList.data();
        frame.boneCount = m.boneMatList.size();
        frame.view = app.controls.view();
        frame.fit = fitOf(app);
        frame.pivot = pivotOf(app);
        frame.width = view.width;
        frame.height = view.height;
        frame.highlightJoint = app.session.selected();
        frame.lines = lines.data();
        frame.lineCount = lines.size();
        skel::render::Style style;
        style.showJoints = app.options.joints;
        style.showBones = app.options.bones;
        app.target->bind();
        app.renderer->draw(frame, style);
        if (screenshot && !app.options.labelsInScreenshots) {
            // The 3-D view alone: what skeleton-cli render draws.
            writeScreenshot(app, skel::Image{app.target->width(), app.target->height(),
                                             app.target->readPixels()});
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fw, fh);
    if (drawView) {
        app.target->resolveTo(0, view.x, view.y);
    }
    // What the view does not cover is the panel's: cleared under it.
    const skel::app::PixelRect panel =
        skel::app::toFramebuffer(app.layout.panel, app.windowSize, app.framebufferScale);
    if (!drawView || panel.width > 0) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, drawView ? view.x : fw, fh);
        glClearColor(0.94f, 0.94f, 0.94f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
    }
    glViewport(0, 0, fw, fh);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (screenshot && app.options.labelsInScreenshots) {
        writeScreenshot(app, readView(view));
    }
    glfwSwapBuffers(window);
    if (app.frameSeconds.size() < 100000) {
        app.frameSeconds.push_back(glfwGetTime() - started);
    }
}

void printFrameStats(const std::vector<double>& seconds) {
    if (seconds.empty()) {
        return;
    }
    std::vector<double> sorted = seconds;
    std::sort(sorted.begin(), sorted.end());
    double total = 0.0;
    for (const double s : sorted) {
        total += s;
    }
    std::printf("frame-stats: %zu frames, mean %.2f ms, median %.2f ms\n", sorted.size(),
                1e3 * total / static_cast<double>(sorted.size()), 1e3 * sorted[sorted.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
    std::string skelPath, posePath, screenshotDir = ".", up = "y";
    bool builtin = false, frameStats = false;
    CLI::App cli{
        "skeleton: view, pose and play a hierarchical skeleton (.skel or .bvh) in a "
        "window.\n\n" +
        std::string(skel::app::kControlsHelp)};
    cli.add_option("FILE", skelPath,
                   "Skeleton (.skel) or motion (.bvh) file; without it the terminal asks "
                   "(Enter: the built-in figure)");
    cli.add_flag("--builtin", builtin, "Show the built-in 13-joint human figure without asking");
    cli.add_option("--pose", posePath, "Pose file (.pose) to apply at start");
    cli.add_option("--up", up, "The figure's up axis: y (default) or z")
        ->check(CLI::IsMember({"y", "z"}));
    cli.add_option("--screenshot-dir", screenshotDir, "Folder for screenshots ('s')")
        ->capture_default_str();
    cli.add_flag("--frame-stats", frameStats,
                 "At exit, print how long the window's frames took to draw (mean, median)");
    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return cli.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "skeleton: error: " << e.what() << "\nRun 'skeleton --help' for usage.\n";
        return 2;
    }

    // 1. The model.
    App app;
    app.screenshotDir = screenshotDir;
    app.options.zUp = up == "z";
    const bool interactive = ::isatty(STDIN_FILENO);
    if (builtin) {
        loadDefault(app.session);
    } else if (skelPath.empty()) {
        promptForSkeleton(app.session);
    } else if (!app.session.openSkeleton(skelPath)) {
        std::cerr << app.session.message() << '\n';
        if (!interactive) {
            return 1;
        }
        promptForSkeleton(app.session);
    }
    if (!posePath.empty() && !app.session.openPose(posePath)) {
        std::cerr << app.session.message() << '\n';
        return 1;
    }
    const SkeletalModel& model = app.session.model();

    // 2. The window and GL.
    glfwSetErrorCallback(error_callback);
    if (!glfwInit()) {
        std::cerr << "skeleton: cannot open a window: no display is available (is DISPLAY set?).\n"
                     "To render without a display use: skeleton-cli render FILE.skel -o out.png\n";
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);  // Frames are multisampled in the RenderTarget.
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    std::string title = "Hierarchical Skeleton - " + model.sourceName();
    GLFWwindow* window =
        glfwCreateWindow(kWindowWidth, kWindowHeight, title.c_str(), nullptr, nullptr);
    if (!window) {
        std::cerr << "skeleton: cannot create an OpenGL 3.3 core window.\n"
                     "To render without a display use: skeleton-cli render FILE.skel -o out.png\n";
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    if (!gladLoadGL(glfwGetProcAddress)) {
        std::cerr << "skeleton: cannot load OpenGL 3.3 core entry points.\n";
        glfwDestroyWindow(window);
        glfwTerminate();
        return 1;
    }
    glfwSwapInterval(1);
    int exitCode = 0;
    {
        skel::render::Renderer renderer;
        skel::render::RenderTarget target;
        std::string error;
        if (!renderer.init(&error)) {
            std::cerr << "skeleton: " << error << '\n';
            exitCode = 1;
        } else {
            skel::app::StdinReader terminal([] { glfwPostEmptyEvent(); });
            skel::app::Panel panel(std::getenv("SKELETON_TRACE_UI") != nullptr);
            app.renderer = &renderer;
            app.target = &target;
            app.terminal = &terminal;
            app.panel = &panel;
            glfwSetWindowUserPointer(window, &app);
            glfwSetKeyCallback(window, key_callback);
            glfwSetMouseButtonCallback(window, mouse_button_callback);
            glfwSetCursorPosCallback(window, cursor_position_callback);
            glfwSetScrollCallback(window, scroll_callback);
            glfwSetWindowRefreshCallback(window, refresh_callback);
            glfwSetFramebufferSizeCallback(window, framebuffer_size_callback);
            glfwSetDropCallback(window, drop_callback);
            glfwSetCharCallback(window, char_callback);
            glfwSetCursorEnterCallback(window, cursor_enter_callback);
            glfwSetWindowCloseCallback(window, window_close_callback);

            // Dear ImGui after our callbacks: its GLFW backend chains to them.
            IMGUI_CHECKVERSION();
            ImGui::CreateContext();
            ImGui::GetIO().IniFilename = nullptr;
            ImGui::StyleColorsLight();
            ImGui_ImplGlfw_InitForOpenGL(window, true);
            ImGui_ImplOpenGL3_Init("#version 330 core");
            double cx = 0, cy = 0;
            glfwGetCursorPos(window, &cx, &cy);
            app.cursor = glm::vec2(cx, cy);

            drawFrame(window, app, true);
            say("skeleton: showing " + model.sourceName() + " (" +
                std::to_string(model.jointCount()) + " joints); press h in the window for help\n");

            // 3. The loop. Paused, it sleeps until something happens: an
            // input event, a terminal line (the reader posts an empty event),
            // or a timeout. Playing, it draws as often as frames are due, and
            // the clip moves with the wall clock however long a frame takes.
            app.toldMessage = app.session.message();
            double lastTick = glfwGetTime();
            double nextFrame = lastTick;
            bool wasPlaying = false;
            while (!glfwWindowShouldClose(window)) {
                if (app.session.player().playing()) {
                    glfwWaitEventsTimeout(std::max(0.0, nextFrame - glfwGetTime()));
                } else {
                    glfwWaitEventsTimeout(0.5);
                }
                const double now = glfwGetTime();
                const bool playing = app.session.player().playing();
                // Time runs from the moment play was pressed.
                app.session.tick(wasPlaying && playing ? now - lastTick : 0.0);
                lastTick = now;
                wasPlaying = playing;
                applyTerminalInput(app);
                if (app.dirty || playing) {
                    const bool afterInput = app.dirty;
                    app.dirty = false;
                    drawFrame(window, app, afterInput);
                    nextFrame = now + kPlaybackFrameSeconds;
                }
                // A dropped or loaded skeleton renames the window, and what
                // the panel says is said on the terminal too.
                const std::string shownTitle = "Hierarchical Skeleton - " + model.sourceName();
                if (shownTitle != title) {
                    title = shownTitle;
                    glfwSetWindowTitle(window, title.c_str());
                }
                if (app.session.message() != app.toldMessage) {
                    app.toldMessage = app.session.message();
                    std::ostream& out = app.session.messageIsError() ? std::cerr : std::cout;
                    out << app.toldMessage << std::endl;
                }
            }
            if (frameStats) {
                printFrameStats(app.frameSeconds);
            }
            ImGui_ImplOpenGL3_Shutdown();
            ImGui_ImplGlfw_Shutdown();
            ImGui::DestroyContext();
            glfwSetWindowUserPointer(window, nullptr);
        }
    }  // GL objects and the terminal thread go while the context and GLFW live.

    // 4. Shut down in reverse order.
    glfwDestroyWindow(window);
    glfwTerminate();
    return exitCode;
}
