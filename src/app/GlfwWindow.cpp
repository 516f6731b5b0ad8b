#include "app/GlfwWindow.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <iostream>
#include <vector>

namespace skel::app {

namespace {

// The panel beside an 800 x 600 view: the view is the size skeleton-cli
// renders by default.
constexpr int kWindowWidth = 800 + static_cast<int>(Panel::kWidth);
constexpr int kWindowHeight = 600;

const char* const kHeadlessHint =
    "To render without a display use: skeleton-cli render FILE.skel -o out.png\n";

App& appOf(GLFWwindow* window) {
    return *static_cast<App*>(glfwGetWindowUserPointer(window));
}

// The window's size now, for the layout.
void measure(GLFWwindow* window, App& app) {
    int w = 0, h = 0, fw = 0, fh = 0;
    glfwGetWindowSize(window, &w, &h);
    glfwGetFramebufferSize(window, &fw, &fh);
    app.resize(glm::vec2(w, h), glm::ivec2(fw, fh));
}

Key keyOf(int key) {
    switch (key) {
        case GLFW_KEY_ESCAPE:
            return Key::kEscape;
        case GLFW_KEY_ENTER:
        case GLFW_KEY_KP_ENTER:
            return Key::kEnter;
        case GLFW_KEY_SPACE:
            return Key::kSpace;
        case GLFW_KEY_LEFT:
            return Key::kLeft;
        case GLFW_KEY_RIGHT:
            return Key::kRight;
        case GLFW_KEY_HOME:
            return Key::kHome;
        case GLFW_KEY_END:
            return Key::kEnd;
        case GLFW_KEY_0:
            return Key::k0;
        case GLFW_KEY_1:
        case GLFW_KEY_KP_1:
            return Key::k1;
        case GLFW_KEY_3:
        case GLFW_KEY_KP_3:
            return Key::k3;
        case GLFW_KEY_5:
        case GLFW_KEY_KP_5:
            return Key::k5;
        case GLFW_KEY_7:
        case GLFW_KEY_KP_7:
            return Key::k7;
        case GLFW_KEY_C:
            return Key::kC;
        case GLFW_KEY_F:
            return Key::kF;
        case GLFW_KEY_G:
            return Key::kG;
        case GLFW_KEY_H:
            return Key::kH;
        case GLFW_KEY_K:
            return Key::kK;
        case GLFW_KEY_M:
            return Key::kM;
        case GLFW_KEY_P:
            return Key::kP;
        case GLFW_KEY_R:
            return Key::kR;
        case GLFW_KEY_S:
            return Key::kS;
        case GLFW_KEY_V:
            return Key::kV;
        case GLFW_KEY_Y:
            return Key::kY;
        case GLFW_KEY_Z:
            return Key::kZ;
        default:
            return Key::kOther;
    }
}

Mods modsOf(int mods) {
    return Mods{(mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_CONTROL) != 0,
                (mods & GLFW_MOD_ALT) != 0};
}

void errorCallback(int code, const char* description) {
    std::cerr << "skeleton: GLFW error " << code << ": " << description << '\n';
}

void keyCallback(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
    const KeyEvent event = action == GLFW_PRESS    ? KeyEvent::kPress
                           : action == GLFW_REPEAT ? KeyEvent::kRepeat
                                                   : KeyEvent::kRelease;
    appOf(window).key(keyOf(key), event, modsOf(mods));
}

void mouseButtonCallback(GLFWwindow* window, int button, int action, int mods) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) {
        return;
    }
    measure(window, appOf(window));
    appOf(window).leftButton(action == GLFW_PRESS, modsOf(mods));
}

void cursorPositionCallback(GLFWwindow* window, double x, double y) {
    measure(window, appOf(window));
    appOf(window).cursorMoved(glm::vec2(x, y));
}

void scrollCallback(GLFWwindow* window, double /*dx*/, double dy) {
    const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                       glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    appOf(window).scrolled(dy, Mods{shift, false, false});
}

void dropCallback(GLFWwindow* window, int count, const char** paths) {
    appOf(window).openFiles(std::vector<std::string>(paths, paths + count));
}

// Esc's twin: the App decides whether the window closes.
void windowCloseCallback(GLFWwindow* window) {
    glfwSetWindowShouldClose(window, GLFW_FALSE);
    appOf(window).closeRequested();
}

// A character typed into a panel field, the window exposed, resized or
// entered: the panel shows it.
void charCallback(GLFWwindow* window, unsigned int /*codepoint*/) {
    appOf(window).touched();
}
void refreshCallback(GLFWwindow* window) {
    appOf(window).touched();
}
void cursorEnterCallback(GLFWwindow* window, int /*entered*/) {
    appOf(window).touched();
}
void framebufferSizeCallback(GLFWwindow* window, int, int) {
    appOf(window).touched();
}

}  // namespace

GLFWwindow* openWindow(const std::string& title) {
    glfwSetErrorCallback(errorCallback);
    if (!glfwInit()) {
        std::cerr << "skeleton: cannot open a window: no display is available (is DISPLAY set?).\n"
                  << kHeadlessHint;
        return nullptr;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);  // Frames are multisampled in the RenderTarget.
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    GLFWwindow* window =
        glfwCreateWindow(kWindowWidth, kWindowHeight, title.c_str(), nullptr, nullptr);
    if (!window) {
        std::cerr << "skeleton: cannot create an OpenGL 3.3 core window.\n" << kHeadlessHint;
        glfwTerminate();
        return nullptr;
    }
    glfwMakeContextCurrent(window);
    if (!gladLoadGL(glfwGetProcAddress)) {
        std::cerr << "skeleton: cannot load OpenGL 3.3 core entry points.\n";
        closeWindow(window);
        return nullptr;
    }
    glfwSwapInterval(1);
    return window;
}

void closeWindow(GLFWwindow* window) {
    glfwDestroyWindow(window);
    glfwTerminate();
}

void attachUi(GLFWwindow* window, App& app) {
    glfwSetWindowUserPointer(window, &app);
    glfwSetKeyCallback(window, keyCallback);
    glfwSetMouseButtonCallback(window, mouseButtonCallback);
    glfwSetCursorPosCallback(window, cursorPositionCallback);
    glfwSetScrollCallback(window, scrollCallback);
    glfwSetWindowRefreshCallback(window, refreshCallback);
    glfwSetFramebufferSizeCallback(window, framebufferSizeCallback);
    glfwSetDropCallback(window, dropCallback);
    glfwSetCharCallback(window, charCallback);
    glfwSetCursorEnterCallback(window, cursorEnterCallback);
    glfwSetWindowCloseCallback(window, windowCloseCallback);

    // Dear ImGui after our callbacks: its GLFW backend chains to them.
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsLight();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    double x = 0, y = 0;
    glfwGetCursorPos(window, &x, &y);
    app.setCursor(glm::vec2(x, y));
}

void detachUi(GLFWwindow* window) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwSetWindowUserPointer(window, nullptr);
}

void waitForEvents(const App& app) {
    const double seconds = app.sleepSeconds(glfwGetTime());
    if (seconds > 0.0) {
        glfwWaitEventsTimeout(seconds);
    } else {
        glfwPollEvents();
    }
}

bool newFrame(GLFWwindow* window, App& app) {
    measure(window, app);
    if (!app.beginFrame(glfwGetTime())) {
        return false;
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = std::max(io.DeltaTime, 1e-6f);  // Frames may follow within a clock tick.
    ImGui::NewFrame();
    return true;
}

void present(GLFWwindow* window, App& app) {
    glfwSwapBuffers(window);
    app.frameShown(glfwGetTime());
}

void showTitle(GLFWwindow* window, App& app) {
    if (const std::optional<std::string> title = app.takeNewTitle()) {
        glfwSetWindowTitle(window, title->c_str());
    }
}

}  // namespace skel::app
