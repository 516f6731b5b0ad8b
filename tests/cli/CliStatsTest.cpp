// skeleton-cli stats: the JSON report's keys and numbers on a clip whose
// answers are worked out here, its round trip through nlohmann-json, the
// text report, the real CMU clip, and every bad input.
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "CliRun.h"

using nlohmann::json;

namespace {

// Hips at (0, 1, 0); LeftFoot and RightFoot 0.25 to each side at the ground,
// each with an End Site 0.125 ahead (the toes, the lowest leaves); a Head.
// Frames 4..7 of 10 (dt 1/8 s) the left foot is on the ground sliding 1/8 a
// frame along x; before and after it is 0.5 up. The right foot stands.
std::string slideBvh(int frames = 10) {
    std::ostringstream out;
    out << "HIERARCHY\nROOT Hips\n{\nOFFSET 0 1 0\nCHANNELS 3 Xposition Yposition Zposition\n";
    for (const char* side : {"Left", "Right"}) {
        out << "JOINT " << side << "Foot\n{\nOFFSET " << (side[0] == 'L' ? "0.25" : "-0.25")
            << " -1 0\nCHANNELS 3 Xposition Yposition Zposition\nEnd Site\n{\nOFFSET 0 0 "
               "0.125\n}\n}\n";
    }
    out << "JOINT Head\n{\nOFFSET 0 0.75 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd "
           "Site\n{\nOFFSET 0 0.25 0\n}\n}\n}\nMOTION\nFrames: "
        << frames << "\nFrame Time: 0.125\n";
    for (int f = 0; f < frames; ++f) {
        const bool down = f >= 4 && f <= 7;
        const int slid = std::min(std::max(f, 4), 7) - 4;
        // The feet's channels are their translations from the hips.
        out << "0 1 0 " << 0.25 + 0.125 * slid << " " << (down ? -1.0 : -0.5)
            << " 0 -0.25 -1 0 0 0 0\n";
    }
    return out.str();
}

const char* const kThresholds = " --ground 0 --contact-height 0.25 --skate-speed 0.75";

}  // namespace

TEST(CliStats, JsonGivesEveryNumberUnderItsName) {
    const std::string file = skeltest::writeTmp("slide.bvh", slideBvh());
    const CliRun r = cli("stats --json " + file + kThresholds);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const json s = json::parse(r.out);
    EXPECT_EQ(s.dump(2) + "\n", r.out);  // The round trip gives the same text.
    EXPECT_EQ(s["frames"], 10);
    EXPECT_EQ(s["frame_time"], 0.125);
    EXPECT_EQ(s["up"], "y");
    EXPECT_EQ(s["ground"]["height"], 0.0);
    EXPECT_EQ(s["ground"]["estimated"], false);
    EXPECT_EQ(s["contact_height"], 0.25);
    EXPECT_EQ(s["skate_speed"], 0.75);
    ASSERT_EQ(s["feet"].size(), 2u);
    const json& left = s["feet"][0];
    EXPECT_EQ(left["name"], "LeftFoot_End");
    EXPECT_EQ(left["side"], "left");
    EXPECT_EQ(left["contact_frames"], 4);
    EXPECT_EQ(left["contacts"],
              json::parse(R"([{"first_frame":4,"last_frame":7,"start":0.5,"end":0.875}])"));
    // 0.125 a frame of 0.125 s, in contact at f and f + 1 for f = 4, 5, 6.
    EXPECT_DOUBLE_EQ(left["foot_skating"]["mean_speed"].get<double>(), 1.0);
    EXPECT_EQ(left["foot_skating"]["share_above"], 1.0);
    EXPECT_EQ(left["foot_skating"]["frames"], 3);
    const json& right = s["feet"][1];
    EXPECT_EQ(right["name"], "RightFoot_End");
    EXPECT_EQ(right["side"], "right");
    EXPECT_EQ(right["contact_frames"], 10);
    EXPECT_EQ(right["foot_skating"]["mean_speed"], 0.0);
    EXPECT_EQ(s["penetration"], json::parse(R"({"depth":0.0})"));
    EXPECT_TRUE(s["jitter"].contains("mean_jerk"));
    // The left foot's bone: from |(0.25, -0.5, 0)| in the air to
    // |(0.625, -1, 0)| at the end of the slide, over |(0.25, -1, 0)|.
    const double drift =
        (std::sqrt(0.625 * 0.625 + 1) - std::sqrt(0.0625 + 0.25)) / std::sqrt(0.0625 + 1);
    EXPECT_NEAR(s["bone_length_drift"]["largest"].get<double>(), drift, 1e-6);
    EXPECT_EQ(s["bone_length_drift"]["name"], "LeftFoot");
    EXPECT_EQ(s["path"], json::parse(R"({"length":0.0,"mean_speed":0.0})"));

    // With z up the same file is measured along z: the toes are still the
    // feet (the only leaves off the plane), 0.125 along z in every frame.
    const json zUp = json::parse(cli("stats --json --up z " + file).out);
    EXPECT_EQ(zUp["up"], "z");
    EXPECT_EQ(zUp["ground"]["height"], 0.125);

    // Feet by name: only those, with no side.
    const json named = json::parse(cli("stats --json --feet RightFoot " + file).out);
    ASSERT_EQ(named["feet"].size(), 1u);
    EXPECT_EQ(named["feet"][0]["name"], "RightFoot");
    EXPECT_FALSE(named["feet"][0].contains("side"));
}

TEST(CliStats, TheTextReportSaysTheSame) {
    const std::string file = skeltest::writeTmp("slide.bvh", slideBvh());
    const CliRun r = cli("stats " + file + kThresholds);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const std::string line :
         {": 10 frames of 0.125 s (1.125 s), 7 joints, up y, size 2\n",
          "ground 0 along y (given)\n", "contact height 0.25 (given), skate speed 0.75/s (given)\n",
          "foot LeftFoot_End (joint 2, left): in contact in 4 of 10 frames, 1 interval\n",
          "  foot skating: mean speed 1/s over 3 frames, 100% above 0.75/s\n",
          "  contacts: frames 4-7 (0.5-0.875 s)\n",
          "foot RightFoot_End (joint 4, right): in contact in 10 of 10 frames, 1 interval\n",
          "penetration: 0 (no joint goes under the ground)\n",
          "bone length drift: ", "path: the root went 0 along the ground, mean speed 0/s\n"}) {
        EXPECT_NE(r.out.find(line), std::string::npos) << line << "\nin\n" << r.out;
    }
}

// Without feet the ground comes from the lowest joint, and the report says so.
TEST(CliStats, WithoutFeetTheGroundIsTheLowestJoints) {
    const CliRun r = cli("stats " + skeltest::bvhPath("sinusoidal_tiny_xyz.bvh"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("feet: none found (no mirror symmetry found): give --feet\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("(estimated: the 5th percentile of the lowest joint's height, there "
                         "being no feet)\n"),
              std::string::npos)
        << r.out;
}

TEST(CliStats, WhatAShortClipCannotMeasureIsAbsent) {
    const std::string file = skeltest::writeTmp("short.bvh", slideBvh(3));
    const json s = json::parse(cli("stats --json " + file).out);
    EXPECT_EQ(s["jitter"], json::parse(R"({"absent":"needs 4 frames, the clip has 3"})"));
    EXPECT_NE(cli("stats " + file).out.find("jitter: absent (needs 4 frames, the clip has 3)\n"),
              std::string::npos);
}

TEST(CliStats, TheCmuClipHasALeftAndARightFoot) {
    const CliRun r = cli("stats --json " + skeltest::bvhPath("cmu_01_01_zyx.bvh"));
    ASSERT_EQ(r.status, 0) << r.err;
    const json s = json::parse(r.out);
    ASSERT_EQ(s["feet"].size(), 2u);
    EXPECT_EQ(s["feet"][0]["side"], "left");
    EXPECT_EQ(s["feet"][1]["side"], "right");
    EXPECT_NE(s["feet"][0]["name"], s["feet"][1]["name"]);
    for (const json& foot : s["feet"]) {
        EXPECT_GT(foot["contact_frames"].get<int>(), 0);
        EXPECT_LT(foot["contact_frames"].get<int>(), s["frames"].get<int>());
    }
    EXPECT_EQ(s["bone_length_drift"]["largest"], 0.0);
}

TEST(CliStats, BadValuesAreUsageErrorsThatNameThem) {
    const std::string file = skeltest::writeTmp("slide.bvh", slideBvh());
    const auto refused = [&](const std::string& options, const std::string& named) {
        const CliRun r = cli("stats " + file + " " + options);
        EXPECT_TRUE(isUsageError(r)) << options;
        EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    };
    refused("--feet Nope", "no joint of " + file + " is called 'Nope'");
    refused("--feet LeftFoot,Nope", "'Nope'");
    refused("--feet LeftFoot,", "is called ''");
    refused("--feet LeftFoot,LeftFoot", "'LeftFoot' is named twice");
    refused("--contact-height -1", "--contact-height '-1' is out of range");
    refused("--skate-speed fast", "--skate-speed 'fast' is invalid");
    refused("--ground inf", "--ground 'inf' is out of range");
    refused("--ground 1e999", "--ground '1e999' is out of range");
    refused("--up x", "--up 'x' is invalid");
    EXPECT_TRUE(isUsageError(cli("stats")));
    // A name two joints share names neither.
    std::string twins = slideBvh();
    twins.replace(twins.find("RightFoot"), 9, "LeftFoot");
    const std::string twinsFile = skeltest::writeTmp("twins.bvh", twins);
    const CliRun r = cli("stats " + twinsFile + " --feet LeftFoot");
    EXPECT_TRUE(isUsageError(r));
    EXPECT_NE(r.err.find("--feet 'LeftFoot': several joints of " + twinsFile +
                         " are called 'LeftFoot' (1 and 3)"),
              std::string::npos)
        << r.err;
}

TEST(CliStats, ReadsStandardInput) {
    const std::string file = skeltest::writeTmp("slide.bvh", slideBvh());
    const CliRun piped = ::piped("cat " + file + " |", std::string("stats - --json") + kThresholds);
    ASSERT_EQ(piped.status, 0) << piped.err;
    const CliRun named = cli("stats --json " + file + kThresholds);
    json a = json::parse(piped.out), b = json::parse(named.out);
    EXPECT_EQ(a["file"], "<stdin>");
    a.erase("file"), b.erase("file");
    EXPECT_EQ(a, b);
}

TEST(CliStats, AFileWithoutMotionIsBadInput) {
    const std::string skel = skeltest::dataPath("human.skel");
    EXPECT_TRUE(isInputError(cli("stats " + skel),
                             skel + ": error: no motion to measure: stats needs a clip with "
                                    "frames (BVH or glTF)\n"));
    std::string still = slideBvh(1);
    still.replace(still.find("Frames: 1"), 9, "Frames: 0");
    still.erase(still.rfind("0 1 0"));
    const std::string none = skeltest::writeTmp("none.bvh", still);
    const CliRun r = cli("stats " + none);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find(none + ": error: no motion to measure"), std::string::npos) << r.err;
    const CliRun missing = cli("stats " + skeltest::tmpPath("missing.bvh"));
    EXPECT_EQ(missing.status, 1);
    EXPECT_EQ(missing.err.rfind(skeltest::tmpPath("missing.bvh") + ": error: ", 0), 0u);
}
