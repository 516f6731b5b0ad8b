// Euler angles, the .pose format and atomic saving.
#include "skeleton/Pose.h"

#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "TestUtil.h"
#include "skeleton/Files.h"

using skel::Diagnostic;
using skel::Pose;

namespace {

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
        const glm::mat3 back = skel::eulerXYZDegrees(skel::eulerXYZFromMatrix(r));
        for (int c = 0; c < 3; ++c) {
            ASSERT_TRUE(skeltest::near(back[c], r[c], 2e-4f)) << a.x << " " << a.y << " " << a.z;
        }
    }
    // Gimbal lock still gives back the rotation.
    for (const float y : {90.0f, -90.0f}) {
        const glm::mat3 r = skel::eulerXYZDegrees({30, y, 40});
        const glm::mat3 back = skel::eulerXYZDegrees(skel::eulerXYZFromMatrix(r));
        for (int c = 0; c < 3; ++c) {
            EXPECT_TRUE(skeltest::near(back[c], r[c], 1e-3f));
        }
    }
    EXPECT_TRUE(skeltest::near(skel::eulerXYZFromMatrix(skel::eulerXYZDegrees({10, 20, 30})),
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
