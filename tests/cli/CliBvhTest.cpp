// skeleton-cli on BVH files: check's summary, frames and times, frame
// sequences, convert's round trips, and the errors of each.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "CliRun.h"
#include "GltfBuilder.h"
#include "image/Image.h"

using skeltest::bvhPath;

namespace {

// The joints of a dump, by name: name -> its world matrix as 16 numbers.
std::map<std::string, std::vector<double>> jointsByName(const std::string& json) {
    std::map<std::string, std::vector<double>> out;
    const nlohmann::json dump = nlohmann::json::parse(json);
    for (const auto& j : dump["joints"]) {
        out[j["name"].get<std::string>()] = j["world"].get<std::vector<double>>();
    }
    return out;
}

const char* const kTiny =
    "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
    "Zrotation Xrotation Yrotation\n JOINT Chest\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation "
    "Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 5 0\n  }\n }\n}\nMOTION\nFrames: 3\nFrame "
    "Time: 0.5\n0 0 0 0 0 0 0 0 0\n1 2 3 10 20 30 40 50 60\n2 4 6 20 40 60 80 90 100\n";

}  // namespace

TEST(CliBvh, CheckSummarisesTheMotion) {
    const CliRun r = cli("check " + bvhPath("cmu_01_01_zyx.bvh"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out,
              bvhPath("cmu_01_01_zyx.bvh") +
                  ": 38 joints, 37 bones, depth 10, root joint 0 (Hips); 7 End Sites, 96 "
                  "channels, 2752 frames of 0.0083333 s (120 fps), 22.9249 s\n" +
                  bvhPath("cmu_01_01_zyx.bvh") +
                  ": plane x = 0 through the root (normal 1 0 0): 15 pairs, 8 on the plane\n");
    EXPECT_EQ(r.err, "");
}

TEST(CliBvh, DumpTakesAFrameOrATimeAndNamesTheRangeOtherwise) {
    const std::string tiny = skeltest::writeTmp("tiny.bvh", kTiny);
    const CliRun first = cli("dump " + tiny);
    const CliRun frame0 = cli("dump " + tiny + " --frame 0");
    const CliRun frame2 = cli("dump " + tiny + " --frame 2");
    ASSERT_EQ(frame2.status, 0) << frame2.err;
    EXPECT_EQ(first.out, frame0.out);
    EXPECT_NE(frame0.out, frame2.out);
    const auto joints = nlohmann::json::parse(frame2.out)["joints"];
    ASSERT_EQ(joints.size(), 3u);
    EXPECT_EQ(joints[0]["name"], "Hips");
    EXPECT_EQ(joints[2]["name"], "Chest_End");
    EXPECT_EQ(joints[2]["end_site"], true);
    EXPECT_EQ(joints[0]["end_site"], false);
    // The root's position channels replace its offset: (2, 4, 6) in frame 2.
    EXPECT_EQ(joints[0]["world"][12], 2.0);
    EXPECT_EQ(joints[0]["world"][13], 4.0);
    EXPECT_EQ(joints[0]["world"][14], 6.0);
    // Time 1 s is frame 2 (0.5 s a frame); halfway between frames interpolates.
    EXPECT_EQ(cli("dump " + tiny + " --time 1").out, frame2.out);
    const auto half = nlohmann::json::parse(cli("dump " + tiny + " --time 0.25").out);
    EXPECT_DOUBLE_EQ(half["joints"][0]["world"][12].get<double>(), 0.5);

    const CliRun past = cli("dump " + tiny + " --frame 3");
    EXPECT_EQ(past.status, 1);
    EXPECT_EQ(past.err, tiny + ": error: frame 3 is out of range: the clip has 3 frames (0..2)\n");
    const CliRun late = cli("dump " + tiny + " --time 1.5");
    EXPECT_EQ(late.status, 1);
    EXPECT_EQ(late.err, tiny + ": error: time 1.5 s is out of range: the clip lasts 1 s (0..1)\n");
    // The duration as check prints it (rounded) is accepted: it rounds to
    // the last frame.
    EXPECT_EQ(cli("dump " + bvhPath("walk01_zxy.bvh") + " --time 4.16667").status, 0);
    EXPECT_TRUE(isUsageError(cli("dump " + tiny + " --frame 1 --time 0")));
    EXPECT_TRUE(isUsageError(cli("dump " + tiny + " --frame -1")));
    EXPECT_TRUE(isUsageError(cli("dump " + tiny + " --time nan")));
}

// A file with Frames: 0 (or no MOTION) is a skeleton at rest: frame 0 is its
// rest pose, frame 1 does not exist.
TEST(CliBvh, ASkeletonAtRestHasOnlyFrameZero) {
    const std::string rest =
        skeltest::writeTmp("rest.bvh",
                           "HIERARCHY\nROOT A\n{\n OFFSET 1 2 3\n CHANNELS 3 Zrotation Xrotation "
                           "Yrotation\n End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: "
                           "0\nFrame Time: 0.1\n");
    const CliRun r = cli("dump " + rest);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["joints"][0]["world"][13], 2.0);
    EXPECT_EQ(cli("dump " + rest + " --frame 0").out, r.out);
    const CliRun one = cli("dump " + rest + " --frame 1");
    EXPECT_EQ(one.status, 1);
    EXPECT_EQ(one.err, rest + ": error: frame 1 is out of range: the model has no motion\n");
}

TEST(CliBvh, WarningsGoToStandardError) {
    std::string text = kTiny;
    text.replace(text.find("Time: 0.5"), 9, "Time: 0");
    const std::string file = skeltest::writeTmp("zero-time.bvh", text);
    const CliRun r = cli("check " + file);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find(file + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("3 frames of 0.0333333 s (30 fps)"), std::string::npos) << r.out;
}

TEST(CliBvh, BrokenFilesNameTheirLineAndColumn) {
    std::string text = kTiny;
    text.replace(text.find("CHANNELS 3"), 10, "CHANNELS 4");
    const std::string file = skeltest::writeTmp("broken.bvh", text);
    const CliRun r = cli("dump " + file);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, file + ":9:43: error: CHANNELS says 4 but lists 3 channel names\n");
}

// convert: a .bvh goes out as read, so a dump of the output equals a dump of
// the input at every frame asked; a .skel goes out as one frame of its pose,
// whose joints have the .skel's matrices.
TEST(CliBvh, ConvertRoundTripsBvhAndWritesSkelPoses) {
    for (const char* name :
         {"walk01_zxy.bvh", skeltest::kGeneratedBow, "mixamo_colon_names_zyx.bvh"}) {
        const std::string out = skeltest::tmpPath(std::string("converted-") + name);
        const CliRun r = cli("convert " + bvhPath(name) + " -o " + out);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.out, out + "\n");
        for (const char* frame : {"0", "17", "60"}) {
            EXPECT_EQ(cli("dump " + out + " --frame " + frame).out,
                      cli("dump " + bvhPath(name) + " --frame " + frame).out)
                << name << " frame " << frame;
        }
    }
    const std::string skel = skeltest::dataPath("hand.skel");
    const std::string pose = skeltest::dataPath("poses/hand-fist.pose");
    const std::string out = skeltest::tmpPath("hand.bvh");
    ASSERT_EQ(cli("convert " + skel + " --pose " + pose + " -o " + out).status, 0);
    EXPECT_EQ(cli("check " + out).out.find(out + ": "), 0u);
    const auto converted = jointsByName(cli("dump " + out).out);
    const auto original = jointsByName(cli("dump " + skel + " --pose " + pose).out);
    EXPECT_EQ(converted, original);

    // A failed convert keeps the old file.
    ASSERT_EQ(cli("convert " + skel + " -o " + out).status, 0);
    const std::string before = skeltest::readAll(out);
    EXPECT_EQ(cli("convert " + skeltest::writeTmp("bad.skel", "0 0 0 7\n") + " -o " + out).status,
              1);
    EXPECT_EQ(skeltest::readAll(out), before);
    EXPECT_TRUE(isUsageError(cli("convert -o " + out)));
    EXPECT_TRUE(isUsageError(cli("convert " + skel + " --time 0.5 -o " + out)));
}

TEST(CliBvh, RenderFramesWritesOnePngAFrame) {
    namespace fs = std::filesystem;
    const std::string dir = skeltest::tmpPath("frames");
    fs::remove_all(dir);
    const CliRun r = cli("render " + bvhPath("walk01_zxy.bvh") +
                         " --frames 10:20:5 --size 160x120 -o " + dir + "/");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, dir + "/: 3 frames\n");
    for (const char* f : {"frame_00010.png", "frame_00015.png", "frame_00020.png"}) {
        skel::Image image;
        skel::Diagnostic d;
        ASSERT_TRUE(skel::readPng(dir + "/" + f, image, d)) << d.str();
        EXPECT_EQ(image.width, 160);
        EXPECT_EQ(image.height, 120);
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 3);
    // Each frame is what render --frame N draws.
    const std::string single = skeltest::tmpPath("frame15.png");
    ASSERT_EQ(cli("render " + bvhPath("walk01_zxy.bvh") + " --frame 15 --size 160x120 -o " + single)
                  .status,
              0);
    EXPECT_EQ(skeltest::readAll(single), skeltest::readAll(dir + "/frame_00015.png"));

    const CliRun past = cli("render " + bvhPath("walk01_zxy.bvh") + " --frames 90:101 -o " + dir);
    EXPECT_EQ(past.status, 1);
    EXPECT_NE(past.err.find("the clip has 101 frames (0..100)"), std::string::npos) << past.err;
    // A .png names one PNG, not a folder; a file by another name is no folder either.
    EXPECT_TRUE(
        isUsageError(cli("render " + bvhPath("walk01_zxy.bvh") + " --frames 0:1 -o " + single)));
    const std::string plain = skeltest::writeTmp("plain", "x");
    const CliRun notDir = cli("render " + bvhPath("walk01_zxy.bvh") + " --frames 0:1 -o " + plain);
    EXPECT_EQ(notDir.status, 1);
    EXPECT_NE(notDir.err.find("not a folder"), std::string::npos) << notDir.err;
    const CliRun reversed = cli("render " + bvhPath("walk01_zxy.bvh") + " --frames 5:2 -o " + dir);
    EXPECT_TRUE(isUsageError(reversed));
    EXPECT_NE(reversed.err.find("--frames '5:2' is reversed: LAST 2 is before FIRST 5"),
              std::string::npos)
        << reversed.err;
    EXPECT_TRUE(isUsageError(cli("render " + bvhPath("walk01_zxy.bvh") + " --up x -o " + single)));
    // A step past the last frame ends the sequence (and cannot overflow).
    fs::remove_all(dir);
    const CliRun big = cli("render " + bvhPath("walk01_zxy.bvh") +
                           " --frames 1:2:2147483647 --size 32x24 -o " + dir);
    ASSERT_EQ(big.status, 0) << big.err;
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

#ifdef SKELETON_THREE_DIR
// A converted .skel reads the same in three.js's BVHLoader, which adds
// position channels to OFFSET rather than replacing them: convert writes
// OFFSETs on which both readings agree, so every joint lands in the same
// place. (scripts/test.sh installs three from npm outside the source tree.)
TEST(CliBvh, AConvertedSkelReadsTheSameInThreeJs) {
    const std::pair<const char*, const char*> cases[] = {
        {"human.skel", "poses/human-wave.pose"},
        {"hand.skel", "poses/hand-fist.pose"},
        {"quadruped.skel", "poses/quadruped-sit.pose"},
        {"snake.skel", "poses/snake-coil.pose"}};
    for (const auto& [skel, pose] : cases) {
        const std::string out = skeltest::tmpPath(std::string(skel) + ".bvh");
        ASSERT_EQ(cli("convert " + skeltest::dataPath(skel) + " --pose " +
                      skeltest::dataPath(pose) + " -o " + out)
                      .status,
                  0);
        const CliRun three = shell(std::string(SKELETON_NODE) + " " + SKELETON_THREE_SCRIPT + " " +
                                   SKELETON_THREE_DIR + " " + out);
        ASSERT_EQ(three.status, 0) << three.err;
        const auto ours = nlohmann::json::parse(cli("dump " + out).out)["joints"];
        std::istringstream lines(three.out);
        std::size_t joints = 0;
        for (double x, y, z; lines >> x >> y >> z; ++joints) {
            ASSERT_LT(joints, ours.size()) << skel;
            const auto& w = ours[joints]["world"];
            EXPECT_NEAR(x, w[12].get<double>(), 1e-5) << skel << " joint " << joints;
            EXPECT_NEAR(y, w[13].get<double>(), 1e-5) << skel << " joint " << joints;
            EXPECT_NEAR(z, w[14].get<double>(), 1e-5) << skel << " joint " << joints;
        }
        EXPECT_EQ(joints, ours.size()) << skel << ": " << three.err;
    }
}
#endif

// ---- glTF through every command (issue 40); the reader's rules are in
// tests/core/formats/GltfFileTest.cpp.

namespace {

// hips > knee, knee sliding along x by LINEAR keys at uneven times; a second
// animation "rest" that moves nothing.
std::string writeGltf() {
    skeltest::GltfBuilder b;
    const int hips = b.node("hips", {0, 1, 0});
    const int knee = b.node("knee", {0, -1, 0}, hips);
    b.node("foot", {0, -1, 0}, knee);
    b.skin({hips, knee, 2}, "legs");
    b.channel(b.animation("slide"), knee, "translation", "LINEAR", {0, 0.25f, 1},
              {0, -1, 0, 1, -1, 0, 1, -1, 0});
    b.channel(b.animation("rest"), knee, "translation", "STEP", {0}, {0, -1, 0});
    return skeltest::writeTmp("legs.glb", b.write(true));
}

}  // namespace

TEST(CliGltf, CheckDumpConvertAndStatsReadIt) {
    const std::string file = writeGltf();
    const CliRun check = cli("check " + file);
    ASSERT_EQ(check.status, 0) << check.err;
    EXPECT_NE(check.out.find(file + ": 3 joints, 2 bones, depth 2, root joint 0 (hips)"),
              std::string::npos)
        << check.out;
    EXPECT_NE(check.out.find(file + ": glTF: 1 skin (#0 'legs' read); 2 animations (#0 'slide' 1 "
                                    "s read, #1 'rest' 0 s); 1 end joint; frames at --rate (the "
                                    "keys are uneven)\n"),
              std::string::npos)
        << check.out;
    // --time is exact between the frames of any rate: 0.1 s is 0.4 of the way.
    const CliRun dump = cli("dump " + file + " --time 0.1 --rate 7");
    ASSERT_EQ(dump.status, 0) << dump.err;
    const auto knee = nlohmann::json::parse(dump.out)["joints"][1]["world"];
    EXPECT_NEAR(knee[12].get<double>(), 0.4, 1e-6);
    EXPECT_NEAR(knee[13].get<double>(), 0.0, 1e-6);
    const CliRun rest = cli("dump " + file + " --animation rest --frame 0");
    ASSERT_EQ(rest.status, 0) << rest.err;
    EXPECT_NEAR(nlohmann::json::parse(rest.out)["joints"][1]["world"][12].get<double>(), 0.0, 1e-6);
    const CliRun bad = cli("dump " + file + " --animation walk");
    EXPECT_EQ(bad.status, 1);
    EXPECT_EQ(bad.err,
              file + ": error: no animation is named 'walk' (the file's: 'slide', 'rest')\n");
    const CliRun bvh = cli("convert " + file + " -o -");
    ASSERT_EQ(bvh.status, 0) << bvh.err;
    EXPECT_EQ(bvh.out.rfind("HIERARCHY", 0), 0u);
    EXPECT_NE(bvh.out.find("JOINT knee"), std::string::npos);
    const CliRun stats = cli("stats " + file + " --animation slide --json");
    EXPECT_EQ(stats.status, 0) << stats.err;
}

TEST(CliGltf, RenderAndMirrorReadIt) {
    const std::string file = writeGltf();
    const std::string png = skeltest::tmpPath("legs.png");
    const CliRun render = cli("render " + file + " --time 0.5 --size 64x48 -o " + png);
    ASSERT_EQ(render.status, 0) << render.err;
    EXPECT_TRUE(std::filesystem::file_size(png) > 0);
    // Two legs, for a mirror plane: a scene without skins.
    skeltest::GltfBuilder b;
    const int hips = b.node("hips", {0, 1, 0});
    b.node("left", {0.2, -1, 0}, hips);
    b.node("right", {-0.2, -1, 0}, hips);
    const std::string legs = skeltest::writeTmp("two-legs.gltf", b.write());
    const CliRun mirror = cli("mirror " + legs + " -o -");
    EXPECT_EQ(mirror.status, 0) << mirror.err;
    EXPECT_NE(mirror.out.find("pose for"), std::string::npos) << mirror.out;
}
