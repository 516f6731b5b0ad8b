// skeleton-cli: check, dump and render .skel files from the shell.
//
// Exit status: 0 success; 1 bad input, reported as FILE[:LINE[:COL]]: error:
// WHAT; 2 bad usage, reported on one line as skeleton-cli: error: WHAT.
//
// main() declares the commands and their options (CLI11 splits the words),
// each command's options are checked here as text (Options.h's table of
// ranges), and then one function per command runs it. A new command is one
// more add_subcommand block in main() and one more run function.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <regex>
#include <string>

#include "cli/JsonDump.h"
#include "cli/Options.h"
#include "headless/OffscreenRender.h"
#include "image/Image.h"
#include "skeleton/DefaultSkeleton.h"
#include "skeleton/Files.h"
#include "skeleton/SkeletalModel.h"

namespace {

constexpr int kExitInput = 1;
constexpr int kExitUsage = 2;

// Prints a usage error on one line, pointing to the command's help.
int usageError(const std::string& what, const std::string& command) {
    std::cerr << "skeleton-cli: error: " << what << " (see 'skeleton-cli "
              << (command.empty() ? "" : command + " ") << "--help')\n";
    return kExitUsage;
}

// What a command reads: a skeleton (empty: the built-in figure) and an
// optional pose, either of which may be "-" for standard input.
struct Inputs {
    std::string skelPath;
    std::string posePath;
};

// Usage errors of the input paths, or an empty string.
std::string checkInputs(const Inputs& in) {
    if (in.skelPath == "-" && in.posePath == "-") {
        return "FILE and --pose cannot both be '-': standard input can be read once";
    }
    return "";
}

// Reads the skeleton and the pose into `model`, which then has its matrices.
// Prints the error and returns false when either fails.
bool loadInputs(const Inputs& in, SkeletalModel& model) {
    skel::Diagnostic diag;
    bool ok = true;
    if (in.skelPath.empty()) {
        ok = model.loadSkeletonFromText(skel::defaultSkeletonText(), skel::kDefaultSkeletonName,
                                        &diag);
    } else {
        std::string text;  // Freed once the model is built.
        ok = skel::readTextFile(in.skelPath, skel::kMaxFileBytes, text, diag) &&
             model.loadSkeletonFromText(text, skel::inputName(in.skelPath), &diag);
    }
    if (ok && !in.posePath.empty()) {
        std::string text;
        ok = skel::readTextFile(in.posePath, skel::kMaxPoseFileBytes, text, diag) &&
             model.loadPoseFromText(text, skel::inputName(in.posePath), &diag);
    }
    if (!ok) {
        std::cerr << diag.str() << '\n';
    }
    return ok;
}

// "1 joint", "2 joints", "0 bones".
std::string counted(std::size_t n, const char* noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

int runCheck(const Inputs& in) {
    SkeletalModel model;
    if (!loadInputs(in, model)) {
        return kExitInput;
    }
    std::cout << model.sourceName() << ": " << counted(model.jointCount(), "joint") << ", "
              << counted(model.boneCount(), "bone") << ", depth " << model.maxDepth()
              << ", root joint " << model.rootIndex() << '\n';
    return 0;
}

int runDump(const Inputs& in) {
    SkeletalModel model;
    if (!loadInputs(in, model)) {
        return kExitInput;
    }
    model.computeTransforms();  // A pose or a load may already have.
    if (!skel::cli::dumpJson(model, stdout)) {
        std::cerr << skel::kStdoutName << ": error: cannot write: " << std::strerror(errno) << '\n';
        return kExitInput;
    }
    return 0;
}

int runRender(const Inputs& in, const std::string& output,
              const skel::cli::RenderSettings& settings) {
    SkeletalModel model;
    if (!loadInputs(in, model)) {
        return kExitInput;
    }
    model.computeTransforms();
    std::string error;
    skel::headless::OffscreenRenderer renderer;
    if (!renderer.init(&error)) {
        std::cerr << "skeleton-cli: error: " << error << '\n';
        return kExitInput;
    }
    const int maxSize = renderer.maxImageSize();
    if (settings.width > maxSize || settings.height > maxSize) {
        return usageError(skel::cli::sizeError(settings.sizeText, maxSize), "render");
    }
    skel::Image image;
    if (!renderer.render(model, settings.view, settings.width, settings.height,
                         skel::render::Style{}, image, &error)) {
        std::cerr << "skeleton-cli: error: " << error << '\n';
        return kExitInput;
    }
    skel::Diagnostic diag;
    if (!skel::writePng(output, image, diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    if (!skel::isStandardOutput(output)) {  // The PNG itself went there.
        std::cout << output << '\n';
    }
    return 0;
}

// CLI11's message on one line, in this program's words where they differ.
std::string parseErrorText(const CLI::ParseError& e, int argc, char** argv) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    while (!what.empty() && what.back() == ' ') {
        what.pop_back();
    }
    if (what.rfind("A subcommand is required", 0) == 0) {
        if (argc > 1 && argv[1][0] != '-') {
            return std::string("unknown command '") + argv[1] + "': expected check, dump or render";
        }
        return "a command is required: check, dump or render";
    }
    // "--pose: 1 required TEXT missing"
    static const std::regex missing("^(\\S+): [0-9]+ required \\S+ missing$");
    std::smatch m;
    if (std::regex_match(what, m, missing)) {
        return m[1].str() + " needs a value";
    }
    // "The following argument(s) was (were) not expected: --bogus"
    static const std::regex unexpected("^The following arguments? (was|were) not expected: (.*)$");
    if (std::regex_match(what, m, unexpected)) {
        return "unexpected argument" + std::string(m[1] == "were" ? "s" : "") + " '" + m[2].str() +
               "'";
    }
    if (!what.empty()) {
        what[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(what[0])));
    }
    return what;
}

// The name of the command CLI11 was parsing when it failed ("" for none).
std::string failingCommand(const CLI::App& app) {
    for (const CLI::App* sub : app.get_subcommands()) {
        return sub->get_name();
    }
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"skeleton-cli: check, dump and render hierarchical skeletons (.skel files)."};
    app.require_subcommand(1);
    const std::string fileHelp =
        "Skeleton file, or - for standard input (default: the built-in 13-joint human figure)";
    const std::string poseHelp = "Pose file (.pose) to apply first, or - for standard input";

    Inputs inputs;
    CLI::App* check = app.add_subcommand("check", "Validate a .skel file and print a summary line");
    check->add_option("FILE", inputs.skelPath, fileHelp);

    CLI::App* dump = app.add_subcommand(
        "dump", "Print every joint's and bone's world matrix as JSON (column-major)");
    dump->add_option("FILE", inputs.skelPath, fileHelp);
    dump->add_option("--pose", inputs.posePath, poseHelp);

    std::string output;
    skel::cli::RenderText renderText;
    CLI::App* render = app.add_subcommand(
        "render", "Render to a PNG headless (OSMesa, no display needed); prints the PNG's path");
    render->add_option("FILE", inputs.skelPath, fileHelp);
    render->add_option("-o,--output", output, "PNG file to write, or - for standard output")
        ->required();
    render->add_option("--pose", inputs.posePath, poseHelp);
    render->add_option("--size", renderText.size, skel::cli::kSizeHelp)->capture_default_str();
    render->add_option("--rotate", renderText.rotate, skel::cli::kRotateHelp)
        ->capture_default_str();
    render->add_option("--zoom", renderText.zoom, skel::cli::kZoomHelp)->capture_default_str();
    render->add_option("--pan", renderText.pan, skel::cli::kPanHelp)->capture_default_str();

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return usageError(parseErrorText(e, argc, argv), failingCommand(app));
    }

    const CLI::App* command = app.get_subcommands().front();
    if (const std::string why = checkInputs(inputs); !why.empty()) {
        return usageError(why, command->get_name());
    }
    if (command == check) {
        return runCheck(inputs);
    }
    if (command == dump) {
        return runDump(inputs);
    }
    skel::cli::RenderSettings settings;
    if (const std::string why = skel::cli::parseRender(renderText, settings); !why.empty()) {
        return usageError(why, "render");
    }
    if (output.empty()) {
        return usageError("--output is empty: give a file name, or - for standard output",
                          "render");
    }
    if (skel::isStandardOutput(output) && ::isatty(STDOUT_FILENO)) {
        return usageError("will not write a PNG to a terminal: redirect standard output", "render");
    }
    return runRender(inputs, output, settings);
}
