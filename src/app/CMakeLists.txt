# skeleton: the window front end (GLFW). The view math and the terminal prompt
# are a library of their own, tested without a window.
find_package(glfw3 3.3 CONFIG REQUIRED)
find_package(Threads REQUIRED)

find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(skeleton_app_logic STATIC ViewControls.cpp PosePrompt.cpp StdinReader.cpp Picking.cpp
                                      JointDrag.cpp PoseHistory.cpp Session.cpp Cast.cpp SessionMotion.cpp Player.cpp Layout.cpp
                                      Framing.cpp Input.cpp FrameSchedule.cpp SaveName.cpp Ask.cpp KeyFocus.cpp)
target_include_directories(skeleton_app_logic PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skeleton_app_logic PUBLIC skeleton_render_math Threads::Threads)
skeleton_warnings(skeleton_app_logic)

# The window: the App, its GLFW edge and the Dear ImGui panel (Debian's libimgui.a,
# with its GLFW and OpenGL3 backends).
add_executable(skeleton main.cpp App.cpp AppView.cpp AppInput.cpp GlfwWindow.cpp Startup.cpp
                        Terminal.cpp Screenshot.cpp Panel.cpp MotionPanel.cpp AppRecord.cpp
                        Recorder.cpp RecordPanel.cpp AppPictures.cpp PicturesPanel.cpp AskPanel.cpp
                        AppCast.cpp CharactersPanel.cpp)
target_link_libraries(skeleton PRIVATE skeleton_app_logic skeleton::render skeleton_image
                                       skeleton_video glfw
                                       PkgConfig::IMGUI CLI11::CLI11 ${CMAKE_DL_LIBS})
skeleton_warnings(skeleton)
install(TARGETS skeleton RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
