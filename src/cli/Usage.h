// How skeleton-cli reports bad usage: one line on standard error, exit 2.
//
// usageMessage words CLI11's errors in this program's voice from the error's
// type and what the parser holds (the command, its options' counts, the words
// left over), never from CLI11's English text.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace skel::cli {

inline constexpr int kExitInput = 1;  // bad input: FILE[:LINE[:COL]]: error: WHAT
inline constexpr int kExitUsage = 2;  // bad usage: one line, below

// Prints "skeleton-cli: error: WHAT (see 'skeleton-cli COMMAND --help')" and
// returns kExitUsage (`command` empty: the program's own --help).
int usageError(const std::string& what, const std::string& command);

// The name of the command the parser entered ("" for none).
std::string commandName(const CLI::App& app);

// The message of a parse error `app` threw for these words (argv[0] first):
//   RequiredError   "a command is required: ...", "unknown command 'x': ...",
//                   "--output is required", "FILE is required";
//   ExtrasError     "unexpected argument 'x'", "unexpected arguments 'x y'",
//                   the words in the order given;
//   ArgumentMismatch "--pose needs a value", "--pose is given 2 times: give it
//                   once";
// and a line naming what kind of error it is for the kinds this program's
// options cannot raise (conversions, validators, options that need or exclude
// others).
std::string usageMessage(const CLI::ParseError& error, const CLI::App& app, int argc,
                         const char* const* argv);

}  // namespace skel::cli
