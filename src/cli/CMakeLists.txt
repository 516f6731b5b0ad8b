# skeleton-cli: the command-line front end (check, dump, render, convert, mirror,
# stats); render writes videos through skeleton_video. What needs neither GL
# nor files (dump's JSON writer, the usage messages, stats' reports) is a
# library of its own, for its unit tests.
add_library(skeleton_cli_logic STATIC JsonDump.cpp Usage.cpp StatsReport.cpp ClipOptions.cpp
            CompareReport.cpp)
target_include_directories(skeleton_cli_logic PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skeleton_cli_logic PUBLIC skeleton::core CLI11::CLI11
                                         PRIVATE nlohmann_json::nlohmann_json)
skeleton_warnings(skeleton_cli_logic)
add_executable(skeleton-cli main.cpp Commands.cpp Inputs.cpp Options.cpp
               Interrupt.cpp Progress.cpp VideoPlan.cpp StatsCommand.cpp EachRender.cpp
               PictureOptions.cpp StrobeRender.cpp CompareCommand.cpp SceneRender.cpp)
target_include_directories(skeleton-cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skeleton-cli PRIVATE skeleton_cli_logic skeleton_headless skeleton_video
                                           skeleton::core CLI11::CLI11)
skeleton_warnings(skeleton-cli)
install(TARGETS skeleton-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
