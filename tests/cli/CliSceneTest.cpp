// render and check with several files (issue 37): the scene's PNG is the
// golden the renderer draws, --frame counts the first file's frames,
// sequences and videos, and every bad input among several files.
#include <filesystem>

#include "CliRun.h"
#include "ImageCompare.h"
#include "TestUtil.h"

namespace {

namespace fs = std::filesystem;

const std::string kCmu = "cmu_01_01_zyx.bvh";  // 2752 frames at 120 fps, 22.93 s
const std::string kWalk = "walk01_zxy.bvh";    // 101 frames at 24 fps, 4.17 s

std::string both() {
    return skeltest::bvhPath(kCmu) + " " + skeltest::bvhPath(kWalk);
}

skel::Image readImage(const std::string& path) {
    skel::Image image;
    skel::Diagnostic d;
    EXPECT_TRUE(skel::readPng(path, image, d)) << d.str();
    return image;
}

}  // namespace

TEST(CliScene, RowAndOverlayAreTheGoldenPictures) {
    const struct {
        const char* args;
        const char* golden;
    } cases[] = {{" --layout row --time 1 --rotate 10,-20,0", "scene-row"},
                 {" --time 0.5 --rotate 0,-30,0", "scene-overlay"}};
    for (const auto& c : cases) {
        const std::string out = skeltest::tmpPath(std::string(c.golden) + ".png");
        const CliRun r = cli("render " + both() + c.args + " -o " + out);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.out, out + "\n");
        EXPECT_EQ(r.err, "");
        const skel::Image golden =
            readImage(std::string(SKELETON_GOLDEN_DIR) + "/" + c.golden + ".png");
        EXPECT_TRUE(skeltest::compareImages(golden, readImage(out)).matches()) << c.golden;
    }
}

// --labels names every drawn character's joints: the labels' ink (the
// window's text colour, 40 40 40) is beside both figures of a row, and
// nowhere without --labels.
TEST(CliScene, LabelsNameEveryCharactersJoints) {
    const auto ink = [](const skel::Image& image, bool left) {
        std::size_t n = 0;
        for (int y = 0; y < image.height; ++y) {
            for (int x = left ? 0 : image.width / 2; x < (left ? image.width / 2 : image.width);
                 ++x) {
                const std::uint8_t* p = image.pixel(x, y);
                n += p[0] == 40 && p[1] == 40 && p[2] == 40;
            }
        }
        return n;
    };
    const std::string labelled = skeltest::tmpPath("scene-labels.png");
    const std::string bare = skeltest::tmpPath("scene-bare.png");
    ASSERT_EQ(cli("render " + both() + " --layout row --labels -o " + labelled).status, 0);
    ASSERT_EQ(cli("render " + both() + " --layout row -o " + bare).status, 0);
    const skel::Image withLabels = readImage(labelled);
    const skel::Image without = readImage(bare);
    EXPECT_GT(ink(withLabels, true), 200u);
    EXPECT_GT(ink(withLabels, false), 200u);
    EXPECT_EQ(ink(without, true) + ink(without, false), 0u);
}

// --frame N is N / the first file's rate: frame 180 of CMU's 120 fps is
// 1.5 s for the 24 fps walk too (its frame 36), as --time 1.5 shows it.
// --colours sets each file's colour: the second figure in pure red.
TEST(CliScene, ColoursAreSetPerFile) {
    const std::string out = skeltest::tmpPath("red.png");
    ASSERT_EQ(cli("render " + both() + " --colours 99FF99,#ff0000 --layout row -o " + out).status,
              0);
    const skel::Image image = readImage(out);
    std::size_t red = 0;
    for (std::size_t p = 0; p + 3 < image.rgba.size(); p += 4) {
        red += image.rgba[p] > 150 && image.rgba[p + 1] < 60 && image.rgba[p + 2] < 60;
    }
    EXPECT_GT(red, 1000u);
    // One file, or the built-in figure, in a colour of its own.
    for (const std::string& file : {skeltest::bvhPath(kWalk), std::string()}) {
        ASSERT_EQ(cli("render " + file + " --colours ff0000 -o " + out).status, 0) << file;
        const skel::Image one = readImage(out);
        std::size_t green = 0;
        red = 0;
        for (std::size_t p = 0; p + 3 < one.rgba.size(); p += 4) {
            red += one.rgba[p] > 150 && one.rgba[p + 1] < 60 && one.rgba[p + 2] < 60;
            green += one.rgba[p + 1] > 200 && one.rgba[p] < 180 && one.rgba[p + 2] < 180;
        }
        EXPECT_GT(red, 1000u) << file;
        EXPECT_EQ(green, 0u) << file;
    }
}

TEST(CliScene, FrameCountsTheFirstFilesFrames) {
    const std::string byFrame = skeltest::tmpPath("frame.png");
    const std::string byTime = skeltest::tmpPath("time.png");
    const std::string other = skeltest::tmpPath("other.png");
    ASSERT_EQ(cli("render " + both() + " --layout row --frame 180 -o " + byFrame).status, 0);
    ASSERT_EQ(cli("render " + both() + " --layout row --time 1.5 -o " + byTime).status, 0);
    ASSERT_EQ(cli("render " + both() + " --layout row --time 1.6 -o " + other).status, 0);
    // CMU's frame time is 0.0083333 s: frame 180 is 1.499994 s, a hair off.
    EXPECT_TRUE(skeltest::compareImages(readImage(byTime), readImage(byFrame)).matches());
    EXPECT_FALSE(skeltest::compareImages(readImage(other), readImage(byFrame)).matches());
    // The scene lasts as long as its longest clip, CMU's.
    const CliRun r = cli("render " + both() + " --frame 2752 -o " + other);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err,
              "skeleton-cli: error: frame 2752 is out of range: the scene lasts 22.9249 s, 2752 "
              "frames at cmu_01_01_zyx's rate (0..2751)\n")
        << r.err;
}

TEST(CliScene, SequencesAndVideos) {
    const std::string dir = skeltest::tmpPath("frames");
    CliRun r = cli("render " + both() + " --frames 600:610:5 --size 160x120 -o " + dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, dir + ": 3 frames\n");
    for (const char* name : {"frame_00600.png", "frame_00605.png", "frame_00610.png"}) {
        EXPECT_TRUE(fs::exists(dir + "/" + name)) << name;
    }
    const std::string video = skeltest::tmpPath("scene.mp4");
    r = cli("render " + both() + " --layout grid --time-range 4:4.5 --fps 10 --size 160x120 -o " +
            video);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, video + ": 6 frames at 10 fps, 0.6 s\n");
    EXPECT_TRUE(fs::file_size(video) > 0);
}

TEST(CliScene, BadInputAmongSeveralWritesNothing) {
    const std::string out = skeltest::tmpPath("never.png");
    const std::string missing = skeltest::tmpPath("missing.bvh");
    const std::string bad =
        skeltest::writeTmp("bad.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 x 0\n");
    for (const std::string& file : {missing, bad}) {
        const CliRun r = cli("render " + both() + " " + file + " -o " + out);
        EXPECT_EQ(r.status, 1);
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err.rfind(file + ":", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(": error: "), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out));
    }
    EXPECT_EQ(
        cli("render " + both() + " " + bad + " --frames 0:1 -o " + skeltest::tmpPath("d")).status,
        1);
    EXPECT_FALSE(fs::exists(skeltest::tmpPath("d")));
    EXPECT_TRUE(isUsageError(cli("render " + both() + " --layout diagonal -o " + out)));
    EXPECT_TRUE(
        isUsageError(cli("render " + skeltest::bvhPath(kWalk) + " --layout diagonal -o " + out)))
        << "one file: the typo is said all the same";
    EXPECT_TRUE(isUsageError(cli("render " + both() + " --pose " +
                                 skeltest::dataPath("poses/human-wave.pose") + " -o " + out)));
    EXPECT_TRUE(isUsageError(cli("render - - -o " + out)));
    for (const char* colours : {"12345", "GG0000", "ff0000,00ff00,0000ff", "ff0000,"}) {
        EXPECT_TRUE(isUsageError(cli("render " + both() + " --colours " + colours + " -o " + out)))
            << colours;
    }
    EXPECT_FALSE(fs::exists(out));
}

// --strobe, --trail and --contacts with several files (issue 39): the
// strobe is the golden the renderer draws; trails and footprints are drawn
// for each file; a trail's joint must be in every file, and the strobe's
// frames in the scene (2752 frames at the first file's rate).
TEST(CliScene, StrobesTrailsAndFootprints) {
    const std::string out = skeltest::tmpPath("strobe-row.png");
    CliRun r =
        cli("render " + both() + " --layout row --strobe 0:480:60 --rotate 10,-20,0 -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const skel::Image golden =
        readImage(std::string(SKELETON_GOLDEN_DIR) + "/scene-strobe-row.png");
    EXPECT_TRUE(skeltest::compareImages(golden, readImage(out)).matches());
    const std::string bare = skeltest::tmpPath("bare.png");
    const std::string lines = skeltest::tmpPath("lines.png");
    ASSERT_EQ(cli("render " + both() + " --layout row --time 2 -o " + bare).status, 0);
    r = cli("render " + both() + " --layout row --time 2 --trail LeftFoot:1 --contacts -o " +
            lines);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(skeltest::compareImages(readImage(bare), readImage(lines)).matches());

    const std::string never = skeltest::tmpPath("never-strobe.png");
    r = cli("render " + both() + " --trail LHipJoint -o " + never);
    EXPECT_TRUE(isUsageError(r));
    EXPECT_NE(r.err.find("'LHipJoint'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(kWalk), std::string::npos) << r.err;
    r = cli("render " + both() + " --strobe 0:2752:100 -o " + never);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("--strobe asks for frame 2752"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(never));
}

// check: a block per file, every file checked, exit 1 when any failed.
TEST(CliScene, CheckChecksEveryFile) {
    const std::string bad =
        skeltest::writeTmp("bad.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 x 0\n");
    const std::string human = skeltest::dataPath("human.skel");
    const std::string cmu = skeltest::bvhPath(kCmu);
    const CliRun one = cli("check " + cmu);
    ASSERT_EQ(one.status, 0);
    const CliRun r = cli("check " + human + " " + bad + " " + cmu);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.out, cli("check " + human).out + one.out);
    EXPECT_EQ(r.err.rfind(bad + ":4:", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(cli("check " + human + " " + cmu).status, 0);
}
