// Scale: a million joints, a 10,000-deep chain, and the depth limit. These
// check results and memory shape, never time (timings live in bench/).
#include <string>

#include "TestUtil.h"
#include "skeleton/model/SkeletalModel.h"

namespace {

// Many copies of a 13-joint human figure under one root.
std::string manyFigures(int figures) {
    static const int kParents[] = {-1, 0, 1, 2, 3, 4, 2, 6, 7, 0, 9, 0, 11};
    std::string text = "0 0 0 -1\n";
    text.reserve(static_cast<std::size_t>(figures) * 13 * 20);
    for (int f = 0; f < figures; ++f) {
        const int base = 1 + f * 13;
        for (int k = 0; k < 13; ++k) {
            const int parent = kParents[k] < 0 ? 0 : base + kParents[k];
            text += "0.01 -0.02 0.003 " + std::to_string(parent) + "\n";
        }
    }
    return text;
}

std::string chain(int joints) {
    std::string text = "0 0 0 -1\n";
    for (int i = 1; i < joints; ++i) {
        text += "0 0.001 0 " + std::to_string(i - 1) + "\n";
    }
    return text;
}

}  // namespace

TEST(Scale, AMillionJoints) {
    const int figures = 1'000'000 / 13;
    SkeletalModel m;
    skel::Diagnostic d;
    ASSERT_TRUE(m.loadSkeletonFromText(manyFigures(figures), "big.skel", &d)) << d.str();
    m.computeTransforms();
    const std::size_t n = 1 + static_cast<std::size_t>(figures) * 13;
    ASSERT_EQ(m.jointCount(), n);
    ASSERT_EQ(m.jointMatList.size(), n);
    ASSERT_EQ(m.boneMatList.size(), n - 1);
    // The ankle of the last figure: 5 steps down its leg from the figure's head.
    const glm::vec3 ankle(m.jointMatList[n - 13 + 5][3]);
    EXPECT_TRUE(skeltest::near(ankle, glm::vec3(0.06f, -0.12f, 0.018f), 1e-6f));
    ASSERT_TRUE(m.setJointTransform(static_cast<int>(n - 13), 0, 0, 90));
    EXPECT_TRUE(skeltest::allFinite(m.jointMatList.back()));
}

TEST(Scale, TenThousandDeepChain) {
    SkeletalModel m;
    skel::Diagnostic d;
    ASSERT_TRUE(m.loadSkeletonFromText(chain(10'000), "chain.skel", &d)) << d.str();
    m.computeTransforms();
    EXPECT_EQ(m.maxDepth(), 9'999);
    EXPECT_NEAR(m.jointMatList.back()[3].y, 9.999f, 1e-3f);
    // Bend every joint a little: the tip curls, and every matrix stays finite.
    skel::Pose pose = m.pose();
    for (auto& a : pose.angles) {
        a = glm::vec3(0, 0, 0.03f);
    }
    ASSERT_TRUE(m.applyPose(pose));
    for (const auto& w : m.jointMatList) {
        ASSERT_TRUE(skeltest::allFinite(w));
    }
    EXPECT_LT(m.jointMatList.back()[3].y, 9.99f);
}

TEST(Scale, DeepestAllowedChainWorksAndDeeperIsRejected) {
    SkeletalModel m;
    skel::Diagnostic d;
    ASSERT_TRUE(m.loadSkeletonFromText(chain(skel::kMaxDepth + 1), "limit.skel", &d)) << d.str();
    EXPECT_EQ(m.maxDepth(), skel::kMaxDepth);
    EXPECT_FALSE(m.loadSkeletonFromText(chain(skel::kMaxDepth + 2), "deeper.skel", &d));
    EXPECT_EQ(d.line, skel::kMaxDepth + 2);
    EXPECT_NE(d.message.find("deeper than the limit of 16384"), std::string::npos) << d.str();
    EXPECT_EQ(m.jointCount(), static_cast<std::size_t>(skel::kMaxDepth + 1))
        << "kept the old model";
    // A million-joint chain is rejected at load the same way, quickly.
    EXPECT_FALSE(m.loadSkeletonFromText(chain(1'000'000), "million-chain.skel", &d));
    EXPECT_NE(d.message.find("limit"), std::string::npos);
}

TEST(Scale, JointCountLimitIsNamed) {
    std::string text;
    text.reserve((skel::kMaxJoints + 1) * 9);
    text += "0 0 0 -1\n";
    for (std::size_t i = 1; i <= skel::kMaxJoints; ++i) {
        text += "0 0 0 0\n";
    }
    SkeletalModel m;
    skel::Diagnostic d;
    EXPECT_FALSE(m.loadSkeletonFromText(text, "huge.skel", &d));
    EXPECT_EQ(d.line, static_cast<int>(skel::kMaxJoints + 1));
    EXPECT_NE(d.message.find("too many joints: the limit is 5000000"), std::string::npos);
    EXPECT_TRUE(m.empty());
}
