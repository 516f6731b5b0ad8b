// skeleton: the interactive viewer. Loads a .skel or .bvh file (or the
// built-in human figure), shows it in a GLFW window with a Dear ImGui panel,
// and lets you pose and play it: sliders, clicking and dragging joints, the
// terminal's 'c' prompt, pose files, undo and redo.
//
// Reads like Dear ImGui's example_glfw_opengl3: parse the arguments and open
// the model, create the window, the App and Dear ImGui, then one straight
// loop (wait for events -> update -> new frame -> build the UI -> render ->
// swap), then shut down in reverse order. App.h says what each step does.
#include <imgui.h>

#include <iostream>
#include <memory>
#include <string>

#include "app/App.h"
#include "app/GlfwWindow.h"
#include "app/Startup.h"

int main(int argc, char** argv) {
    using namespace skel::app;
    StartOptions start;
    if (const std::optional<int> status = parseArguments(argc, argv, start)) {
        return *status;  // --help, or a usage error.
    }
    Session session;
    if (!openAtStart(start, session)) {
        return 1;
    }

    GLFWwindow* window = openWindow(windowTitle(session.model()));
    if (!window) {
        return 1;
    }
    std::string error;
    std::unique_ptr<App> app = App::create(
        std::move(session), start.settings, [] { glfwPostEmptyEvent(); }, &error);
    if (!app) {
        std::cerr << "skeleton: " << error << '\n';
        closeWindow(window);
        return 1;
    }
    attachUi(window, *app);
    app->addCharacters(start.morePaths, start.gltf, start.failed);

    // Paused, the loop sleeps until something happens: an input event, a
    // terminal line (the reader posts an empty event) or a frame the last
    // one asked for. Playing, it draws as often as frames are due, and the
    // clip moves with the wall clock however long a frame takes.
    while (!app->quitting()) {
        waitForEvents(*app);
        app->update(glfwGetTime());
        if (app->frameDue() && newFrame(window, *app)) {
            app->buildUi();
            ImGui::Render();
            if (app->render()) {
                present(window, *app);
            }
        }
        showTitle(window, *app);
        app->sayNewMessage();
    }
    if (start.frameStats) {
        app->printFrameStats();
    }

    detachUi(window);
    app.reset();  // GL objects and the terminal's thread go while the context lives.
    closeWindow(window);
    return 0;
}
