// GlfwWindow: the platform edge of the viewer - the GLFW window and its GL
// context, Dear ImGui's GLFW and OpenGL3 backends, and thin callbacks that
// translate GLFW's key, button and modifier codes into Input.h's and hand
// them to the App. Nothing here decides what an input does.
#pragma once

#include <string>

// clang-format off
#include "render/Gl.h"  // glad before GLFW, which then includes no GL header
#include <GLFW/glfw3.h>
// clang-format on

#include "app/App.h"

namespace skel::app {

// Opens the window (panel beside an 800 x 600 view) with a current GL 3.3
// core context whose entry points are loaded. Null, with the reason and the
// headless alternative said on stderr, when it cannot.
GLFWwindow* openWindow(const std::string& title);
void closeWindow(GLFWwindow* window);

// Connects the window's events to `app`, then starts Dear ImGui (whose GLFW
// backend chains to those callbacks); detachUi undoes both.
void attachUi(GLFWwindow* window, App& app);
void detachUi(GLFWwindow* window);

// Sleeps until an event, a terminal line or the next frame that is due.
void waitForEvents(const App& app);
// Starts one Dear ImGui frame for the window's size now; false (and no
// frame) when the window is minimised.
bool newFrame(GLFWwindow* window, App& app);
// Shows the frame drawn (swaps) and tells the app.
void present(GLFWwindow* window, App& app);
// After each turn of the loop: a renamed window's title.
void showTitle(GLFWwindow* window, App& app);

}  // namespace skel::app
