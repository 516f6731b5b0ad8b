// skeleton-cli compare: a clip against itself and shifted (JSON keys and
// numbers), the text report, unmatched skeletons, and bad usage.
#include <nlohmann/json.hpp>
#include <sstream>

#include "CliRun.h"

using nlohmann::json;

namespace {

// Hips moving 1 unit a frame along x (plus `shift`), a Chest 3 above with an
// End Site 2 above it; 10 frames at `frameTime`.
std::string walkBvh(double shiftX, double shiftZ, double frameTime = 0.125,
                    const char* chest = "Chest") {
    std::ostringstream out;
    out << "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n"
        << "JOINT " << chest << "\n{\nOFFSET 0 3 0\nCHANNELS 1 Zrotation\nEnd Site\n{\nOFFSET 0 2 "
        << "0\n}\n}\n}\nMOTION\nFrames: 10\nFrame Time: " << frameTime << "\n";
    for (int f = 0; f < 10; ++f) {
        out << f + shiftX << " 0 " << shiftZ << " " << 3 * f << "\n";
    }
    return out.str();
}

}  // namespace

TEST(CliCompare, ItselfIsZeroAndShiftedIsTheShift) {
    const std::string a = skeltest::writeTmp("a.bvh", walkBvh(0, 0));
    const std::string b = skeltest::writeTmp("b.bvh", walkBvh(3, 4));  // |d| = 5
    CliRun r = cli("compare --json " + a + " " + a);
    ASSERT_EQ(r.status, 0) << r.err;
    json j = json::parse(r.out);
    EXPECT_EQ(j["mpjpe"], 0.0);
    EXPECT_EQ(j["frames"], 10);
    EXPECT_EQ(j["matched_by"], "name");
    ASSERT_EQ(j["joints"].size(), 3u);
    for (const json& joint : j["joints"]) {
        EXPECT_EQ(joint["mean_distance"], 0.0);
        EXPECT_EQ(joint["max_distance"], 0.0);
        EXPECT_EQ(joint["mean_rotation_deg"], 0.0);
    }
    r = cli("compare --json --align none " + a + " " + b);
    ASSERT_EQ(r.status, 0) << r.err;
    j = json::parse(r.out);
    EXPECT_NEAR(j["mpjpe"].get<double>(), 5.0, 1e-5);
    EXPECT_EQ(j["joints"][1]["name"], "Chest");
    EXPECT_NEAR(j["joints"][1]["max_distance"].get<double>(), 5.0, 1e-5);
    for (const char* align : {"root", "first"}) {
        r = cli(std::string("compare --json --align ") + align + " " + a + " " + b);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(json::parse(r.out)["mpjpe"].get<double>(), 0.0) << align;
    }
    // --joints, and the text report's lines.
    r = cli("compare --joints Chest_End " + a + " " + b);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("1 joint matched by name, 10 frames"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nChest_End "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("MPJPE 5 ("), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("largest distance 5: frame "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" s), joint Chest_End\n"), std::string::npos) << r.out;
}

TEST(CliCompare, OtherNamesSameShapeMatchByOrderElseExitOne) {
    const std::string a = skeltest::writeTmp("a.bvh", walkBvh(0, 0));
    const std::string renamed = skeltest::writeTmp("r.bvh", walkBvh(0, 0, 0.0625, "Torso"));
    CliRun r = cli("compare --json " + a + " " + renamed);
    ASSERT_EQ(r.status, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["matched_by"], "order");
    EXPECT_EQ(j["joints"][1]["name_b"], "Torso");
    EXPECT_EQ(j["frames"], 5);  // A's frames within B's 0.5625 s.
    const std::string cmu = skeltest::bvhPath("cmu_01_01_zyx.bvh");
    r = cli("compare " + a + " " + cmu);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind(cmu + ": error: cannot match the skeletons: " + a +
                              "'s joint 1 'Chest' has no joint of its name in " + cmu,
                          0),
              0u)
        << r.err;
}

TEST(CliCompare, BadInputAndUsage) {
    const std::string a = skeltest::writeTmp("a.bvh", walkBvh(0, 0));
    const std::string bad = skeltest::writeTmp("bad.bvh", "HIERARCHY\nROOT\n");
    const CliRun r = cli("compare " + a + " " + bad);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind(bad + ":2:", 0), 0u) << r.err;
    EXPECT_TRUE(isUsageError(cli("compare " + a + " " + a + " --align sideways")));
    EXPECT_TRUE(isUsageError(cli("compare " + a + " " + a + " --joints Chest,Nose")));
    EXPECT_TRUE(isUsageError(cli("compare - - ")));
    EXPECT_TRUE(isUsageError(cli("compare " + a)));
}
