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
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>

// clang-format off
#include "render/Gl.h"  // glad before GLFW, which then includes no GL header
#include <GLFW/glfw3.h>
// clang-format on

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/Help.h"
#include "app/JointDrag.h"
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
#include "skeleton/DefaultSkeleton.h"
#include "skeleton/SkeletalModel.h"

namespace {

using skel::app::PosePrompt;
using skel::app::ViewControls;

constexpr int kWindowWidth = 800;
constexpr int kWindowHeight = 600;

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
    int hovered = -1;
    bool dirty = true;  // The window needs drawing again.
    bool wantScreenshot = false;
    // How the open model is framed (render::fitFor), made when it is opened,
    // so that posing it never moves the view.
    skel::render::Fit fit;
    std::string fitFor;  // The source and joint count the fit was made for.
};

// Frames a newly opened model; a model already framed keeps its fit.
void refit(App& app) {
    const SkeletalModel& m = app.session.model();
    const std::string key = m.sourceName() + '\n' + std::to_string(m.jointCount());
    if (key != app.fitFor) {
        app.fit = skel::render::fitFor(m, skel::render::UpAxis::kY);
        app.fitFor = key;
    }
}

// A press and release closer than this (window pixels) is a click, not a drag.
constexpr float kClickSlop = 4.0f;

void say(const std::string& text) {
    std::fputs(text.c_str(), stdout);
    std::fflush(stdout);
}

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

// The root in model units, and where the view turns: the root after the
// model's fit (a BVH figure is framed to the assignment's size).
glm::vec3 rootOf(const SkeletalModel& m) {
    return m.empty() ? glm::vec3(0.0f) : glm::vec3(m.jointMatList[m.rootIndex()][3]);
}
glm::vec3 pivotOf(const SkeletalModel& m, const skel::render::Fit& fit) {
    return glm::vec3(fit.matrix * glm::vec4(rootOf(m), 1.0f));
}

void updateControlsWindow(GLFWwindow* window, App& app) {
    refit(app);
    int w = 0, h = 0, fw = 0, fh = 0;
    glfwGetWindowSize(window, &w, &h);
    glfwGetFramebufferSize(window, &fw, &fh);
    skel::render::ViewState unzoomed;
    const SkeletalModel& m = app.session.model();
    app.controls.setWindow(glm::vec2(w, h),
                           skel::render::pixelsPerUnitAtPivot(unzoomed, pivotOf(m, app.fit), fh),
                           w > 0 ? static_cast<float>(fw) / static_cast<float>(w) : 1.0f);
}

float framebufferScale(GLFWwindow* window) {
    int w = 0, fw = 0, h = 0, fh = 0;
    glfwGetWindowSize(window, &w, &h);
    glfwGetFramebufferSize(window, &fw, &fh);
    return w > 0 ? static_cast<float>(fw) / static_cast<float>(w) : 1.0f;
}

skel::app::PickInput pickInput(GLFWwindow* window, const App& app) {
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    const SkeletalModel& m = app.session.model();
    skel::app::PickInput in;
    in.joints = m.jointMatList.data();
    in.jointCount = m.jointMatList.size();
    in.view = app.controls.view();
    in.fit = app.fit;
    in.pivot = pivotOf(m, app.fit);
    in.framebufferSize = glm::vec2(fw, fh);
    return in;
}

// Whether the mouse belongs to the panel. ImGui's WantCaptureMouse is only
// updated when a frame is built, and frames are built on events, so it can be
// a motion behind: the panel's own rectangle is checked as well.
bool mouseOverUi(const App& app) {
    return ImGui::GetIO().WantCaptureMouse ||
           (app.options.panel && app.cursor.x < skel::app::Panel::kWidth);
}

int jointUnder(GLFWwindow* window, const App& app, glm::vec2 cursor) {
    return skel::app::pickJoint(pickInput(window, app), cursor * framebufferScale(window));
}

void saveScreenshot(App& app) {
    skel::Image image{app.target->width(), app.target->height(), app.target->readPixels()};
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

// --- GLFW callbacks: they only record what happened --------------------------

void error_callback(int code, const char* description) {
    std::cerr << "skeleton: GLFW error " << code << ": " << description << '\n';
}

App& appOf(GLFWwindow* window) {
    return *static_cast<App*>(glfwGetWindowUserPointer(window));
}

void key_callback(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
    App& app = appOf(window);
    app.dirty = true;  // Dear ImGui sees keys only in a frame built after them.
    if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) {
        return;
    }
    const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    if (ctrl) {
        if (key == GLFW_KEY_Z && !shift) {
            app.session.undo();
        } else if ((key == GLFW_KEY_Z && shift) || key == GLFW_KEY_Y) {
            app.session.redo();
        }
        app.dirty = true;
        return;
    }
    switch (key) {
        case GLFW_KEY_ESCAPE:
            glfwSetWindowShouldClose(window, GLFW_TRUE);
            break;
        case GLFW_KEY_C:
            if (app.terminal->ended()) {
                say("Standard input is closed: the 'c' prompt cannot read an answer.\n");
            } else {
                say("\n" + app.prompt.start(app.session.model().jointCount()));
            }
            break;
        case GLFW_KEY_P:
            say(skel::formatPose(app.session.model().pose()));
            break;
        case GLFW_KEY_S:
            app.wantScreenshot = true;
            break;
        case GLFW_KEY_R:
            app.controls.reset();
            break;
        case GLFW_KEY_0:
            app.session.resetAll();
            say("Pose reset: every joint at rest.\n");
            break;
        case GLFW_KEY_H:
            if (shift) {
                app.options.panel = !app.options.panel;
            } else {
                say(skel::app::kControlsHelp);
            }
            break;
        default:
            break;
    }
    app.dirty = true;
}

void mouse_button_callback(GLFWwindow* window, int button, int action, int mods) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) {
        return;
    }
    App& app = appOf(window);
    app.dirty = true;
    if (action == GLFW_PRESS) {
        if (mouseOverUi(app)) {
            return;
        }
        // The position of the last motion event, not glfwGetCursorPos: on X11
        // that asks the server, where the pointer may already have moved on.
        updateControlsWindow(window, app);
        app.pressedAt = app.cursor;
        app.clickCandidate = true;
        if ((mods & GLFW_MOD_CONTROL) && app.session.selected() >= 0) {
            app.turningJoint = true;
            app.session.beginEdit();
            return;
        }
        app.controls.press(app.cursor, (mods & GLFW_MOD_SHIFT) ? ViewControls::Drag::kPan
                                                               : ViewControls::Drag::kRotate);
    } else if (action == GLFW_RELEASE) {
        if (app.turningJoint) {
            app.turningJoint = false;
            app.session.endEdit();
        } else if (app.clickCandidate && app.controls.dragging() == ViewControls::Drag::kRotate) {
            // A click: select the joint under the cursor, or deselect.
            const int joint = jointUnder(window, app, app.cursor);
            app.session.select(joint);
            say(joint >= 0 ? "selected joint " + std::to_string(joint) + "\n"
                           : std::string("selection cleared\n"));
        }
        app.clickCandidate = false;
        app.controls.release();
    }
}

// Ctrl drag: turn the selected joint about the view axis by the angle the
// cursor sweeps around the joint's projected centre.
void turnSelectedJoint(GLFWwindow* window, App& app, glm::vec2 from, glm::vec2 to) {
    const SkeletalModel& m = app.session.model();
    const int joint = app.session.selected();
    const skel::app::PickInput in = pickInput(window, app);
    const float scale = framebufferScale(window);
    const glm::vec3 centre = skel::app::projectToScreen(in, glm::vec3(m.jointMatList[joint][3]));
    const float angle = skel::app::sweptAngle(glm::vec2(centre) / scale, from, to);
    const int parent = m.parent(joint);
    const glm::mat3 parentWorld = parent >= 0 ? glm::mat3(m.jointMatList[parent]) : glm::mat3(1.0f);
    const glm::mat3 viewRotation = glm::mat3_cast(app.controls.view().rotation);
    app.session.editJoint(
        joint, skel::app::twistJoint(parentWorld, m.jointAngles(joint), viewRotation, angle));
}

void cursor_position_callback(GLFWwindow* window, double x, double y) {
    App& app = appOf(window);
    const glm::vec2 previous = app.cursor;
    app.cursor = glm::vec2(x, y);
    if (app.clickCandidate && glm::length(app.cursor - app.pressedAt) > kClickSlop) {
        app.clickCandidate = false;
    }
    if (app.turningJoint) {
        turnSelectedJoint(window, app, previous, app.cursor);
        app.dirty = true;
    } else if (app.controls.dragging() != ViewControls::Drag::kNone) {
        app.controls.move(app.cursor);
        app.dirty = true;
    } else if (!mouseOverUi(app)) {
        const int hovered = jointUnder(window, app, app.cursor);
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
    if (mouseOverUi(app)) {
        app.dirty = true;
        return;
    }
    app.controls.scroll(static_cast<float>(dy));
    app.dirty = true;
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
    const SkeletalModel& m = app.session.model();
    while (std::optional<std::string> line = app.terminal->poll()) {
        const int joint = app.prompt.pendingJoint();
        const glm::vec3 current = joint >= 0 && static_cast<std::size_t>(joint) < m.jointCount()
                                      ? m.jointAngles(joint)
                                      : glm::vec3(0.0f);
        const PosePrompt::Reply reply = app.prompt.answer(*line, current);
        if (reply.command && !app.session.setJoint(reply.command->joint, reply.command->angles)) {
            say(app.session.message() + "; nothing changed.\n");
            continue;
        }
        say(reply.text);
        app.dirty = true;
    }
    if (app.prompt.active() && app.terminal->ended()) {
        app.prompt.cancel();
        say("\nStandard input closed: prompt cancelled, nothing changed.\n");
    }
}

// The guide lines the panel's toggles ask for, in world space.
skel::render::LineList guideLines(const App& app) {
    skel::render::LineList lines;
    const SkeletalModel& m = app.session.model();
    if (app.options.grid && !m.empty()) {
        float lowest = m.jointMatList[0][3].y;
        for (const glm::mat4& j : m.jointMatList) {
            lowest = std::min(lowest, j[3].y);
        }
        // In model units: the fit draws them the assignment's size.
        const float unit = 1.0f / app.fit.scale;
        skel::render::appendGrid(lines, rootOf(m), lowest - 0.02f * unit, 20, 0.1f * unit);
    }
    if (app.options.worldAxes) {
        skel::render::appendAxes(lines, 0.25f / app.fit.scale);
    }
    if (app.options.localAxes) {
        skel::render::appendJointAxes(lines, m.jointMatList.data(), m.jointMatList.size(),
                                      0.05f / app.fit.scale);
    }
    return lines;
}

void drawFrame(GLFWwindow* window, App& app) {
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    if (fw <= 0 || fh <= 0) {
        return;  // Minimised.
    }
    refit(app);
    // The UI first: it may change the pose this frame.
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (app.options.panel) {
        app.panel->build(app.session, app.options);
    }
    const bool busy = app.controls.dragging() != ViewControls::Drag::kNone || app.turningJoint;
    app.panel->drawOverlay(app.session, pickInput(window, app), framebufferScale(window),
                           busy || mouseOverUi(app) ? -1 : app.hovered, app.options);
    ImGui::Render();

    std::string error;
    if (!app.target->resize(fw, fh, &error)) {
        std::cerr << "skeleton: " << error << '\n';
        return;
    }
    refit(app);  // The panel may have opened another model.
    const SkeletalModel& m = app.session.model();
    const skel::render::LineList lines = guideLines(app);
    skel::render::Frame frame;
    frame.joints = m.jointMatList.data();
    frame.jointCount = m.jointMatList.size();
    frame.bones = m.boneMatList.data();
    frame.boneCount = m.boneMatList.size();
    frame.view = app.controls.view();
    frame.fit = app.fit;
    frame.pivot = pivotOf(m, app.fit);
    frame.width = fw;
    frame.height = fh;
    frame.highlightJoint = app.session.selected();
    frame.lines = lines.data();
    frame.lineCount = lines.size();
    skel::render::Style style;
    style.showJoints = app.options.joints;
    style.showBones = app.options.bones;
    app.target->bind();
    app.renderer->draw(frame, style);
    if (app.wantScreenshot) {
        // The 3-D view alone, without the panel: a clean picture.
        app.wantScreenshot = false;
        saveScreenshot(app);
    }
    app.target->resolveTo(0);
    glViewport(0, 0, fw, fh);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glfwSwapBuffers(window);
}

}  // namespace

int main(int argc, char** argv) {
    std::string skelPath, posePath, screenshotDir = ".";
    bool builtin = false;
    CLI::App cli{"skeleton: view and pose a hierarchical skeleton (.skel) in a window.\n\n" +
                 std::string(skel::app::kControlsHelp)};
    cli.failure_message(CLI::FailureMessage::help);
    cli.add_option("FILE", skelPath,
                   "Skeleton file; without it the terminal asks (Enter: the built-in figure)");
    cli.add_flag("--builtin", builtin, "Show the built-in 13-joint human figure without asking");
    cli.add_option("--pose", posePath, "Pose file (.pose) to apply at start");
    cli.add_option("--screenshot-dir", screenshotDir, "Folder for screenshots ('s')")
        ->capture_default_str();
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return cli.exit(e) == 0 ? 0 : 2;
    }

    // 1. The model.
    App app;
    app.screenshotDir = screenshotDir;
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

            drawFrame(window, app);
            drawFrame(window, app);  // ImGui lays out on its first frame.
            say("skeleton: showing " + model.sourceName() + " (" +
                std::to_string(model.jointCount()) + " joints); press h in the window for help\n");

            // 3. The loop. It sleeps until something happens: an input event,
            // a terminal line (the reader posts an empty event), or a timeout.
            std::string toldMessage = app.session.message();
            while (!glfwWindowShouldClose(window)) {
                glfwWaitEventsTimeout(0.5);
                applyTerminalInput(app);
                if (app.dirty) {
                    // Twice: an ImGui widget shows the effect of an input on
                    // the frame after the one that received it.
                    app.dirty = false;
                    drawFrame(window, app);
                    drawFrame(window, app);
                }
                // A dropped or loaded skeleton renames the window, and what
                // the panel says is said on the terminal too.
                const std::string now = "Hierarchical Skeleton - " + model.sourceName();
                if (now != title) {
                    title = now;
                    glfwSetWindowTitle(window, title.c_str());
                }
                if (app.session.message() != toldMessage) {
                    toldMessage = app.session.message();
                    std::ostream& out = app.session.messageIsError() ? std::cerr : std::cout;
                    out << toldMessage << std::endl;
                }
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
