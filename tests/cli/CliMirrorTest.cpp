// skeleton-cli mirror: the pose mirrored across the figure's symmetry plane,
// written as a .pose file; and what it refuses.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "CliRun.h"
#include "TestUtil.h"

using skeltest::bvhPath;

namespace {

// A skeleton with no mirror plane: two root children of different lengths.
const char* const kLopsided = "0 0 0 -1\n0.3 0.1 0 0\n0.1 0.25 0.05 0\n0.2 -0.3 0.1 1\n";

// The angles of each joint line of a .pose text, by joint index.
std::map<int, glm::vec3> poseAngles(const std::string& text) {
    std::map<int, glm::vec3> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        int joint;
        glm::vec3 a;
        if (line[0] != '#' && fields >> joint >> a.x >> a.y >> a.z) {
            out[joint] = a;
        }
    }
    return out;
}

::testing::AssertionResult hasAngles(const std::string& text, int joint, glm::vec3 want) {
    const auto all = poseAngles(text);
    const auto it = all.find(joint);
    if (it == all.end()) {
        return ::testing::AssertionFailure() << "no joint " << joint << " in\n" << text;
    }
    return skeltest::near(it->second, want, 1e-4f) << " at joint " << joint;
}

}  // namespace

TEST(CliMirror, FlipsThePoseAndWritesItAtomically) {
    std::filesystem::remove_all(skeltest::tmpDir());  // What an earlier run left.
    const std::string skel = skeltest::dataPath("human.skel");
    const std::string pose = skeltest::writeTmp("in.pose", "9 0 0 -40\n11 0 0 10\n1 5 10 0\n");
    const std::string out = skeltest::tmpPath("out.pose");
    const CliRun r = cli("mirror " + skel + " --pose " + pose + " -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, out + "\n");
    const std::string text = skeltest::readAll(out);
    EXPECT_EQ(text.rfind("# pose for human.skel (13 joints)\n", 0), 0u) << text;
    EXPECT_TRUE(hasAngles(text, 9, {0, 0, -10}));
    EXPECT_TRUE(hasAngles(text, 11, {0, 0, 40}));
    EXPECT_TRUE(hasAngles(text, 1, {5, -10, 0}));
    // No temporary file is left beside it.
    for (const auto& e : std::filesystem::directory_iterator(skeltest::tmpDir())) {
        const std::string name = e.path().filename().string();
        EXPECT_TRUE(name == "in.pose" || name == "out.pose" || name.rfind("cli-stderr", 0) == 0)
            << name;
    }
    // Mirroring the mirror gives back the pose.
    const CliRun back = cli("mirror " + skel + " --pose " + out + " -o -");
    ASSERT_EQ(back.status, 0) << back.err;
    EXPECT_TRUE(hasAngles(back.out, 9, {0, 0, -40}));
    EXPECT_TRUE(hasAngles(back.out, 11, {0, 0, 10}));
    EXPECT_TRUE(hasAngles(back.out, 1, {5, 10, 0}));
    EXPECT_TRUE(hasAngles(back.out, 4, {0, 0, 0}));
}

TEST(CliMirror, ModesCopyOneSide) {
    const std::string skel = skeltest::dataPath("human.skel");
    const std::string pose = skeltest::writeTmp("in.pose", "9 0 0 -40\n11 0 0 10\n");
    const CliRun l2r = cli("mirror " + skel + " --pose " + pose + " --mode left-to-right -o -");
    ASSERT_EQ(l2r.status, 0) << l2r.err;
    EXPECT_TRUE(hasAngles(l2r.out, 9, {0, 0, -10}));
    EXPECT_TRUE(hasAngles(l2r.out, 11, {0, 0, 10}));
    const CliRun r2l = cli("mirror " + skel + " --pose " + pose + " --mode right-to-left -o -");
    ASSERT_EQ(r2l.status, 0) << r2l.err;
    EXPECT_TRUE(hasAngles(r2l.out, 9, {0, 0, -40}));
    EXPECT_TRUE(hasAngles(r2l.out, 11, {0, 0, 40}));
    const CliRun flip = cli("mirror " + skel + " --pose " + pose + " --mode flip -o -");
    EXPECT_EQ(flip.out, cli("mirror " + skel + " --pose " + pose + " -o -").out);
}

TEST(CliMirror, AClipFrameOfACapturedFigure) {
    const std::string bvh = bvhPath("cmu_01_01_zyx.bvh");
    const CliRun r = cli("mirror " + bvh + " --frame 300 -o -");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("# pose for cmu_01_01_zyx.bvh (38 joints)\n", 0), 0u);
    EXPECT_NE(r.out.find("# LeftUpLeg"), std::string::npos);
    // --time is the clip at that moment: frame 300 of 120 is at 2.5 s.
    EXPECT_EQ(cli("mirror " + bvh + " --time 2.5 -o -").out, r.out);
    EXPECT_NE(cli("mirror " + bvh + " --time 2.51 -o -").out, r.out);
    const CliRun bad = cli("mirror " + bvh + " --frame 99999 -o -");
    EXPECT_EQ(bad.status, 1);
    EXPECT_EQ(bad.out, "");
    // A moment outside the motion is the model's to refuse, as dump's is.
    const CliRun late = cli("mirror " + skeltest::dataPath("human.skel") + " --time 1 -o -");
    EXPECT_EQ(late.status, 1);
    EXPECT_NE(late.err.find("has no motion"), std::string::npos) << late.err;
}

TEST(CliMirror, AFigureWithoutSymmetryIsAnErrorAndWritesNothing) {
    const std::string skel = skeltest::writeTmp("lopsided.skel", kLopsided);
    const std::string out = skeltest::tmpPath("out.pose");
    const CliRun r = cli("mirror " + skel + " -o " + out);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind(skel + ": error: no mirror symmetry found", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    const CliRun check = cli("check " + skel);
    EXPECT_EQ(check.status, 0);
    EXPECT_NE(check.out.find("\n" + skel + ": no mirror symmetry found\n"), std::string::npos)
        << check.out;
}

TEST(CliMirror, UsageErrors) {
    const std::string skel = skeltest::dataPath("human.skel");
    for (const std::string& args :
         {"mirror " + skel + " --mode sideways -o -", "mirror " + skel, std::string("mirror -o -"),
          "mirror " + skel + " -o ''", "mirror " + skel + " --time 1 --frame 0 -o -",
          std::string("mirror - --pose - -o -")}) {
        const CliRun r = cli(args);
        EXPECT_TRUE(isUsageError(r)) << args;
    }
    EXPECT_NE(cli("mirror " + skel + " --mode x -o -").err.find("expected left-to-right"),
              std::string::npos);
}
