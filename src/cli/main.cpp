// skeleton-cli: check, dump, render, convert, mirror and measure skeletons (.skel, BVH) from the
// shell.
//
// Exit status: 0 success; 1 bad input, reported as FILE[:LINE[:COL]]: error:
// WHAT; 2 bad usage, reported on one line as skeleton-cli: error: WHAT.
//
// main() declares the table of commands (Commands.h) to CLI11, which splits
// the words; a parse error becomes one usage line (Usage.h), and otherwise
// the command entered checks its options as text and runs.
#include <CLI/CLI.hpp>
#include <csignal>

#include "cli/Commands.h"
#include "cli/Usage.h"

int main(int argc, char** argv) {
    CLI::App app{
        "skeleton-cli: check, dump, render, convert, mirror, compare and measure hierarchical "
        "skeletons and their motion (.skel, BVH and glTF files)."};
    app.require_subcommand(1);
    // A write past the file size limit (ulimit -f) fails (EFBIG) and its
    // writer removes the temporary file, where SIGXFSZ would end the process
    // and leave it.
    std::signal(SIGXFSZ, SIG_IGN);
    skel::cli::Args args;
    for (const skel::cli::Command& command : skel::cli::commands()) {
        command.declare(*app.add_subcommand(command.name, command.help), args);
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return skel::cli::usageError(skel::cli::usageMessage(e, app, argc, argv),
                                     skel::cli::commandName(app));
    }
    const std::string entered = skel::cli::commandName(app);
    for (const skel::cli::Command& command : skel::cli::commands()) {
        if (entered == command.name) {
            return command.run(args);
        }
    }
    return skel::cli::kExitUsage;  // CLI11 requires one of the commands.
}
