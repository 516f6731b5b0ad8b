# skeleton: the window front end (GLFW). The view math and the terminal prompt
# are a library of their own, tested without a window.
find_package(glfw3 3.3 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_library(skeleton_app_logic STATIC ViewControls.cpp PosePrompt.cpp StdinReader.cpp)
target_include_directories(skeleton_app_logic PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skeleton_app_logic PUBLIC skeleton_render_math Threads::Threads)
skeleton_warnings(skeleton_app_logic)

add_executable(skeleton main.cpp)
target_link_libraries(skeleton PRIVATE skeleton_app_logic skeleton::render skeleton_image glfw
                                       CLI11::CLI11)
skeleton_warnings(skeleton)
install(TARGETS skeleton RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
