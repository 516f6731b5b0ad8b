// `skeleton-cli stats FILE`: the numbers of docs/stats.md for a clip, as
// text or (--json) as JSON. A row of the table of commands (Commands.h);
// its options are checked as text before the file is read, and the names
// in --feet once it is: a bad value is a usage error naming it.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace skel::cli {

struct Args;

// stats' own options as typed (--up is the moment's, MomentText::up).
struct StatsText {
    std::string ground;         // --ground H
    std::string feet;           // --feet NAMES, comma-separated
    std::string contactHeight;  // --contact-height H
    std::string skateSpeed;     // --skate-speed V
    bool json = false;          // --json
};

void declareStats(CLI::App& command, Args& args);
int runStats(const Args& args);

}  // namespace skel::cli
