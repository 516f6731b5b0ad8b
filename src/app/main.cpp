// skeleton: the interactive viewer. Loads a .skel file (or the built-in human
// figure), shows it in a GLFW window, and lets you pose it.
//
// Reads top to bottom like Dear ImGui's example: parse arguments, load the
// model, create the window and GL, then one straight loop (wait for events ->
// apply terminal commands -> draw -> swap), then shut down in reverse order.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <string>

// clang-format off
#include "render/Gl.h"  // glad before GLFW, which then includes no GL header
#include <GLFW/glfw3.h>
// clang-format on

#include "app/Help.h"
#include "app/PosePrompt.h"
#include "app/StdinReader.h"
#include "app/ViewControls.h"
#include "image/Image.h"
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
    SkeletalModel model;
    ViewControls controls;
    PosePrompt prompt;
    skel::app::StdinReader* terminal = nullptr;
    skel::render::Renderer* renderer = nullptr;
    skel::render::RenderTarget* target = nullptr;
    std::string screenshotDir = ".";
    int screenshots = 0;
    glm::vec2 cursor{0.0f};  // From motion events, in event order.
    bool dirty = true;       // The window needs drawing again.
    bool wantScreenshot = false;
};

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

bool loadDefault(SkeletalModel& model) {
    return model.loadSkeletonFromText(skel::defaultSkeletonText(), skel::kDefaultSkeletonName);
}

// The assignment's start: ask for a file on the terminal. An empty answer, end
// of input or no terminal loads the built-in figure; a file that fails prints
// why and asks again.
bool promptForSkeleton(SkeletalModel& model) {
    if (!::isatty(STDIN_FILENO)) {
        say("No terminal to ask for a file: showing the built-in human figure.\n");
        return loadDefault(model);
    }
    for (;;) {
        say("Please enter filename.skel: ");
        std::string answer;
        if (!readRawLine(answer) || trim(answer).empty()) {
            say("Showing the built-in human figure.\n");
            return loadDefault(model);
        }
        skel::Diagnostic diag;
        if (model.loadSkeleton(trim(answer).c_str(), &diag)) {
            return true;
        }
        std::cerr << diag.str() << '\n';
    }
}

glm::vec3 pivotOf(const SkeletalModel& m) {
    return m.empty() ? glm::vec3(0.0f) : glm::vec3(m.jointMatList[m.rootIndex()][3]);
}

void updateControlsWindow(GLFWwindow* window, App& app) {
    int w = 0, h = 0, fw = 0, fh = 0;
    glfwGetWindowSize(window, &w, &h);
    glfwGetFramebufferSize(window, &fw, &fh);
    skel::render::ViewState unzoomed;
    app.controls.setWindow(glm::vec2(w, h),
                           skel::render::pixelsPerUnitAtPivot(unzoomed, pivotOf(app.model), fh),
                           w > 0 ? static_cast<float>(fw) / static_cast<float>(w) : 1.0f);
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
    if (action != GLFW_PRESS) {
        return;
    }
    App& app = appOf(window);
    switch (key) {
        case GLFW_KEY_ESCAPE:
            glfwSetWindowShouldClose(window, GLFW_TRUE);
            break;
        case GLFW_KEY_C:
            if (app.terminal->ended()) {
                say("Standard input is closed: the 'c' prompt cannot read an answer.\n");
            } else {
                say("\n" + app.prompt.start(app.model.jointCount()));
            }
            break;
        case GLFW_KEY_P:
            say(skel::formatPose(app.model.pose()));
            break;
        case GLFW_KEY_S:
            app.wantScreenshot = true;
            app.dirty = true;
            break;
        case GLFW_KEY_R:
            app.controls.reset();
            app.dirty = true;
            break;
        case GLFW_KEY_0:
            app.model.applyPose(
                skel::Pose{std::vector<glm::vec3>(app.model.jointCount(), glm::vec3(0.0f))});
            app.dirty = true;
            say("Pose reset: every joint at rest.\n");
            break;
        case GLFW_KEY_H:
            say(skel::app::kControlsHelp);
            break;
        default:
            break;
    }
    (void)mods;
}

void mouse_button_callback(GLFWwindow* window, int button, int action, int mods) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) {
        return;
    }
    App& app = appOf(window);
    if (action == GLFW_PRESS) {
        // The position of the last motion event, not glfwGetCursorPos: on X11
        // that asks the server, where the pointer may already have moved on.
        updateControlsWindow(window, app);
        app.controls.press(app.cursor, (mods & GLFW_MOD_SHIFT) ? ViewControls::Drag::kPan
                                                               : ViewControls::Drag::kRotate);
    } else if (action == GLFW_RELEASE) {
        app.controls.release();
    }
}

void cursor_position_callback(GLFWwindow* window, double x, double y) {
    App& app = appOf(window);
    app.cursor = glm::vec2(x, y);
    if (app.controls.dragging() != ViewControls::Drag::kNone) {
        app.controls.move(glm::vec2(x, y));
        app.dirty = true;
    }
}

void scroll_callback(GLFWwindow* window, double /*dx*/, double dy) {
    App& app = appOf(window);
    app.controls.scroll(static_cast<float>(dy));
    app.dirty = true;
}

void refresh_callback(GLFWwindow* window) {
    appOf(window).dirty = true;
}

void framebuffer_size_callback(GLFWwindow* window, int, int) {
    appOf(window).dirty = true;
}

// --- The loop's steps ----------------------------------------------------------

// Lines typed on the terminal, applied on this (the main) thread.
void applyTerminalInput(App& app) {
    while (std::optional<std::string> line = app.terminal->poll()) {
        const int joint = app.prompt.pendingJoint();
        const glm::vec3 current =
            joint >= 0 && static_cast<std::size_t>(joint) < app.model.jointCount()
                ? app.model.jointAngles(joint)
                : glm::vec3(0.0f);
        const PosePrompt::Reply reply = app.prompt.answer(*line, current);
        if (reply.command) {
            skel::Diagnostic diag;
            if (app.model.setJointTransform(reply.command->joint, reply.command->angles.x,
                                            reply.command->angles.y, reply.command->angles.z,
                                            &diag)) {
                app.dirty = true;
            } else {
                say(diag.message + "; nothing changed.\n");
                continue;
            }
        }
        say(reply.text);
    }
    if (app.prompt.active() && app.terminal->ended()) {
        app.prompt.cancel();
        say("\nStandard input closed: prompt cancelled, nothing changed.\n");
    }
}

void drawFrame(GLFWwindow* window, App& app) {
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    if (fw <= 0 || fh <= 0) {
        return;  // Minimised.
    }
    std::string error;
    if (!app.target->resize(fw, fh, &error)) {
        std::cerr << "skeleton: " << error << '\n';
        return;
    }
    skel::render::Frame frame;
    frame.joints = app.model.jointMatList.data();
    frame.jointCount = app.model.jointMatList.size();
    frame.bones = app.model.boneMatList.data();
    frame.boneCount = app.model.boneMatList.size();
    frame.view = app.controls.view();
    frame.pivot = pivotOf(app.model);
    frame.width = fw;
    frame.height = fh;
    app.target->bind();
    app.renderer->draw(frame, skel::render::Style{});
    if (app.wantScreenshot) {
        app.wantScreenshot = false;
        saveScreenshot(app);
    }
    app.target->resolveTo(0);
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
    skel::Diagnostic diag;
    if (builtin) {
        loadDefault(app.model);
    } else if (skelPath.empty()) {
        promptForSkeleton(app.model);
    } else if (!app.model.loadSkeleton(skelPath.c_str(), &diag)) {
        std::cerr << diag.str() << '\n';
        if (!interactive) {
            return 1;
        }
        promptForSkeleton(app.model);
    }
    if (!posePath.empty() && !app.model.loadPose(posePath.c_str(), &diag)) {
        std::cerr << diag.str() << '\n';
        return 1;
    }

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
    const std::string title = "Hierarchical Skeleton - " + app.model.sourceName();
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
            app.renderer = &renderer;
            app.target = &target;
            app.terminal = &terminal;
            glfwSetWindowUserPointer(window, &app);
            glfwSetKeyCallback(window, key_callback);
            glfwSetMouseButtonCallback(window, mouse_button_callback);
            glfwSetCursorPosCallback(window, cursor_position_callback);
            glfwSetScrollCallback(window, scroll_callback);
            glfwSetWindowRefreshCallback(window, refresh_callback);
            glfwSetFramebufferSizeCallback(window, framebuffer_size_callback);
            double cx = 0, cy = 0;
            glfwGetCursorPos(window, &cx, &cy);
            app.cursor = glm::vec2(cx, cy);

            drawFrame(window, app);
            say("skeleton: showing " + app.model.sourceName() + " (" +
                std::to_string(app.model.jointCount()) +
                " joints); press h in the window for help\n");

            // 3. The loop. It sleeps until something happens: an input event,
            // a terminal line (the reader posts an empty event), or a timeout.
            while (!glfwWindowShouldClose(window)) {
                glfwWaitEventsTimeout(0.5);
                applyTerminalInput(app);
                if (app.dirty) {
                    app.dirty = false;
                    drawFrame(window, app);
                }
            }
            glfwSetWindowUserPointer(window, nullptr);
        }
    }  // GL objects and the terminal thread go while the context and GLFW live.

    // 4. Shut down in reverse order.
    glfwDestroyWindow(window);
    glfwTerminate();
    return exitCode;
}
