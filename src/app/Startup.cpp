#include "app/Startup.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>

#include "app/Help.h"
#include "app/Terminal.h"

namespace skel::app {

std::optional<int> parseArguments(int argc, char** argv, StartOptions& out) {
    std::string up = "y";
    CLI::App cli{
        "skeleton: view, pose and play a hierarchical skeleton (.skel, .bvh, .gltf or .glb) in "
        "a window.\n\n" +
        std::string(kControlsHelp)};
    std::vector<std::string> files;
    cli.add_option("FILE", files,
                   "Skeleton (.skel) or motion (.bvh, .gltf, .glb) files, each a character; "
                   "without any the terminal asks (Enter: the built-in figure)");
    cli.add_flag("--builtin", out.builtin,
                 "Show the built-in 13-joint human figure without asking");
    cli.add_option("--pose", out.posePath, "Pose file (.pose) to apply at start");
    cli.add_option("--limits", out.limitsPath,
                   "Joint limits (.limits: joint axis min max) that IK drags keep to");
    cli.add_option("--up", up, "The figure's up axis: y (default) or z")
        ->check(CLI::IsMember({"y", "z"}));
    cli.add_option("--screenshot-dir", out.settings.screenshotDir, "Folder for screenshots ('s')")
        ->capture_default_str();
    // A glTF FILE's choices, as skeleton-cli's (docs/formats.md, "glTF").
    cli.add_option("--skin", out.gltf.skin,
                   "glTF: the skin whose joints are the skeleton, from 0 (default: the first the "
                   "animation moves)")
        ->check(CLI::NonNegativeNumber);
    cli.add_option("--animation", out.gltf.animation,
                   "glTF: the animation, by index from 0 or by name (default: the first)");
    cli.add_option("--rate", out.gltf.rate,
                   "glTF: frames per second when the keys are not evenly spaced (default 30)")
        ->check(CLI::Range(1e-3, kGltfMaxRate));
    cli.add_flag("--frame-stats", out.frameStats,
                 "At exit, print how long the window's frames took to draw (mean, median)");
    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return cli.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "skeleton: error: " << e.what() << "\nRun 'skeleton --help' for usage.\n";
        return 2;
    }
    if (!files.empty()) {
        out.skelPath = files.front();
        out.morePaths.assign(files.begin() + 1, files.end());
    }
    out.settings.zUp = up == "z";
    out.settings.traceUi = std::getenv("SKELETON_TRACE_UI") != nullptr;
    return std::nullopt;
}

bool openAtStart(StartOptions& start, Session& session) {
    bool opened =
        start.builtin || start.skelPath.empty() || session.openSkeleton(start.skelPath, start.gltf);
    // With several files, the first that opens is the first character.
    while (!opened && !start.morePaths.empty()) {
        std::cerr << session.message() << '\n';
        start.failed.push_back(session.message());
        start.skelPath = start.morePaths.front();
        start.morePaths.erase(start.morePaths.begin());
        opened = session.openSkeleton(start.skelPath, start.gltf);
    }
    if (start.builtin) {
        openBuiltin(session);
    } else if (start.skelPath.empty()) {
        askForSkeleton(session);
    } else if (!opened) {
        std::cerr << session.message() << '\n';
        if (!::isatty(STDIN_FILENO)) {
            return false;
        }
        askForSkeleton(session);
    }
    if (!start.limitsPath.empty() && !session.openLimits(start.limitsPath)) {
        std::cerr << session.message() << '\n';
        return false;
    }
    if (!start.posePath.empty() && !session.openPose(start.posePath)) {
        std::cerr << session.message() << '\n';
        return false;
    }
    return true;
}

}  // namespace skel::app
