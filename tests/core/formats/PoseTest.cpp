// Euler angles, the .pose format and atomic saving.
#include "skeleton/formats/Pose.h"

#include <cmath>
#include <filesystem>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "TestUtil.h"
#include "skeleton/formats/Files.h"
#include "skeleton/model/SkeletalModel.h"

using skel::Diagnostic;
using skel::Pose;

namespace {

// The angles (degrees) whose eulerXYZDegrees is the rotation `r`, with y in
// [-90, 90] and x, z in (-180, 180]; at y = +-90 (gimbal lock) x is 0.
glm::vec3 eulerXYZFromMatrix(const glm::mat3& r) {
    // Column 0 of Rz*Ry*Rx is (cz*cy, sz*cy, -sy); row 2 is (-sy, cy*sx, cy*cx).
    const float cy = std::hypot(r[1][2], r[2][2]);
    const float y = std::atan2(-r[0][2], cy);
    float x, z;
    if (cy > 1e-6f) {
        x = std::atan2(r[1][2], r[2][2]);
        z = std::atan2(r[0][1], r[0][0]);
    } else {
        // cy = 0: only x - z (or x + z) is determined; put it all in z.
        x = 0.0f;
        z = std::atan2(-r[1][0], r[1][1]);
    }
    return glm::vec3(x, y, z) * (180.0f / glm::pi<float>());
}

glm::mat3 axisRotation(float degrees, glm::vec3 axis) {
    return glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(degrees), axis));
}

void expectPoseError(const std::string& text, std::size_t joints, int line,
                     const std::string& words) {
    Pose pose{{glm::vec3(1, 2, 3)}};
    Diagnostic d;
    EXPECT_FALSE(skel::parsePose(text, "p.pose", joints, pose, d)) << text;
    EXPECT_EQ(d.line, line) << d.str();
    EXPECT_NE(d.message.find(words), std::string::npos) << d.str();
    EXPECT_EQ(pose.angles, std::vector<glm::vec3>{glm::vec3(1, 2, 3)}) << "output was touched";
}

}  // namespace

TEST(Euler, IsRzRyRxInDegrees) {
    const glm::vec3 a(30, -50, 110);
    const glm::mat3 expected =
        axisRotation(a.z, {0, 0, 1}) * axisRotation(a.y, {0, 1, 0}) * axisRotation(a.x, {1, 0, 0});
    const glm::mat3 r = skel::eulerXYZDegrees(a);
    for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(skeltest::near(r[c], expected[c], 1e-6f)) << "column " << c;
    }
}

TEST(Euler, SingleAxesTurnTheRightWay) {
    // +90 about z takes x to y; +90 about x takes y to z; +90 about y takes z to x.
    EXPECT_TRUE(
        skeltest::near(skel::eulerXYZDegrees({0, 0, 90}) * glm::vec3(1, 0, 0), {0, 1, 0}, 1e-6f));
    EXPECT_TRUE(
        skeltest::near(skel::eulerXYZDegrees({90, 0, 0}) * glm::vec3(0, 1, 0), {0, 0, 1}, 1e-6f));
    EXPECT_TRUE(
        skeltest::near(skel::eulerXYZDegrees({0, 90, 0}) * glm::vec3(0, 0, 1), {1, 0, 0}, 1e-6f));
    EXPECT_EQ(skel::eulerXYZDegrees({0, 0, 0}), glm::mat3(1.0f));
}

TEST(Euler, FromMatrixRoundTrips) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-180.0f, 180.0f);
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 a(u(rng), u(rng) * 0.5f, u(rng));
        const glm::mat3 r = skel::eulerXYZDegrees(a);
        const glm::mat3 back = skel::eulerXYZDegrees(eulerXYZFromMatrix(r));
        for (int c = 0; c < 3; ++c) {
            ASSERT_TRUE(skeltest::near(back[c], r[c], 2e-4f)) << a.x << " " << a.y << " " << a.z;
        }
    }
    // Gimbal lock still gives back the rotation.
    for (const float y : {90.0f, -90.0f}) {
        const glm::mat3 r = skel::eulerXYZDegrees({30, y, 40});
        const glm::mat3 back = skel::eulerXYZDegrees(eulerXYZFromMatrix(r));
        for (int c = 0; c < 3; ++c) {
            EXPECT_TRUE(skeltest::near(back[c], r[c], 1e-3f));
        }
    }
    EXPECT_TRUE(skeltest::near(eulerXYZFromMatrix(skel::eulerXYZDegrees({10, 20, 30})),
                               glm::vec3(10, 20, 30), 1e-3f));
}

TEST(PoseFile, ParsesLinesLaterLinesWinUnlistedJointsAtRest) {
    Pose p;
    Diagnostic d;
    ASSERT_TRUE(skel::parsePose("# pose\n1 10 20 30\n\n3\t-45 +.5 1e1  # knee\r\n1 0 0 90\n",
                                "p.pose", 4, p, d))
        << d.str();
    ASSERT_EQ(p.angles.size(), 4u);
    EXPECT_EQ(p.angles[0], glm::vec3(0));
    EXPECT_EQ(p.angles[1], glm::vec3(0, 0, 90));
    EXPECT_EQ(p.angles[3], glm::vec3(-45, 0.5f, 10));
}

TEST(PoseFile, RejectsEveryMalformedLineWithItsNumber) {
    expectPoseError("0 1 2\n", 3, 1, "expected 4 fields 'joint angleX angleY angleZ', found 3");
    expectPoseError("0 0 0 0\n1 2 3 4 5\n", 3, 2, "found 5");
    expectPoseError("0 0 0 0\nx 0 0 0\n", 3, 2, "joint 'x' is not a joint of the skeleton");
    expectPoseError("1.5 0 0 0\n", 3, 1, "'1.5' is not an integer");
    expectPoseError("3 0 0 0\n", 3, 1,
                    "joint index 3 is out of range: the skeleton has 3 joints (0..2)");
    expectPoseError("-1 0 0 0\n", 3, 1, "joint index -1 is out of range");
    expectPoseError("0 nan 0 0\n", 3, 1, "field 2 (angleX) 'nan' is not a finite number");
    expectPoseError("0 0 inf 0\n", 3, 1, "field 3 (angleY) 'inf' is not a finite number");
    expectPoseError("0 0 0 9e99\n", 3, 1,
                    "field 4 (angleZ) '9e99' is outside the range of a float");
    expectPoseError("0 0 0 1\n2 0 0 12deg\n", 3, 2, "'12deg' is not a number");
    expectPoseError(std::string("0 0 0 0\n\0", 9), 3, 2, "NUL byte");
    expectPoseError("0 0 0 0\n" + std::string(5000, '1') + "\n", 3, 2, "longer than the limit");
}

TEST(PoseFile, FormatReadsBackExactly) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-720.0f, 720.0f);
    for (int trial = 0; trial < 200; ++trial) {
        Pose p;
        p.angles.resize(1 + rng() % 30);
        for (auto& a : p.angles) {
            a = glm::vec3(u(rng), u(rng), u(rng));
        }
        p.angles[0] = glm::vec3(-0.0f, 1e-30f, 0.1f);
        Pose q;
        Diagnostic d;
        ASSERT_TRUE(skel::parsePose(skel::formatPose(p), "f.pose", p.angles.size(), q, d))
            << d.str();
        ASSERT_EQ(p, q);
    }
}

TEST(PoseHeader, RecordsTheSkeletonAndReadersSkipIt) {
    const Pose p{{glm::vec3(1, 2, 3), glm::vec3(0), glm::vec3(-4, 0, 5)}};
    const std::string text = skel::formatPose(p, "data/models/human.skel");
    EXPECT_EQ(text.substr(0, text.find('\n') + 1), "# pose for human.skel (3 joints)\n");
    Pose q;
    Diagnostic d;
    ASSERT_TRUE(skel::parsePose(text, "f.pose", 3, q, d)) << d.str();
    EXPECT_EQ(p, q);
    const skel::PoseOrigin o = skel::findPoseOrigin(text);
    EXPECT_EQ(o.skeleton, "human.skel");
    EXPECT_EQ(o.jointCount, 3u);
    EXPECT_EQ(o.line, 1);
    EXPECT_EQ(skel::formatPose(p).find("# pose for"), std::string::npos) << "no name, no header";

    EXPECT_EQ(skel::poseHeader("one.skel", 1), "# pose for one.skel (1 joint)\n");
    EXPECT_EQ(skel::poseHeader("/tmp/a b\nc.bvh", 0), "# pose for a b?c.bvh (0 joints)\n");
    EXPECT_EQ(skel::findPoseOrigin(skel::poseHeader("one.skel", 1)).jointCount, 1u);
    const skel::PoseOrigin spaced = skel::findPoseOrigin(
        "\xEF\xBB\xBF\n  # other\r\n"
        "# pose for My (Big) Rig.bvh (40 joints) \r\n"
        "0 0 0 0\n");
    EXPECT_EQ(spaced.skeleton, "My (Big) Rig.bvh");
    EXPECT_EQ(spaced.jointCount, 40u);
    EXPECT_EQ(spaced.line, 3);
}

TEST(PoseHeader, AnythingElseIsAPlainComment) {
    for (const char* text : {
             "0 0 0 0\n# pose for late.skel (3 joints)\n",  // after a joint line
             "# pose for x.skel\n",
             "# pose for x.skel (3 bones)\n",
             "# pose for x.skel (1 joints)\n",
             "# pose for x.skel (-3 joints)\n",
             "# pose for x.skel (3joints)\n",
             "# pose for  (3 joints)x\n",
             "#pose for x.skel (3 joints)\n",
             "",
         }) {
        EXPECT_EQ(skel::findPoseOrigin(text).line, 0) << text;
    }
}

namespace {

// A chain of n .skel joints, loaded under `name`.
void chain(SkeletalModel& m, std::size_t n, const std::string& name) {
    std::string text = "0 0 0 -1\n";
    for (std::size_t i = 1; i < n; ++i) {
        text += "0 1 0 " + std::to_string(i - 1) + "\n";
    }
    Diagnostic d;
    ASSERT_TRUE(m.loadSkeletonFromText(text, name, &d)) << d.str();
}

}  // namespace

TEST(PoseHeader, ALoadWarnsWhenThePoseWasSavedForAnotherSkeleton) {
    SkeletalModel saved;
    chain(saved, 3, "models/arm.skel");
    ASSERT_TRUE(saved.setJointTransform(1, 10, 0, 0));
    const std::string path = skeltest::tmpPath("arm.pose");
    Diagnostic d;
    ASSERT_TRUE(saved.savePose(path.c_str(), &d)) << d.str();
    EXPECT_EQ(skeltest::readAll(path).rfind("# pose for arm.skel (3 joints)\n", 0), 0u);

    // The same skeleton, from another folder: no warning.
    std::vector<std::string> warnings{"stale"};
    SkeletalModel same;
    chain(same, 3, "/elsewhere/arm.skel");
    ASSERT_TRUE(same.loadPose(path.c_str(), &d, &warnings)) << d.str();
    EXPECT_TRUE(warnings.empty());
    EXPECT_EQ(same.jointAngles(1), glm::vec3(10, 0, 0));

    // Another name, the same count: it loads, with a warning at the header.
    SkeletalModel renamed;
    chain(renamed, 3, "leg.skel");
    ASSERT_TRUE(renamed.loadPose(path.c_str(), &d, &warnings)) << d.str();
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], path +
                               ":1: warning: the pose was saved for arm.skel (3 joints), not for "
                               "this skeleton, leg.skel (3 joints)");
    EXPECT_EQ(renamed.jointAngles(1), glm::vec3(10, 0, 0));

    // More joints: it still fits, so it loads and warns.
    SkeletalModel bigger;
    chain(bigger, 5, "arm.skel");
    ASSERT_TRUE(bigger.loadPose(path.c_str(), &d, &warnings)) << d.str();
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("saved for arm.skel (3 joints), not for this skeleton, arm.skel "
                               "(5 joints)"),
              std::string::npos)
        << warnings[0];

    // Fewer: the error it always gave, and which skeleton the pose is of.
    SkeletalModel smaller;
    chain(smaller, 1, "arm.skel");
    EXPECT_FALSE(smaller.loadPose(path.c_str(), &d, &warnings));
    EXPECT_TRUE(warnings.empty());
    EXPECT_EQ(d.str(), path +
                           ":4: error: joint index 1 is out of range: the skeleton has 1 joint "
                           "(0..0); the pose was saved for arm.skel (3 joints)");

    // A pose without a header (an older file) loads without a word.
    ASSERT_TRUE(renamed.loadPoseFromText("1 0 0 5\n", "old.pose", &d, &warnings)) << d.str();
    EXPECT_TRUE(warnings.empty());
}

TEST(PoseFile, ShortestFloatIsShort) {
    EXPECT_EQ(skel::shortestFloat(0.1f), "0.1");
    EXPECT_EQ(skel::shortestFloat(-45.0f), "-45");
    EXPECT_EQ(skel::shortestFloat(0.0f), "0");
}

TEST(AtomicWrite, WritesAndReplaces) {
    const std::string path = skeltest::tmpPath("atomic.pose");
    Diagnostic d;
    ASSERT_TRUE(skel::writeFileAtomically(path, "first\n", d)) << d.str();
    ASSERT_TRUE(skel::writeFileAtomically(path, "second\n", d)) << d.str();
    EXPECT_EQ(skeltest::readAll(path), "second\n");
}

TEST(AtomicWrite, FailureKeepsTheOldFile) {
    const std::string path = skeltest::tmpPath("keep.pose");
    Diagnostic d;
    ASSERT_TRUE(skel::writeFileAtomically(path, "old\n", d));
    // Renaming a file over a directory fails: the target is left alone.
    const std::string dir = skeltest::tmpPath("a-directory");
    std::filesystem::create_directories(dir);
    EXPECT_FALSE(skel::writeFileAtomically(dir, "new\n", d));
    EXPECT_EQ(d.file, dir);
    EXPECT_TRUE(std::filesystem::is_directory(dir));
    // A folder that does not exist: nothing is written anywhere.
    EXPECT_FALSE(skel::writeFileAtomically(skeltest::tmpPath("no/such/dir/x.pose"), "new\n", d));
    EXPECT_NE(d.message.find("No such file"), std::string::npos) << d.str();
    EXPECT_EQ(skeltest::readAll(path), "old\n");
    // No temporary files are left behind.
    for (const auto& e : std::filesystem::directory_iterator(skeltest::tmpDir())) {
        EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
    }
}

TEST(AtomicWrite, ReadOnlyPlaceIsAnErrorNamingTheTarget) {
    // In /proc no temporary can be created: the error names the target, and
    // the target is unchanged.
    Diagnostic d;
    EXPECT_FALSE(skel::writeFileAtomically("/proc/version", "x", d));
    EXPECT_EQ(d.file, "/proc/version");
    EXPECT_NE(skeltest::readAll("/proc/version"), "x");
}

// A .pose file is parsed as it is read: an endless input whose first line is
// bad is refused there (reading to the end would mean reading 64 MiB).
TEST(PoseFile, ABadLineStopsTheReadingThere) {
    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeleton(skeltest::dataPath("human.skel").c_str()));
    Diagnostic d;
    const std::size_t written = skeltest::bytesWrittenToEndlessPipe(
        "# pose\n3 0 zero 45\n", "1 0 0 0\n", [&](const std::string& path) {
            EXPECT_FALSE(m.loadPose(path.c_str(), &d));
            d.file = "pipe";
        });
    EXPECT_EQ(d.str(), "pipe:2: error: field 3 (angleY) 'zero' is not a number");
    EXPECT_LT(written, std::size_t{1} << 20) << "read on after the bad line";
    EXPECT_EQ(m.pose(), Pose{std::vector<glm::vec3>(13, glm::vec3(0.0f))});
}

// Fed in pieces cut anywhere, a pose text gives the pose and the message the
// whole text gives: the data poses, and random damage to them.
TEST(PoseFile, PiecesCutAnywhereParseAsTheWholeText) {
    std::vector<std::string> texts;
    for (const auto& entry : std::filesystem::directory_iterator(skeltest::dataPath("poses"))) {
        texts.push_back(skeltest::readAll(entry.path().string()));
    }
    ASSERT_GE(texts.size(), 4u);
    std::mt19937 rng(28);
    const std::string junk = "x#-.\n\r \t9e\xEF\xBB\xBF";
    for (std::size_t i = 0, n = texts.size(); i < n; ++i) {
        for (int k = 0; k < 50; ++k) {
            std::string t = texts[i];
            for (int edits = 0; edits < 3 && !t.empty(); ++edits) {
                const std::size_t at = rng() % t.size();
                t[at] = junk[rng() % junk.size()];
            }
            texts.push_back(t);
        }
    }
    std::vector<skel::PoseJoint> joints(13);
    std::vector<std::string> names(13);
    for (std::size_t j = 0; j < joints.size(); ++j) {
        names[j] = "joint" + std::to_string(j);
        joints[j].name = names[j];
    }
    for (const std::string& text : texts) {
        Pose whole;
        Diagnostic wd;
        const bool ok = skel::parsePose(text, "p.pose", joints, whole, wd);
        for (const std::size_t size : {1, 2, 7, 64, 4096}) {
            skel::PoseParser parser("p.pose", joints);
            Diagnostic d;
            bool fed = true;
            for (std::size_t at = 0; fed && at < text.size(); at += size) {
                fed = parser.feed(std::string_view(text).substr(at, size), d);
            }
            Pose pieces;
            ASSERT_EQ(fed && parser.finish(pieces, d), ok) << size << ": " << text;
            EXPECT_EQ(ok ? "" : d.str(), ok ? "" : wd.str()) << size;
            if (ok) {
                EXPECT_EQ(pieces, whole) << size;
            }
        }
    }
}

TEST(PoseFile, AnAngleTooSmallForAFloatReadsAsZero) {
    Pose p;
    Diagnostic d;
    ASSERT_TRUE(skel::parsePose("1 1e-50 -1e-50 5\n", "p.pose", 2, p, d)) << d.str();
    EXPECT_EQ(p.angles[1], glm::vec3(0, 0, 5));
    EXPECT_TRUE(std::signbit(p.angles[1].y));
    expectPoseError("0 1e-50 1e39 0\n", 1, 1, "field 3 (angleY) '1e39' is outside the range");
}
