// skeleton-cli convert to glTF: the format by extension, atomic writes and
// refusals; then interop: the Khronos glTF Validator finds nothing to report
// in what convert writes, and three.js's GLTFLoader and AnimationMixer play
// the CMU walk with every bone where dump puts its joint. (scripts/test.sh
// installs both from npm outside the source tree.)
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "CliRun.h"

using skeltest::bvhPath;

namespace {

std::string cmu() {
    return bvhPath("cmu_01_01_zyx.bvh");
}

}  // namespace

TEST(CliGltf, ConvertWritesGlbOrGltfByTheExtension) {
    const std::string glb = skeltest::tmpPath("walk.GLB");
    const CliRun r = cli("convert " + cmu() + " -o " + glb);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, glb + "\n");
    EXPECT_EQ(skeltest::readAll(glb).substr(0, 4), "glTF");

    const std::string gltf = skeltest::tmpPath("walk.gltf");
    ASSERT_EQ(cli("convert " + cmu() + " -o " + gltf).status, 0);
    const auto json = nlohmann::json::parse(skeltest::readAll(gltf));
    EXPECT_EQ(json["asset"]["version"], "2.0");
    EXPECT_EQ(json["nodes"][0]["name"], "Hips");
    EXPECT_EQ(json["buffers"][0]["uri"].get<std::string>().rfind("data:", 0), 0u);
    EXPECT_EQ(json["animations"][0]["samplers"].size(), 32u);  // Hips' two and 30 rotations.
}

// A model that cannot be written leaves the old file as it was.
TEST(CliGltf, ARefusedModelLeavesTheOldFile) {
    std::string text = skeltest::readAll(cmu());
    text.replace(text.find("LHipJoint"), 9, "LHip\xffJoint");
    const std::string bad = skeltest::writeTmp("bad.bvh", text);
    const std::string out = skeltest::writeTmp("old.glb", "old");
    EXPECT_TRUE(
        isInputError(cli("convert " + bad + " -o " + out),
                     out + ": error: joint 1's name is not UTF-8, which glTF's JSON needs\n"));
    EXPECT_EQ(skeltest::readAll(out), "old");
}

#ifdef SKELETON_GLTF_VALIDATOR_DIR
TEST(CliGltf, TheKhronosValidatorReportsNothing) {
    const std::pair<std::string, std::string> cases[] = {
        {cmu(), "cmu.glb"},
        {cmu(), "cmu.gltf"},
        {bvhPath("mixamo_colon_names_zyx.bvh"), "mixamo.glb"},
        {skeltest::dataPath("human.skel") + " --pose " +
             skeltest::dataPath("poses/human-wave.pose"),
         "human.glb"}};
    std::string files;
    std::string expected;
    for (const auto& [input, name] : cases) {
        const std::string out = skeltest::tmpPath(name);
        ASSERT_EQ(cli("convert " + input + " -o " + out).status, 0) << name;
        files += " " + out;
        expected += out + ": errors 0 warnings 0 infos 0 hints 0\n";
    }
    // One node for every file: the validator takes a second to load.
    const CliRun v = shell(std::string(SKELETON_NODE) + " " + SKELETON_GLTF_VALIDATE_SCRIPT + " " +
                           SKELETON_GLTF_VALIDATOR_DIR + files);
    ASSERT_EQ(v.status, 0) << v.err;
    EXPECT_EQ(v.out, expected);
}
#endif

#ifdef SKELETON_THREE_DIR
// At frames and at a time between frames, every bone of three.js's skeleton
// is where dump puts the joint of its name, within 1e-5 of the figure's size
// (26.6 units).
TEST(CliGltf, ThreeJsPlaysTheWalkWhereDumpPutsIt) {
    const std::string glb = skeltest::tmpPath("walk.glb");
    ASSERT_EQ(cli("convert " + cmu() + " -o " + glb).status, 0);
    const double frameTime = 0.0083333;  // The file's Frame Time.
    const std::pair<std::string, double> moments[] = {{"--frame 0", 0.0},
                                                      {"--frame 1000", 1000 * frameTime},
                                                      {"--frame 2751", 2751 * frameTime},
                                                      {"--time 12.34567", 12.34567}};
    std::string times;
    for (const auto& m : moments) {
        char buf[32];
        std::snprintf(buf, sizeof buf, " %.17g", m.second);
        times += buf;
    }
    const CliRun three = shell(std::string(SKELETON_NODE) + " " + SKELETON_THREE_GLTF_SCRIPT + " " +
                               SKELETON_THREE_DIR + " " + glb + times);
    ASSERT_EQ(three.status, 0) << three.err;
    std::istringstream lines(three.out);
    for (const auto& [moment, t] : moments) {
        const auto ours = nlohmann::json::parse(cli("dump " + cmu() + " " + moment).out)["joints"];
        for (const auto& joint : ours) {
            std::string name;
            double x, y, z;
            ASSERT_TRUE(lines >> name >> x >> y >> z) << moment;
            ASSERT_EQ(name, joint["name"]) << moment;
            const auto& w = joint["world"];
            EXPECT_NEAR(x, w[12].get<double>(), 2.7e-4) << moment << " " << name;
            EXPECT_NEAR(y, w[13].get<double>(), 2.7e-4) << moment << " " << name;
            EXPECT_NEAR(z, w[14].get<double>(), 2.7e-4) << moment << " " << name;
        }
    }
    std::string rest;
    EXPECT_FALSE(lines >> rest) << "more bones than joints";
}
#endif
