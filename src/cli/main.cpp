// skeleton-cli: check, dump (and later render) .skel files from the shell.
//
// Exit status: 0 success, 1 bad input (the message names the file and line),
// 2 bad usage (CLI11 prints the usage).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "skeleton/DefaultSkeleton.h"
#include "skeleton/SkeletalModel.h"

namespace {

constexpr int kExitInput = 1;
constexpr int kExitUsage = 2;

// Loads FILE (or the built-in figure when FILE is empty) and an optional pose.
// Prints the error and returns false when either fails.
bool loadInputs(const std::string& skelPath, const std::string& posePath, SkeletalModel& model) {
    skel::Diagnostic diag;
    const bool ok = skelPath.empty() ? model.loadSkeletonFromText(skel::defaultSkeletonText(),
                                                                  skel::kDefaultSkeletonName, &diag)
                                     : model.loadSkeleton(skelPath.c_str(), &diag);
    if (ok && (posePath.empty() || model.loadPose(posePath.c_str(), &diag))) {
        return true;
    }
    std::cerr << diag.str() << '\n';
    return false;
}

// A float as a JSON number whose text is the float's shortest round-trip form.
nlohmann::ordered_json number(float f) {
    return std::stod(skel::shortestFloat(f));
}

nlohmann::ordered_json matrixJson(const glm::mat4& m) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            a.push_back(number(m[c][r]));
        }
    }
    return a;
}

int runCheck(const std::string& skelPath) {
    SkeletalModel model;
    if (!loadInputs(skelPath, "", model)) {
        return kExitInput;
    }
    std::cout << model.sourceName() << ": " << model.jointCount() << " joints, "
              << model.boneCount() << " bones, depth " << model.maxDepth() << ", root joint "
              << model.rootIndex() << '\n';
    return 0;
}

int runDump(const std::string& skelPath, const std::string& posePath) {
    SkeletalModel model;
    if (!loadInputs(skelPath, posePath, model)) {
        return kExitInput;
    }
    nlohmann::ordered_json joints = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < model.jointCount(); ++i) {
        joints.push_back({{"index", i},
                          {"parent", model.parent(static_cast<int>(i))},
                          {"world", matrixJson(model.jointMatList[i])}});
    }
    nlohmann::ordered_json bones = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < model.boneCount(); ++k) {
        const int child = model.boneChild(k);
        bones.push_back({{"parent", model.parent(child)},
                         {"child", child},
                         {"world", matrixJson(model.boneMatList[k])}});
    }
    std::cout << nlohmann::ordered_json{{"joints", joints}, {"bones", bones}}.dump() << '\n';
    return std::cout.good() ? 0 : kExitInput;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"skeleton-cli: check and dump hierarchical skeletons (.skel files)."};
    app.require_subcommand(1);
    app.failure_message(CLI::FailureMessage::help);
    const std::string fileHelp = "Skeleton file (default: the built-in 13-joint human figure)";

    std::string skelPath;
    std::string posePath;

    CLI::App* check = app.add_subcommand("check", "Validate a .skel file and print a summary line");
    check->add_option("FILE", skelPath, fileHelp);

    CLI::App* dump = app.add_subcommand(
        "dump", "Print every joint's and bone's world matrix as JSON (column-major)");
    dump->add_option("FILE", skelPath, fileHelp);
    dump->add_option("--pose", posePath, "Pose file (.pose) to apply first");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : kExitUsage;
    }
    if (check->parsed()) {
        return runCheck(skelPath);
    }
    return runDump(skelPath, posePath);
}
