// Startup: the viewer's command line, and opening what it names before the
// window opens.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/App.h"
#include "skeleton/formats/GltfFile.h"

namespace skel::app {

struct StartOptions {
    std::string skelPath;                // Empty: ask on the terminal.
    std::vector<std::string> morePaths;  // The files after the first: more characters.
    std::vector<std::string> failed;     // Why each file openAtStart skipped did not open.
    std::string posePath;
    std::string limitsPath;  // --limits: IK limits (.limits) for the figure.
    bool builtin = false;
    bool frameStats = false;
    GltfOptions gltf;  // --skin, --animation, --rate: for the FILEs (not for files dropped later).
    AppSettings settings;
};

// Parses the command line into `out`. Returns the exit status when the
// program is to end now: 0 after --help, 2 after a usage error (said on
// stderr); nothing when it is to go on.
std::optional<int> parseArguments(int argc, char** argv, StartOptions& out);

// Opens the skeleton (or asks for one) and applies the start pose. False
// when the program is to exit 1, the reason said on stderr: a file that
// fails without a terminal to ask for another, or a start pose that fails.
// With several files, one that fails is said and the next is tried first
// (taken out of morePaths): the window opens if any opens.
bool openAtStart(StartOptions& start, Session& session);

}  // namespace skel::app
