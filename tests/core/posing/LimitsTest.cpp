// The .limits reader: every bad line named by line and column, nothing
// returned from a bad file, and the clamp it makes.
#include "skeleton/posing/Limits.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "ModelLoad.h"
#include "TestUtil.h"
#include "skeleton/model/SkeletalModel.h"

namespace {

// Three joints: Hips (rotations), Arm (Z and X rotations only), an End Site.
std::vector<skel::PoseJoint> joints() {
    skel::ChannelList zx;
    zx.list[0] = skel::Channel::kZrotation;
    zx.list[1] = skel::Channel::kXrotation;
    zx.count = 2;
    skel::ChannelList none;
    return {{"Hips", skel::skelChannels(), false}, {"Left Arm", zx, false}, {"End", none, true}};
}

}  // namespace

TEST(LimitsParse, BadLinesAreNamedByLineAndColumn) {
    const struct {
        const char* text;
        const char* where;
        const char* words;
    } cases[] = {
        {"Hips x 0\n", "t.limits:1:1:", "expected 4 fields"},
        {"# c\nHips w -1 1\n", "t.limits:2:6:", "axis 'w' is not x, y or z"},
        {"Hips xx -1 1\n", "t.limits:1:6:", "is not x, y or z"},
        {"Hand x -1 1\n", "t.limits:1:1:", "'Hand' is not a joint"},
        {"7 x -1 1\n", "t.limits:1:1:", "out of range"},
        {"Left Arm y -1 1\n", "t.limits:1:10:", "has no Yrotation channel"},
        {"End z -1 1\n", "t.limits:1:5:", "End Site"},
        {"Hips z  nan 1\n", "t.limits:1:9:", "min 'nan' is not a finite"},
        {"Hips z -1 one\n", "t.limits:1:11:", "max 'one' is not a number"},
        {"Hips z -400 1\n", "t.limits:1:8:", "outside [-360, 360]"},
        {"Hips z 10 -10\n", "t.limits:1:8:", "min 10 is greater than max -10"},
    };
    for (const auto& c : cases) {
        const std::string text = c.text;
        skel::JointLimits out;
        out.min.assign(1, glm::vec3(5.0f));
        skel::Diagnostic d;
        EXPECT_FALSE(skel::parseLimits(text, "t.limits", joints(), out, d)) << c.text;
        EXPECT_EQ(d.str().rfind(c.where, 0), 0u) << d.str();
        EXPECT_NE(d.str().find(": error: "), std::string::npos) << d.str();
        EXPECT_NE(d.message.find(c.words), std::string::npos) << d.str();
        EXPECT_EQ(out.min.size(), 1u) << "out was touched: " << c.text;
    }
}

TEST(LimitsParse, NulByteIsRefused) {
    const std::string text("Hips z 0 1\nHips\0 z 0 1\n", 23);
    skel::JointLimits out;
    skel::Diagnostic d;
    EXPECT_FALSE(skel::parseLimits(text, "t.limits", joints(), out, d));
    EXPECT_NE(d.message.find("NUL"), std::string::npos) << d.str();
    EXPECT_EQ(d.line, 2);
}

TEST(LimitsParse, NamesIndicesCommentsAndTheLaterLineWins) {
    const std::string text =
        "# limits\n\nLeft Arm z -10 20  # a bend\n0 X -1 1\nLeft Arm Z -5 5\n"
        "1 x 0 0\n";
    skel::JointLimits out;
    skel::Diagnostic d;
    ASSERT_TRUE(skel::parseLimits(text, "t.limits", joints(), out, d)) << d.str();
    const float inf = std::numeric_limits<float>::infinity();
    ASSERT_EQ(out.min.size(), 3u);
    EXPECT_EQ(out.min[0], glm::vec3(-1.0f, -inf, -inf));
    EXPECT_EQ(out.max[0], glm::vec3(1.0f, inf, inf));
    EXPECT_EQ(out.min[1], glm::vec3(0.0f, -inf, -5.0f));
    EXPECT_EQ(out.max[1], glm::vec3(0.0f, inf, 5.0f));
    EXPECT_EQ(out.clamp(1, glm::vec3(3.0f, 100.0f, -7.0f)), glm::vec3(0.0f, 100.0f, -5.0f));
    EXPECT_EQ(out.clamp(2, glm::vec3(9.0f)), glm::vec3(9.0f));
    EXPECT_EQ(out.clamp(3, glm::vec3(9.0f)), glm::vec3(9.0f)) << "out of range: unchanged";
    EXPECT_EQ(skel::JointLimits{}.clamp(0, glm::vec3(9.0f)), glm::vec3(9.0f));
}

// Clamping is idempotent and lands inside every limit, for any angles.
TEST(LimitsParse, ClampLandsInsideAndIsIdempotent) {
    skel::JointLimits l;
    l.min = {glm::vec3(-10.0f, -180.0f, 0.0f)};
    l.max = {glm::vec3(10.0f, 180.0f, 0.0f)};
    for (int i = -50; i <= 50; ++i) {
        const float f = static_cast<float>(i);
        const glm::vec3 a(7.3f * f, -11.1f * f, 3.0f * f);
        const glm::vec3 c = l.clamp(0, a);
        EXPECT_EQ(l.clamp(0, c), c);
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(c[k], l.min[0][k]);
            EXPECT_LE(c[k], l.max[0][k]);
            if (a[k] >= l.min[0][k] && a[k] <= l.max[0][k]) {
                EXPECT_EQ(c[k], a[k]);
            }
        }
    }
}

TEST(LimitsLoad, AFileForAModel) {
    SkeletalModel m;
    skeltest::loadFile(m, skeltest::bvhPath("cmu_01_01_zyx.bvh"));
    const std::string path = skeltest::writeTmp("arm.limits", "LeftForeArm x -150 0\n");
    skel::JointLimits out;
    skel::Diagnostic d;
    ASSERT_TRUE(skel::loadLimits(path, m, out, d)) << d.str();
    EXPECT_EQ(out.max[m.findJoint("LeftForeArm")].x, 0.0f);
    EXPECT_FALSE(skel::loadLimits(path + ".missing", m, out, d));
    EXPECT_NE(d.str().find(".missing"), std::string::npos) << d.str();
}
