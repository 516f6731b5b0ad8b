// `skeleton-cli compare A B`: how far apart two clips are (Compare.h), as
// text or (--json) as JSON. A row of the table of commands (Commands.h).
// Its options are checked as text before the files are read, --joints'
// names once A is: a bad value is a usage error naming it. Skeletons that
// cannot be matched are bad input (exit 1), the message naming the first
// joint that differs.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace skel::cli {

struct Args;

// compare's own options as typed.
struct CompareText {
    std::string a;               // A
    std::string b;               // B
    std::string align = "none";  // --align none|root|first
    std::string joints;          // --joints NAMES, comma-separated joints of A
    bool json = false;           // --json
};

void declareCompare(CLI::App& command, Args& args);
int runCompare(const Args& args);

}  // namespace skel::cli
