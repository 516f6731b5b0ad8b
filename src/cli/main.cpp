// skeleton-cli: check, dump and render .skel files from the shell.
//
// Exit status: 0 success, 1 bad input (the message names the file and line),
// 2 bad usage (CLI11 prints the usage).
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "headless/OffscreenRender.h"
#include "image/Image.h"
#include "skeleton/DefaultSkeleton.h"
#include "skeleton/SkeletalModel.h"

namespace {

constexpr int kExitInput = 1;
constexpr int kExitUsage = 2;

// What a command needs of the model: check reads the tree alone, dump and
// render its matrices too.
enum class Needs { Tree, Matrices };

// Loads FILE (or the built-in figure when FILE is empty) and an optional pose,
// which computes the matrices; without one they are computed here if needed.
// Prints the error and returns false when either fails.
bool loadInputs(const std::string& skelPath, const std::string& posePath, Needs needs,
                SkeletalModel& model) {
    skel::Diagnostic diag;
    bool ok = skelPath.empty() ? model.loadSkeletonFromText(skel::defaultSkeletonText(),
                                                            skel::kDefaultSkeletonName, &diag)
                               : model.loadSkeleton(skelPath.c_str(), &diag);
    if (ok && !posePath.empty()) {
        ok = model.loadPose(posePath.c_str(), &diag);
    } else if (ok && needs == Needs::Matrices) {
        model.computeTransforms();
    }
    if (!ok) {
        std::cerr << diag.str() << '\n';
    }
    return ok;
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

// "1 joint", "2 joints", "0 bones".
std::string counted(std::size_t n, const char* noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

int runCheck(const std::string& skelPath) {
    SkeletalModel model;
    if (!loadInputs(skelPath, "", Needs::Tree, model)) {
        return kExitInput;
    }
    std::cout << model.sourceName() << ": " << counted(model.jointCount(), "joint") << ", "
              << counted(model.boneCount(), "bone") << ", depth " << model.maxDepth()
              << ", root joint " << model.rootIndex() << '\n';
    return 0;
}

int runDump(const std::string& skelPath, const std::string& posePath) {
    SkeletalModel model;
    if (!loadInputs(skelPath, posePath, Needs::Matrices, model)) {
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

struct RenderOptions {
    std::string output;
    std::string size = "800x600";
    std::vector<float> rotate{0.0f, 0.0f, 0.0f};
    std::vector<float> pan{0.0f, 0.0f};
    float zoom = 1.0f;
};

// "WxH" with both sides in 1..kMaxImageSize.
bool parseSize(const std::string& text, int& width, int& height) {
    const auto x = text.find('x');
    if (x == std::string::npos) {
        return false;
    }
    const char* end = text.data() + text.size();
    const auto w = std::from_chars(text.data(), text.data() + x, width);
    const auto h = std::from_chars(text.data() + x + 1, end, height);
    return w.ec == std::errc() && w.ptr == text.data() + x && h.ec == std::errc() && h.ptr == end &&
           width >= 1 && height >= 1 && width <= skel::headless::kMaxImageSize &&
           height <= skel::headless::kMaxImageSize;
}

int runRender(const std::string& skelPath, const std::string& posePath, const RenderOptions& o) {
    int width = 0, height = 0;
    if (!parseSize(o.size, width, height)) {
        std::cerr << "skeleton-cli: error: --size '" << o.size
                  << "' is invalid: expected WIDTHxHEIGHT, each 1.."
                  << skel::headless::kMaxImageSize << " (e.g. 800x600)\n";
        return kExitInput;
    }
    for (const float v : o.rotate) {
        if (!std::isfinite(v)) {
            std::cerr << "skeleton-cli: error: --rotate angles must be finite degrees\n";
            return kExitInput;
        }
    }
    if (!std::isfinite(o.pan[0]) || !std::isfinite(o.pan[1])) {
        std::cerr << "skeleton-cli: error: --pan must be two finite numbers\n";
        return kExitInput;
    }
    using skel::render::ViewState;
    if (!(o.zoom >= ViewState::kMinZoom && o.zoom <= ViewState::kMaxZoom)) {  // NaN fails too.
        std::cerr << "skeleton-cli: error: --zoom must be from " << ViewState::kMinZoom << " to "
                  << ViewState::kMaxZoom << ", as in the window\n";
        return kExitInput;
    }
    SkeletalModel model;
    if (!loadInputs(skelPath, posePath, Needs::Matrices, model)) {
        return kExitInput;
    }
    skel::render::ViewState view =
        skel::render::viewFromEuler(glm::vec3(o.rotate[0], o.rotate[1], o.rotate[2]), o.zoom);
    view.pan = glm::vec2(o.pan[0], o.pan[1]);

    std::string error;
    skel::headless::OffscreenRenderer renderer;
    skel::Image image;
    if (!renderer.init(&error) ||
        !renderer.render(model, view, width, height, skel::render::Style{}, image, &error)) {
        std::cerr << "skeleton-cli: error: " << error << '\n';
        return kExitInput;
    }
    skel::Diagnostic diag;
    if (!skel::writePng(o.output, image, diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    std::cout << o.output << '\n';
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"skeleton-cli: check, dump and render hierarchical skeletons (.skel files)."};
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

    RenderOptions renderOptions;
    CLI::App* render = app.add_subcommand(
        "render", "Render to a PNG headless (OSMesa, no display needed); prints the PNG's path");
    render->add_option("FILE", skelPath, fileHelp);
    render->add_option("-o,--output", renderOptions.output, "PNG file to write")->required();
    render->add_option("--pose", posePath, "Pose file (.pose) to apply first");
    render->add_option("--size", renderOptions.size, "Image size WIDTHxHEIGHT")
        ->capture_default_str();
    render
        ->add_option("--rotate", renderOptions.rotate,
                     "View rotation X,Y,Z in degrees about the root (R = Rz*Ry*Rx)")
        ->delimiter(',')
        ->expected(3);
    render->add_option("--pan", renderOptions.pan, "Screen-space translation X,Y in model units")
        ->delimiter(',')
        ->expected(2);
    render
        ->add_option("--zoom", renderOptions.zoom,
                     "Scale about the root, 0.02 to 50 (1 = as loaded)")
        ->capture_default_str();

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : kExitUsage;
    }
    if (check->parsed()) {
        return runCheck(skelPath);
    }
    if (dump->parsed()) {
        return runDump(skelPath, posePath);
    }
    return runRender(skelPath, posePath, renderOptions);
}
