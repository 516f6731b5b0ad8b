// skeleton-cli render's pictures of a motion: the ground by default for
// clips, --strobe (with --spread and --fade), --trail, --contacts and
// --labels; each
// image is the golden the library draws (tests/render/GoldenTest.cpp), and
// every bad value is a usage error that names it.
#include "CliRun.h"
#include "ImageCompare.h"
#include "image/Image.h"

using skeltest::bvhPath;

namespace {

const std::string kCmu = bvhPath("cmu_01_01_zyx.bvh");

skel::Image readImage(const std::string& path) {
    skel::Image image;
    skel::Diagnostic d;
    EXPECT_TRUE(skel::readPng(path, image, d)) << d.str();
    return image;
}

// render `args` into a PNG and read it back.
skel::Image rendered(const std::string& args, const std::string& name) {
    const std::string out = skeltest::tmpPath(name + ".png");
    const CliRun r = cli("render " + args + " -o " + out);
    EXPECT_EQ(r.status, 0) << r.err;
    return readImage(out);
}

skel::Image golden(const std::string& name) {
    return readImage(std::string(SKELETON_GOLDEN_DIR) + "/" + name + ".png");
}

}  // namespace

TEST(CliPicture, TheImagesAreTheGoldensOfTheLibrary) {
    const struct {
        const char* golden;
        std::string args;
    } cases[] = {
        {"cmu-walk-900", kCmu + " --frame 900 --rotate 10,-50,0"},
        {"cmu-strobe-spread", kCmu + " --strobe 1400:1640:40 --spread 12 --rotate 15,-25,0"},
        {"cmu-trail", kCmu + " --frame 900 --trail LeftHand,RightToeBase_End:2 --rotate 20,-60,0"},
        {"cmu-footprints", kCmu + " --frame 900 --contacts --rotate 35,-60,0"},
        {"cmu-labels", kCmu + " --frame 900 --labels --rotate 10,-50,0"},
    };
    for (const auto& c : cases) {
        const skeltest::Comparison cmp =
            skeltest::compareImages(golden(c.golden), rendered(c.args, c.golden));
        EXPECT_TRUE(cmp.matches()) << c.golden << ": " << cmp.differing << " pixels differ";
    }
}

// The ground is drawn for clips unless --no-ground, and for a .skel figure
// only with --ground; a strobe of one frame is a render of that frame.
TEST(CliPicture, GroundAndOneFrameStrobe) {
    const skel::Image frame = rendered(kCmu + " --frame 700 --size 200x150", "f700");
    const skel::Image bare = rendered(kCmu + " --frame 700 --size 200x150 --no-ground", "bare");
    EXPECT_FALSE(skeltest::compareImages(frame, bare).matches());
    EXPECT_TRUE(skeltest::compareImages(
                    frame, rendered(kCmu + " --frame 700 --size 200x150 --ground", "ground"))
                    .matches());
    const skel::Image strobe = rendered(kCmu + " --strobe 700:700:5 --size 200x150", "s700");
    EXPECT_TRUE(skeltest::compareImages(frame, strobe).matches());
    const std::string human = skeltest::dataPath("human.skel");
    EXPECT_TRUE(skeltest::compareImages(golden("human-rest"), rendered(human, "human")).matches());
    EXPECT_FALSE(skeltest::compareImages(golden("human-rest"), rendered(human + " --ground", "hg"))
                     .matches());
    // More frames draw more; a fade of 0 draws every figure in full colour.
    const skel::Image two = rendered(kCmu + " --strobe 600:700:100 --size 200x150", "s2");
    EXPECT_FALSE(skeltest::compareImages(strobe, two).matches());
    EXPECT_FALSE(skeltest::compareImages(
                     two, rendered(kCmu + " --strobe 600:700:100 --fade 0 --size 200x150", "f0"))
                     .matches());
}

TEST(CliPicture, BadValuesAreUsageErrorsNamingThem) {
    const std::string out = skeltest::tmpPath("bad.png");
    const struct {
        std::string args;
        const char* named;
    } cases[] = {
        {" --strobe 0:100:0", "'0:100:0': STEP is 0"},
        {" --strobe ''", "--strobe '' is empty"},
        {" --trail ''", "--trail '' is empty"},
        {" --strobe 100:10:5", "'100:10:5' is reversed"},
        {" --strobe 10:20", "'10:20' is invalid"},
        {" --strobe x:20:1", "'x:20:1' is invalid"},
        {" --strobe 0:10:1 --fade 2", "--fade '2'"},
        {" --strobe 0:10:1 --spread wide", "--spread 'wide'"},
        {" --spread 3", "--spread and --fade are for a strobe"},
        {" --strobe 0:10:1 --frame 3", "--strobe chooses its own frames"},
        {" --trail LeftHand,Tail", "called 'Tail'"},
        {" --trail LeftHand:0", "'LeftHand:0' is invalid"},
        {" --ground --no-ground", "--ground and --no-ground"},
    };
    for (const auto& c : cases) {
        const CliRun r = cli("render " + kCmu + c.args + " -o " + out);
        EXPECT_TRUE(isUsageError(r)) << c.args;
        EXPECT_NE(r.err.find(c.named), std::string::npos) << c.args << ": " << r.err;
    }
    const CliRun video =
        cli("render " + kCmu + " --strobe 0:10:1 -o " + skeltest::tmpPath("s.mp4"));
    EXPECT_TRUE(isUsageError(video));
    const CliRun past = cli("render " + kCmu + " --strobe 0:9999:100 -o " + out);
    EXPECT_EQ(past.status, 1);
    EXPECT_NE(past.err.find("frame 9999, but the clip has 2752 frames"), std::string::npos)
        << past.err;
    const CliRun still =
        cli("render " + skeltest::dataPath("human.skel") + " --contacts -o " + out);
    EXPECT_EQ(still.status, 1);
    EXPECT_NE(still.err.find("no motion"), std::string::npos) << still.err;
}
