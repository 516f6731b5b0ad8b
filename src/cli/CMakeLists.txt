# skeleton-cli: the command-line front end (check, dump, render, convert, mirror).
add_executable(skeleton-cli main.cpp Options.cpp JsonDump.cpp FrameWriter.cpp)
target_include_directories(skeleton-cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)  # FrameWriter's thread.
target_link_libraries(skeleton-cli PRIVATE skeleton_headless skeleton::core CLI11::CLI11
                                           nlohmann_json::nlohmann_json Threads::Threads)
skeleton_warnings(skeleton-cli)
install(TARGETS skeleton-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
