# skeleton-cli: the command-line front end (check, dump, render, convert, mirror).
# dump's JSON writer is a library of its own, for its unit test.
add_library(skeleton_cli_json STATIC JsonDump.cpp)
target_include_directories(skeleton_cli_json PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skeleton_cli_json PUBLIC skeleton::core PRIVATE nlohmann_json::nlohmann_json)
skeleton_warnings(skeleton_cli_json)
add_executable(skeleton-cli main.cpp Commands.cpp Inputs.cpp Usage.cpp Options.cpp FrameWriter.cpp)
target_include_directories(skeleton-cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)  # FrameWriter's thread.
target_link_libraries(skeleton-cli PRIVATE skeleton_cli_json skeleton_headless skeleton::core
                                           CLI11::CLI11 Threads::Threads)
skeleton_warnings(skeleton-cli)
install(TARGETS skeleton-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
