// SkeletalModel: the tree it builds, hand-computed transforms, posing rules,
// and that nothing changes when an input is rejected.
#include "skeleton/model/SkeletalModel.h"

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <thread>
#include <type_traits>
#include <utility>

#include "TestUtil.h"
#include "skeleton/formats/DefaultSkeleton.h"

using skel::Diagnostic;
using skeltest::near;

namespace {

glm::vec3 position(const glm::mat4& m) {
    return glm::vec3(m[3]);
}

SkeletalModel load(const std::string& text) {
    SkeletalModel m;
    Diagnostic d;
    EXPECT_TRUE(m.loadSkeletonFromText(text, "t.skel", &d)) << d.str();
    m.computeTransforms();
    return m;
}

// A 3-joint chain: root at (1,0,0), then +1 in y, then +1 in y again.
const char* const kChain = "1 0 0 -1\n0 1 0 0\n0 1 0 1\n";

// Everything observable about a model, to prove a call changed nothing.
struct Snapshot {
    std::vector<glm::mat4> joints, bones;
    std::vector<glm::mat4> locals;
    skel::Pose pose;
    std::string source;
    bool operator==(const Snapshot& o) const {
        return joints == o.joints && bones == o.bones && locals == o.locals && pose == o.pose &&
               source == o.source;
    }
};
Snapshot snapshot(const SkeletalModel& m) {
    Snapshot s{m.jointMatList, m.boneMatList, {}, m.pose(), m.sourceName()};
    for (std::size_t j = 0; j < m.jointCount(); ++j) {
        s.locals.push_back(m.joint(j).transform);
    }
    return s;
}

}  // namespace

// The model hands out no mutable joint: not as joint(i), nor as a child of one.
static_assert(
    std::is_same_v<decltype(std::declval<const SkeletalModel&>().joint(0)), const Joint&>);
static_assert(std::is_same_v<decltype(std::declval<const Joint&>().children[0]), const Joint*>);
static_assert(
    std::is_same_v<decltype(*std::declval<const Joint&>().children.begin()), const Joint* const&>);

TEST(SkeletalModel, BuildsTheJointTree) {
    const SkeletalModel m = load("0 0 0 1\n0 0 0 -1\n0 0 0 1\n0 0 0 0\n");
    ASSERT_EQ(m.jointCount(), 4u);
    EXPECT_EQ(m.rootJoint(), &m.joint(1));
    EXPECT_EQ(m.rootIndex(), 1);
    const JointChildren& kids = m.joint(1).children;
    ASSERT_EQ(kids.size(), 2u);
    EXPECT_EQ(kids[0], &m.joint(0));  // file order
    EXPECT_EQ(kids[1], &m.joint(2));
    ASSERT_EQ(m.joint(0).children.size(), 1u);
    EXPECT_EQ(m.joint(0).children[0], &m.joint(3));
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(m.joint(i).index, i);
    }
    EXPECT_EQ(m.parent(3), 0);
    EXPECT_EQ(m.depth(3), 2);
    EXPECT_EQ(m.maxDepth(), 2);
}

TEST(SkeletalModel, LocalTransformIsTheFileTranslation) {
    const SkeletalModel m = load(kChain);
    EXPECT_EQ(m.joint(0).transform, glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)));
    EXPECT_EQ(m.joint(2).transform, glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)));
}

TEST(SkeletalModel, HandComputedChainAtRest) {
    const SkeletalModel m = load(kChain);
    ASSERT_EQ(m.jointMatList.size(), 3u);
    EXPECT_EQ(position(m.jointMatList[0]), glm::vec3(1, 0, 0));
    EXPECT_EQ(position(m.jointMatList[1]), glm::vec3(1, 1, 0));
    EXPECT_EQ(position(m.jointMatList[2]), glm::vec3(1, 2, 0));
}

TEST(SkeletalModel, HandComputedChainWithRotations) {
    SkeletalModel m = load(kChain);
    // Root turns 90 degrees about z: +y becomes -x.
    ASSERT_TRUE(m.setJointTransform(0, 0, 0, 90));
    EXPECT_TRUE(near(position(m.jointMatList[1]), {0, 0, 0}, 1e-6f));
    EXPECT_TRUE(near(position(m.jointMatList[2]), {-1, 0, 0}, 1e-6f));
    // Joint 1 turns 90 about x as well: its child's +y becomes +z in joint 1's
    // frame, and the root's z-rotation leaves z alone.
    ASSERT_TRUE(m.setJointTransform(1, 90, 0, 0));
    EXPECT_TRUE(near(position(m.jointMatList[0]), {1, 0, 0}, 1e-6f));
    EXPECT_TRUE(near(position(m.jointMatList[1]), {0, 0, 0}, 1e-6f));
    EXPECT_TRUE(near(position(m.jointMatList[2]), {0, 0, 1}, 1e-6f));
    // Orientation is carried too: joint 2's x axis is the root's rotated x.
    EXPECT_TRUE(near(glm::vec3(m.jointMatList[2][0]), {0, 1, 0}, 1e-6f));
}

TEST(SkeletalModel, HandComputedBones) {
    const SkeletalModel m = load(kChain);
    ASSERT_EQ(m.boneMatList.size(), 2u);
    // Bone 0: from (1,0,0) to (1,1,0); length 1, radius 0.01.
    const glm::mat4& b = m.boneMatList[0];
    EXPECT_TRUE(near(glm::vec3(b * glm::vec4(0, 0, -0.5f, 1)), {1, 0, 0}, 1e-6f));
    EXPECT_TRUE(near(glm::vec3(b * glm::vec4(0, 0, 0.5f, 1)), {1, 1, 0}, 1e-6f));
    EXPECT_TRUE(near(glm::vec3(b * glm::vec4(0, 0, 1, 0)), {0, 1, 0}, 1e-6f));
    EXPECT_FLOAT_EQ(glm::length(glm::vec3(b * glm::vec4(1, 0, 0, 0))), 0.01f);
    EXPECT_FLOAT_EQ(glm::length(glm::vec3(b * glm::vec4(0, 1, 0, 0))), 0.01f);
    EXPECT_EQ(m.boneChild(0), 1);
    EXPECT_EQ(m.boneChild(1), 2);
}

TEST(SkeletalModel, BonesAreOrderedByChildIndexWhateverTheRoot) {
    // Root is joint 2: bones are for children 0, 1, 3 in that order.
    const SkeletalModel m = load("0 1 0 2\n1 0 0 2\n0 0 0 -1\n0 0 1 1\n");
    ASSERT_EQ(m.boneCount(), 3u);
    const int children[] = {0, 1, 3};
    for (int k = 0; k < 3; ++k) {
        const int c = children[k];
        EXPECT_EQ(m.boneChild(k), c);
        const glm::mat4& b = m.boneMatList[k];
        EXPECT_TRUE(near(glm::vec3(b * glm::vec4(0, 0, -0.5f, 1)),
                         position(m.jointMatList[m.parent(c)]), 1e-6f));
        EXPECT_TRUE(
            near(glm::vec3(b * glm::vec4(0, 0, 0.5f, 1)), position(m.jointMatList[c]), 1e-6f));
    }
}

namespace {

// The section 3.2 recipe, written the plain way with glm::cross/normalize.
glm::mat4 recipeBone(const glm::vec3& offset) {
    const glm::vec3 z = glm::normalize(offset);
    glm::vec3 r(0, 0, 1);
    if (glm::length(glm::cross(z, r)) < 1e-4f) {
        r = glm::vec3(0, 1, 0);
    }
    const glm::vec3 y = glm::normalize(glm::cross(z, r));
    const glm::vec3 x = glm::normalize(glm::cross(y, z));
    return glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(z, 0), glm::vec4(0, 0, 0, 1)) *
           glm::scale(glm::mat4(1.0f), glm::vec3(0.01f, 0.01f, glm::length(offset))) *
           glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 0.5f));
}

}  // namespace

TEST(BoneMatrix, FollowsTheAssignmentRecipe) {
    // boneLocalMatrix multiplies the recipe out; it must agree with the
    // literal recipe for every direction and length, and near +-z (where r
    // switches to (0,1,0)) too.
    EXPECT_TRUE(near(skel::boneLocalMatrix(glm::vec3(0.3f, -0.4f, 0.2f)),
                     recipeBone(glm::vec3(0.3f, -0.4f, 0.2f)), 1e-6f));
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::uniform_real_distribution<float> scale(-4.0f, 1.0f);
    for (int i = 0; i < 20000; ++i) {
        glm::vec3 dir(u(rng), u(rng), u(rng));
        if (i % 4 == 0) {  // Close to the z axis, on both sides of the switch.
            dir = glm::vec3(dir.x * 2e-4f, dir.y * 2e-4f, dir.z < 0 ? -1.0f : 1.0f);
        }
        if (glm::length(dir) == 0.0f) {
            continue;
        }
        const glm::vec3 offset = dir * std::pow(10.0f, scale(rng));
        const glm::mat4 want = recipeBone(offset);
        const glm::mat4 got = skel::boneLocalMatrix(offset);
        const float len = glm::length(offset);
        for (int c = 0; c < 4; ++c) {
            // Columns scale with the bone radius (0, 1) or the length (2, 3).
            const float tol = (c < 2 ? 0.01f : len) * 2e-6f;
            ASSERT_TRUE(near(glm::vec3(got[c]), glm::vec3(want[c]), tol))
                << "offset " << offset.x << " " << offset.y << " " << offset.z << " column " << c;
        }
    }
}

TEST(BoneMatrix, ParallelToRIsFinite) {
    for (const glm::vec3 offset :
         {glm::vec3(0, 0, 0.5f), glm::vec3(0, 0, -2), glm::vec3(1e-7f, 0, 1)}) {
        const glm::mat4 b = skel::boneLocalMatrix(offset);
        EXPECT_TRUE(skeltest::allFinite(b));
        EXPECT_TRUE(near(glm::vec3(b * glm::vec4(0, 0, 0.5f, 1)), offset, 1e-6f));
        EXPECT_TRUE(near(glm::vec3(b * glm::vec4(0, 0, -0.5f, 1)), glm::vec3(0), 1e-6f));
        EXPECT_NEAR(glm::length(glm::vec3(b * glm::vec4(1, 0, 0, 0))), 0.01f, 1e-7f);
        EXPECT_NEAR(glm::length(glm::vec3(b * glm::vec4(0, 1, 0, 0))), 0.01f, 1e-7f);
        // Still a proper (right-handed) frame.
        EXPECT_GT(glm::determinant(glm::mat3(b)), 0.0f);
    }
}

TEST(BoneMatrix, ZeroLengthDrawsNothing) {
    const glm::mat4 b = skel::boneLocalMatrix(glm::vec3(0));
    EXPECT_TRUE(skeltest::allFinite(b));
    EXPECT_EQ(glm::mat3(b), glm::mat3(0.0f));
    EXPECT_EQ(b * glm::vec4(0.3f, -1, 0.5f, 1), glm::vec4(0, 0, 0, 1));
    SkeletalModel m = load("0 0 0 -1\n0 0 0 0\n");
    EXPECT_TRUE(skeltest::allFinite(m.boneMatList[0]));
}

// An offset so short that 1 / its length overflows a float (a fuzzed glTF
// file's) is a zero-length bone; just above kShortestBone it is a bone.
TEST(BoneMatrix, TooShortToNormaliseDrawsNothing) {
    for (const float c : {1e-20f, -2.2e-19f, 1e-38f, 1e-45f}) {
        for (const glm::vec3 offset : {glm::vec3(0, 0, c), glm::vec3(c, c, 0), glm::vec3(c)}) {
            const glm::mat4 b = skel::boneLocalMatrix(offset);
            EXPECT_TRUE(skeltest::allFinite(b)) << c;
            EXPECT_EQ(glm::mat3(b)[0], glm::vec3(0.0f)) << c;
        }
    }
    const glm::mat4 b = skel::boneLocalMatrix(glm::vec3(0, 0, 2 * skel::kShortestBone));
    EXPECT_TRUE(skeltest::allFinite(b));
    EXPECT_NEAR(glm::length(glm::vec3(b[0])), skel::kBoneRadius, 1e-7f);
}

TEST(Posing, SetsNeverAccumulates) {
    SkeletalModel m = load(kChain);
    ASSERT_TRUE(m.setJointTransform(1, 10, 20, 30));
    const auto once = m.jointMatList;
    const auto onceLocal = m.joint(1).transform;
    ASSERT_TRUE(m.setJointTransform(1, 10, 20, 30));
    EXPECT_EQ(m.jointMatList, once);
    EXPECT_EQ(m.joint(1).transform, onceLocal);
    EXPECT_EQ(m.jointAngles(1), glm::vec3(10, 20, 30));
}

TEST(Posing, ZeroRestoresTheRestPose) {
    SkeletalModel m = load(kChain);
    const auto rest = snapshot(m);
    ASSERT_TRUE(m.setJointTransform(0, 45, -30, 12));
    ASSERT_TRUE(m.setJointTransform(1, 1, 2, 3));
    ASSERT_TRUE(m.setJointTransform(0, 0, 0, 0));
    ASSERT_TRUE(m.setJointTransform(1, 0, 0, 0));
    EXPECT_TRUE(snapshot(m) == rest);
}

// A load leaves every angle zero; the first turn sets one joint's only.
TEST(Posing, AnglesStartAtZeroAndTurnOneJointAtATime) {
    SkeletalModel m = load(kChain);
    EXPECT_EQ(m.pose().angles, std::vector<glm::vec3>(3, glm::vec3(0)));
    for (int j = 0; j < 3; ++j) {
        EXPECT_EQ(m.jointAngles(j), glm::vec3(0));
    }
    ASSERT_TRUE(m.setJointTransform(1, 5, 6, 7));
    EXPECT_EQ(m.pose().angles,
              (std::vector<glm::vec3>{glm::vec3(0), glm::vec3(5, 6, 7), glm::vec3(0)}));
    EXPECT_EQ(m.jointAngles(2), glm::vec3(0));
    EXPECT_EQ(m.jointAngles(1), glm::vec3(5, 6, 7));
}

TEST(Posing, KeepsTheTranslation) {
    SkeletalModel m = load(kChain);
    ASSERT_TRUE(m.setJointTransform(2, 33, 44, 55));
    EXPECT_EQ(glm::vec4(m.joint(2).transform[3]), glm::vec4(0, 1, 0, 1));
    EXPECT_TRUE(near(glm::mat3(m.joint(2).transform), skel::eulerXYZDegrees({33, 44, 55}), 0));
}

TEST(Posing, BadIndexOrAngleChangesNothing) {
    SkeletalModel m = load(kChain);
    ASSERT_TRUE(m.setJointTransform(1, 5, 6, 7));
    const auto before = snapshot(m);
    Diagnostic d;
    EXPECT_FALSE(m.setJointTransform(3, 0, 0, 0, &d));
    EXPECT_EQ(d.message, "joint index 3 is out of range: valid joints are 0..2");
    EXPECT_FALSE(m.setJointTransform(-1, 0, 0, 0, &d));
    EXPECT_FALSE(m.setJointTransform(1, std::nanf(""), 0, 0, &d));
    EXPECT_EQ(d.message, "joint angles must be finite numbers of degrees");
    EXPECT_FALSE(m.setJointTransform(1, 0, INFINITY, 0, &d));
    EXPECT_FALSE(m.setJointTransform(1, 0, 0, -INFINITY, &d));
    EXPECT_TRUE(snapshot(m) == before);
    SkeletalModel empty;
    EXPECT_FALSE(empty.setJointTransform(0, 0, 0, 0, &d));
    EXPECT_NE(d.message.find("no skeleton is loaded"), std::string::npos);
}

TEST(Loading, FailedLoadKeepsTheModelExactly) {
    SkeletalModel m = load(kChain);
    ASSERT_TRUE(m.setJointTransform(1, 5, 6, 7));
    const auto before = snapshot(m);
    const Joint* root = m.rootJoint();
    Diagnostic d;
    EXPECT_FALSE(m.loadSkeletonFromText("0 0 0 -1\n0 0 0 5\n", "bad.skel", &d));
    EXPECT_EQ(d.str(),
              "bad.skel:2: error: parent index 5 is out of range: the file has 2 joints (0..1)");
    EXPECT_FALSE(m.loadSkeleton(skeltest::tmpPath("missing.skel").c_str(), &d));
    EXPECT_FALSE(m.loadSkeleton(nullptr, &d));
    EXPECT_TRUE(snapshot(m) == before);
    EXPECT_EQ(m.rootJoint(), root);
}

TEST(Loading, ABadLineStopsTheReadingThere) {
    // A writer that would go on for ever: a bad first line, then good lines
    // until the reader closes the pipe. Reading to the end would mean reading
    // to the 512 MiB limit.
    Diagnostic d;
    std::string path;
    const std::size_t written = skeltest::bytesWrittenToEndlessPipe(
        "0 0 garbage -1\n", "0.125 0.25 0.5 0\n", [&](const std::string& p) {
            path = p;
            SkeletalModel m;
            EXPECT_FALSE(m.loadSkeleton(p.c_str(), &d));
        });
    EXPECT_EQ(d.str(), path + ":1: error: field 3 (tz) 'garbage' is not a number");
    EXPECT_LT(written, std::size_t{1} << 20) << "read on after the bad line";
}

TEST(Loading, SuccessfulLoadReplacesAndResetsThePose) {
    SkeletalModel m = load(kChain);
    ASSERT_TRUE(m.setJointTransform(1, 5, 6, 7));
    const std::string path = skeltest::writeTmp("two.skel", "0 0 0 -1\n1 0 0 0\n");
    Diagnostic d;
    ASSERT_TRUE(m.loadSkeleton(path.c_str(), &d)) << d.str();
    EXPECT_EQ(m.jointCount(), 2u);
    EXPECT_EQ(m.sourceName(), path);
    EXPECT_EQ(m.pose().angles, std::vector<glm::vec3>(2, glm::vec3(0)));
}

// A load builds the tree and computes the matrices: the lists are never left
// empty, and hold the new model's rest pose whatever was in them before.
TEST(Loading, ALoadComputesTheMatrices) {
    SkeletalModel m = load(kChain);
    ASSERT_TRUE(m.setJointTransform(1, 5, 6, 7));
    ASSERT_EQ(m.jointMatList.size(), 3u);
    ASSERT_TRUE(m.loadSkeletonFromText("0 0 0 -1\n1 0 0 0\n", "two.skel"));
    ASSERT_EQ(m.jointMatList.size(), 2u);
    ASSERT_EQ(m.boneMatList.size(), 1u);
    EXPECT_EQ(m.jointMatList[1], glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)));
    EXPECT_EQ(m.boneMatList[0], skel::boneLocalMatrix(glm::vec3(1, 0, 0)));
    // A pose change computes them too.
    ASSERT_TRUE(m.loadSkeletonFromText("0 0 0 -1\n1 0 0 0\n", "two.skel"));
    ASSERT_TRUE(m.setJointTransform(0, 0, 0, 90));
    ASSERT_EQ(m.jointMatList.size(), 2u);
    EXPECT_NEAR(m.jointMatList[1][3].y, 1.0f, 1e-6f);
}

TEST(Loading, DataModelsAndTheDefaultLoad) {
    for (const char* name : {"human.skel", "quadruped.skel", "hand.skel", "snake.skel"}) {
        SkeletalModel m;
        Diagnostic d;
        EXPECT_TRUE(m.loadSkeleton(skeltest::dataPath(name).c_str(), &d)) << d.str();
        EXPECT_GT(m.jointCount(), 12u) << name;
    }
    SkeletalModel human;
    ASSERT_TRUE(
        human.loadSkeletonFromText(skel::defaultSkeletonText(), skel::kDefaultSkeletonName));
    human.computeTransforms();
    // The Figure 2 hierarchy.
    const std::vector<int> figure2 = {-1, 0, 1, 2, 3, 4, 2, 6, 7, 0, 9, 0, 11};
    ASSERT_EQ(human.jointCount(), figure2.size());
    for (int i = 0; i < 13; ++i) {
        EXPECT_EQ(human.parent(i), figure2[i]) << "joint " << i;
    }
    // Human proportions: about 0.9 units from head to ankle, root near (0, 0.24, 0.5).
    EXPECT_TRUE(near(position(human.jointMatList[0]), {0, 0.24f, 0.5f}, 0.05f));
    float lowest = 1;
    for (const auto& j : human.jointMatList) {
        lowest = std::min(lowest, j[3].y);
    }
    EXPECT_NEAR(0.24f - lowest, 0.88f, 0.06f);
}

TEST(Poses, DataPosesLoadOnTheirModels) {
    const std::pair<const char*, const char*> pairs[] = {
        {"human.skel", "poses/human-kick.pose"},
        {"human.skel", "poses/human-wave.pose"},
        {"quadruped.skel", "poses/quadruped-sit.pose"},
        {"hand.skel", "poses/hand-fist.pose"},
        {"snake.skel", "poses/snake-coil.pose"}};
    for (const auto& [skelName, poseName] : pairs) {
        SkeletalModel m;
        Diagnostic d;
        ASSERT_TRUE(m.loadSkeleton(skeltest::dataPath(skelName).c_str(), &d)) << d.str();
        ASSERT_TRUE(m.loadPose(skeltest::dataPath(poseName).c_str(), &d)) << d.str();
        EXPECT_NE(m.pose(), skel::Pose{std::vector<glm::vec3>(m.jointCount(), glm::vec3(0))});
    }
}

TEST(Poses, ApplyLoadAndSaveRoundTrip) {
    SkeletalModel m = load(kChain);
    const std::string path = skeltest::writeTmp("chain.pose", "# test\n1 0 0 90\n2 10 0 0\n");
    Diagnostic d;
    ASSERT_TRUE(m.loadPose(path.c_str(), &d)) << d.str();
    EXPECT_EQ(m.jointAngles(1), glm::vec3(0, 0, 90));
    EXPECT_EQ(m.jointAngles(0), glm::vec3(0));
    const auto posed = snapshot(m);
    const std::string saved = skeltest::tmpPath("saved.pose");
    ASSERT_TRUE(m.savePose(saved.c_str(), &d)) << d.str();
    SkeletalModel other = load(kChain);
    ASSERT_TRUE(other.loadPose(saved.c_str(), &d)) << d.str();
    EXPECT_TRUE(snapshot(other).joints == posed.joints);
    EXPECT_EQ(other.pose(), m.pose());
}

TEST(Poses, BadPoseFileChangesNothing) {
    SkeletalModel m = load(kChain);
    ASSERT_TRUE(m.setJointTransform(2, 1, 2, 3));
    const auto before = snapshot(m);
    // The first line is fine; the file as a whole is not, so it is not applied.
    const std::string path = skeltest::writeTmp("bad.pose", "0 0 0 45\n1 0 0 x\n");
    Diagnostic d;
    EXPECT_FALSE(m.loadPose(path.c_str(), &d));
    EXPECT_EQ(d.str(), path + ":2: error: field 4 (angleZ) 'x' is not a number");
    EXPECT_FALSE(m.applyPose(skel::Pose{{glm::vec3(0)}}, &d));
    EXPECT_NE(d.message.find("the pose has 1 joints but the skeleton has 3"), std::string::npos);
    EXPECT_FALSE(m.applyPose(skel::Pose{{glm::vec3(0), glm::vec3(NAN), glm::vec3(0)}}, &d));
    EXPECT_TRUE(snapshot(m) == before);
}

TEST(Ownership, MoveTransfersAndEmptyModelsAreSafe) {
    SkeletalModel a = load(kChain);
    const Joint* root = a.rootJoint();
    SkeletalModel b = std::move(a);
    EXPECT_EQ(b.rootJoint(), root);
    EXPECT_EQ(b.jointCount(), 3u);
    SkeletalModel c;
    c = std::move(b);
    EXPECT_EQ(c.rootJoint(), root);
    c = load("0 0 0 -1\n");
    EXPECT_EQ(c.jointCount(), 1u);
    EXPECT_TRUE(c.boneMatList.empty());
    SkeletalModel empty;
    empty.computeTransforms();
    EXPECT_TRUE(empty.jointMatList.empty());
    EXPECT_TRUE(empty.boneMatList.empty());
}
