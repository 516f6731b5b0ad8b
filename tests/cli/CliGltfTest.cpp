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
using skeltest::gltfPath;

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

// The Khronos samples of tests/data/gltf/: check's summary in glTF's terms
// (end joints, not End Sites), dump, and a picture.
TEST(CliGltf, TheKhronosSamplesCheckDumpAndRender) {
    const std::string simple = gltfPath("SimpleSkin.gltf");
    const std::string rigged = gltfPath("RiggedSimple.gltf");
    const CliRun check = cli("check " + simple + " " + rigged);
    ASSERT_EQ(check.status, 0) << check.err;
    EXPECT_EQ(check.out,
              simple +
                  ": 2 joints, 1 bone, depth 1, root joint 0 (node1); 12 channels, 12 frames of "
                  "0.5 s (2 fps), 5.5 s\n" +
                  simple +
                  ": glTF: 1 skin (#0 read); 1 animation (#0 5.5 s read); 1 end joint; frames at "
                  "the keys' own rate\n" +
                  simple + ": no mirror symmetry found\n" + rigged +
                  ": 2 joints, 1 bone, depth 1, root joint 0 (node2); 12 channels, 63 frames of "
                  "0.0333333 s (30 fps), 2.06667 s\n" +
                  rigged +
                  ": glTF: 1 skin (#0 'Armature' read); 1 animation (#0 2.04167 s read); 1 end "
                  "joint; frames at --rate (the keys are uneven)\n" +
                  rigged + ": no mirror symmetry found\n");
    const auto joints = nlohmann::json::parse(cli("dump " + rigged + " --frame 30").out)["joints"];
    ASSERT_EQ(joints.size(), 2u);
    EXPECT_EQ(joints[1]["name"], "node3");
    EXPECT_EQ(joints[1]["parent"], 0);
    EXPECT_NEAR(joints[0]["world"][13].get<double>(), -4.1803298, 1e-6);  // Under the z-up root.
    for (const std::string& file : {simple, rigged}) {
        const std::string png = skeltest::tmpPath("sample.png");
        const CliRun r = cli("render " + file + " --time 1.25 --size 160x120 -o " + png);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(skeltest::readAll(png).substr(0, 4), "\x89PNG") << file;
    }
}

// A scene and compare read their glTF files by --skin, --animation and
// --rate, as one file's commands do.
TEST(CliGltf, ScenesAndCompareTakeTheGltfChoices) {
    const std::string glb = skeltest::tmpPath("walk-scene.glb");
    ASSERT_EQ(cli("convert " + cmu() + " -o " + glb).status, 0);
    const std::string png = skeltest::tmpPath("scene.png");
    EXPECT_TRUE(isInputError(
        cli("render " + glb + " " + cmu() + " --animation 1 -o " + png),
        glb + ": error: --animation 1 is out of range: the file has 1 animation (0..0)\n"));
    EXPECT_EQ(cli("render " + glb + " " + cmu() + " --animation motion -o " + png).status, 0);
    EXPECT_TRUE(isInputError(cli("compare " + cmu() + " " + glb + " --animation walk"),
                             glb + ": error: no animation is named 'walk' (the file's: "
                                   "'motion')\n"));
    const CliRun same = cli("compare " + glb + " " + cmu() + " --animation 0 --json");
    ASSERT_EQ(same.status, 0) << same.err;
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
    // The copies of the Khronos samples are intact: no errors (accessors'
    // min and max checked against the data); the warnings are the originals'.
    const std::string simple = gltfPath("SimpleSkin.gltf");
    const std::string rigged = gltfPath("RiggedSimple.gltf");
    const std::string box = gltfPath("BoxAnimated.gltf");
    files += " " + simple + " " + rigged + " " + box;
    const std::string zeroWeight =
        "warning ACCESSOR_JOINTS_USED_ZERO_WEIGHT /meshes/0/primitives/0/attributes/JOINTS_0: "
        "Joints accessor element at index ";
    expected += simple + ": errors 0 warnings 2 infos 0 hints 1\n" + zeroWeight +
                "1 (component index 1) is used with zero weight but has non-zero value (1).\n" +
                zeroWeight +
                "5 (component index 1) is used with zero weight but has non-zero value (1).\n" +
                rigged + ": errors 0 warnings 1 infos 0 hints 0\n" +
                "warning NODE_SKINNED_MESH_NON_ROOT /nodes/1: Node with a skinned mesh is not "
                "root. Parent transforms will not affect a skinned mesh.\n" +
                box + ": errors 0 warnings 0 infos 0 hints 0\n";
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
// The Khronos samples in three.js: every bone where dump puts its joint, at
// the files' own times (three.js's time 0 is the file's, ours its first key).
// The animations turn the last joints only, so this checks the rest
// transforms: a z-up matrix root, a node between, a scale.
TEST(CliGltf, ThreeJsPutsTheSamplesBonesWhereDumpDoes) {
    const std::pair<std::string, double> files[] = {{"SimpleSkin.gltf", 0.0},
                                                    {"RiggedSimple.gltf", 0.04166661947965622}};
    for (const auto& [name, firstKey] : files) {
        const std::string file = gltfPath(name);
        const double times[] = {0.0, 0.75, 1.5};
        std::string args;
        for (const double t : times) {
            args += " " + std::to_string(t + firstKey);
        }
        const CliRun three = shell(std::string(SKELETON_NODE) + " " + SKELETON_THREE_GLTF_SCRIPT +
                                   " " + SKELETON_THREE_DIR + " " + file + args);
        ASSERT_EQ(three.status, 0) << three.err;
        std::istringstream lines(three.out);
        for (const double t : times) {
            const CliRun dump = cli("dump " + file + " --time " + std::to_string(t));
            ASSERT_EQ(dump.status, 0) << dump.err;
            const nlohmann::json parsed = nlohmann::json::parse(dump.out);
            for (const auto& joint : parsed["joints"]) {
                std::string line;
                ASSERT_TRUE(std::getline(lines, line)) << name << " " << t;
                std::istringstream words(line.substr(line.find(' ')));  // Unnamed bones: "".
                double x, y, z;
                ASSERT_TRUE(words >> x >> y >> z) << line;
                const auto& w = joint["world"];
                EXPECT_NEAR(x, w[12].get<double>(), 1e-5) << name << " " << t << " " << line;
                EXPECT_NEAR(y, w[13].get<double>(), 1e-5) << name << " " << t << " " << line;
                EXPECT_NEAR(z, w[14].get<double>(), 1e-5) << name << " " << t << " " << line;
            }
        }
    }
}
#endif
