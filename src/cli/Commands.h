// skeleton-cli's commands as a table: each declares its options on its CLI11
// subcommand, then runs from what was typed and returns the exit status
// (0, kExitInput or kExitUsage, having printed the error). A new command is
// one more row and its two functions.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli/ClipOptions.h"
#include "cli/CompareCommand.h"
#include "cli/EachRender.h"
#include "cli/Inputs.h"
#include "cli/Options.h"
#include "cli/PictureOptions.h"
#include "cli/StatsCommand.h"

namespace skel::cli {

// Every option as typed (CLI11 only splits the words); each command declares
// the ones it takes and checks them when it runs.
struct Args {
    Inputs inputs;              // FILE, --pose
    MomentText moment;          // --frame, --time, --frames, --up
    RenderText render;          // --size, --rotate, --zoom, --pan
    VideoText video;            // --fps, --time-range, --quality
    std::string output;         // -o, --output
    std::string mode = "flip";  // mirror --mode
    StatsText stats;            // stats' options
    ClipText clip;              // convert --range, --reverse, --fps
    EachText each;              // render --each, --video
    PictureText picture;        // render's --ground, --strobe, --trail, --contacts
    CompareText compare;        // compare's files and options

    // check's and render's FILE...: several make a scene (render --layout).
    std::vector<std::string> files;
    std::string layout = "overlay";
    std::string colours;  // render --colours, one per file
};

struct Command {
    const char* name;
    const char* help;
    void (*declare)(CLI::App& command, Args& args);
    int (*run)(const Args& args);
};

// A glTF FILE's choices, --skin, --animation and --rate, into args.inputs.gltf
// (every command that reads a FILE declares them).
void addGltfOptions(CLI::App& command, Args& args);

// check, dump, render, convert, mirror, stats and compare, in the order --help
// lists them.
const std::vector<Command>& commands();

}  // namespace skel::cli
