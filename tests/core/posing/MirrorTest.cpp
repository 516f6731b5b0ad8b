// Mirror symmetry from the rest geometry, and poses mirrored across it.
#include "skeleton/posing/Mirror.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>
#include <random>
#include <sstream>

#include "Figure.h"
#include "ModelLoad.h"
#include "TestUtil.h"
#include "skeleton/model/Bounds.h"
#include "skeleton/model/SkeletalModel.h"

using skel::MirrorMode;
using skel::Symmetry;

using skeltest::bvhPath;
using skeltest::figureSize;
using skeltest::loadFile;
using skeltest::loadText;
using skeltest::position;

namespace {

glm::vec3 restPosition(const SkeletalModel& model, int joint) {
    glm::vec3 p(0.0f);
    for (int j = joint; j >= 0; j = model.parent(j)) {
        p += model.offset(j);
    }
    return p;
}

glm::vec3 reflect(const glm::vec3& p, const glm::vec3& origin, const glm::vec3& n) {
    return p - 2.0f * glm::dot(p - origin, n) * n;
}

// What every symmetry found must be: partner an involution that keeps
// depths and parents' partners, rest positions reflections within the
// tolerance (offsets, as findSymmetry compares them), counts that add up.
void expectConsistent(const SkeletalModel& model, const Symmetry& s) {
    ASSERT_EQ(s.partner.size(), model.jointCount());
    const float tol = skel::kMirrorTolerance * figureSize(model);
    EXPECT_NEAR(glm::length(s.normal), 1.0f, 1e-6f);
    EXPECT_EQ(s.partner[model.rootIndex()], s.found ? model.rootIndex() : -1);
    int pairs = 0, on = 0, un = 0;
    for (std::size_t i = 0; i < model.jointCount(); ++i) {
        const int j = static_cast<int>(i);
        const int p = s.partner[i];
        if (p < 0) {
            ++un;
            continue;
        }
        (p == j ? on : pairs) += 1;
        ASSERT_EQ(s.partner[p], j) << "not an involution at " << j;
        ASSERT_EQ(model.depth(p), model.depth(j));
        if (j != model.rootIndex()) {
            ASSERT_EQ(model.parent(p), s.partner[model.parent(j)]) << "joint " << j;
            const glm::vec3 o = model.offset(j);
            EXPECT_LE(glm::length(model.offset(p) - (o - 2.0f * glm::dot(o, s.normal) * s.normal)),
                      tol)
                << "joint " << j;
        }
    }
    EXPECT_EQ(pairs, 2 * s.pairs);
    EXPECT_EQ(on, s.onPlane);
    EXPECT_EQ(un, s.unpaired);
}

// The mirrored pose applied to a second copy of the figure.
skel::Pose mirrored(const SkeletalModel& model, const Symmetry& s, MirrorMode mode) {
    skel::Pose out;
    skel::Diagnostic d;
    EXPECT_TRUE(skel::mirrorPose(model, s, mode, out, &d)) << d.str();
    return out;
}

// Flipping: each joint's partner lands on the joint's reflection across the
// plane through the root's current position, within `slack(j)` plus
// rounding; flipping again gives back the original matrices.
template <class Slack>
void expectFlipReflects(SkeletalModel& model, SkeletalModel& copy, const Symmetry& s, Slack slack) {
    // Float rounding, which grows with the depth of the joint.
    const auto round = [&](std::size_t j) {
        return 2e-5f * figureSize(model) * static_cast<float>(1 + model.depth(static_cast<int>(j)));
    };
    const skel::Pose flipped = mirrored(model, s, MirrorMode::kFlip);
    ASSERT_TRUE(copy.applyPose(flipped));
    const glm::vec3 origin = position(model, model.rootIndex());
    for (std::size_t j = 0; j < model.jointCount(); ++j) {
        const int p = s.partner[j];
        if (p >= 0) {
            const glm::vec3 want = reflect(position(model, static_cast<int>(j)), origin, s.normal);
            EXPECT_LE(glm::length(position(copy, p) - want), slack(static_cast<int>(j)) + round(j))
                << "joint " << j << " -> " << p;
        }
    }
    const skel::Pose back = mirrored(copy, s, MirrorMode::kFlip);
    ASSERT_TRUE(copy.applyPose(back));
    for (std::size_t j = 0; j < model.jointCount(); ++j) {
        EXPECT_TRUE(skeltest::near(copy.jointMatList[j], model.jointMatList[j], round(j)))
            << "twice is not the pose at joint " << j;
    }
}

// A random figure symmetric across a plane (an axis, or any normal), in a
// shuffled file order: a spine on the plane, limbs on one side, their
// mirror images on the other. `partner` gets the expected pairing.
std::string randomSymmetricSkel(std::mt19937& rng, glm::vec3& normal, std::vector<int>& partner) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::uniform_int_distribution<int> pick(0, 1 << 20);
    const int axis = pick(rng) % 4;
    normal = axis < 3 ? glm::vec3(0.0f) : glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
    if (axis < 3) {
        normal[axis] = 1.0f;
    }
    const glm::vec3 n = normal;
    struct Node {
        int parent;
        glm::vec3 offset;
        int partner;
    };
    std::vector<Node> nodes = {{-1, glm::vec3(u(rng), u(rng), u(rng)), 0}};
    const int spine = 2 + pick(rng) % 5;
    for (int i = 0; i < spine; ++i) {
        glm::vec3 o(u(rng), u(rng), u(rng));
        o -= glm::dot(o, n) * n;
        o = glm::normalize(o) * (0.2f + 0.3f * std::abs(u(rng)));
        const int id = static_cast<int>(nodes.size());
        nodes.push_back({pick(rng) % id, o, id});
    }
    const int limbs = 1 + pick(rng) % 4;
    for (int l = 0; l < limbs; ++l) {
        std::vector<int> side;  // This limb's joints on the normal's side.
        const int count = 1 + pick(rng) % 5;
        for (int k = 0; k < count; ++k) {
            glm::vec3 o(u(rng), u(rng), u(rng));
            int parent;
            if (k == 0) {
                parent = pick(rng) % (spine + 1);
                o += (0.15f - glm::dot(o, n)) * n + (std::abs(u(rng)) * 0.3f) * n;
            } else {
                parent = side[pick(rng) % side.size()];
            }
            const int id = static_cast<int>(nodes.size());
            nodes.push_back({parent, o, id + 1});
            const int mirrorParent = k == 0 ? parent : nodes[parent].partner;
            nodes.push_back({mirrorParent, o - 2.0f * glm::dot(o, n) * n, id});
            side.push_back(id);
        }
    }
    std::vector<int> order(nodes.size());  // order[new] = old
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<int> where(nodes.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        where[order[i]] = static_cast<int>(i);
    }
    std::ostringstream s;
    partner.assign(nodes.size(), -1);
    for (std::size_t i = 0; i < order.size(); ++i) {
        const Node& node = nodes[order[i]];
        s << node.offset.x << ' ' << node.offset.y << ' ' << node.offset.z << ' '
          << (node.parent < 0 ? -1 : where[node.parent]) << '\n';
        partner[i] = where[node.partner];
    }
    return s.str();
}

std::string swapSides(std::string name) {
    for (const auto& [a, b] :
         {std::pair<std::string, std::string>{"Left", "Right"}, {"Right", "Left"}}) {
        const auto at = name.find(a);
        if (at != std::string::npos) {
            return name.replace(at, a.size(), b);
        }
    }
    if (name.size() > 1 && (name[0] == 'L' || name[0] == 'R') && std::isupper(name[1])) {
        name[0] = name[0] == 'L' ? 'R' : 'L';
    }
    return name;
}

}  // namespace

TEST(MirrorNames, SayWhichSide) {
    for (const char* left : {"LeftArm", "leftHand", "L_hand", "l_foot", "hand.L", "arm_l",
                             "LHipJoint", "LThumb", "upper_LEFT_arm"}) {
        EXPECT_EQ(skel::nameSide(left), 1) << left;
    }
    for (const char* right :
         {"RightArm", "R_hand", "r.foot", "hand.R", "arm_r", "RHipJoint", "RThumb"}) {
        EXPECT_EQ(skel::nameSide(right), -1) << right;
    }
    for (const char* neither : {"Hips", "LowerBack", "Root", "Spine1", "joint3", "L", "Head"}) {
        EXPECT_EQ(skel::nameSide(neither), 0) << neither;
    }
}

namespace {

// The symmetry found in data/`name`, loaded into `model`: found, and consistent.
Symmetry dataSymmetry(SkeletalModel& model, const char* name) {
    loadFile(model, skeltest::dataPath(name));
    const Symmetry s = skel::findSymmetry(model);
    EXPECT_TRUE(s.found) << name;
    expectConsistent(model, s);
    return s;
}

}  // namespace

TEST(MirrorFind, HumanPairsArmsAndLegsWithTheSpineOnThePlane) {
    SkeletalModel model;
    const Symmetry s = dataSymmetry(model, "human.skel");
    EXPECT_EQ(s.normal, glm::vec3(1, 0, 0));  // The left (+x) side, as the file's comments say.
    EXPECT_EQ(s.partner, (std::vector<int>{0, 1, 2, 6, 7, 8, 3, 4, 5, 11, 12, 9, 10}));
    EXPECT_EQ(s.describe(), "plane x = 0 through the root (normal 1 0 0): 5 pairs, 3 on the plane");
}

TEST(MirrorFind, QuadrupedAcrossZ) {
    SkeletalModel model;
    const Symmetry s = dataSymmetry(model, "quadruped.skel");
    EXPECT_EQ(s.normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(s.partner[6], 9);    // shoulders
    EXPECT_EQ(s.partner[15], 19);  // hind paws
    EXPECT_EQ(s.partner[24], 24);  // the tail's tip
    EXPECT_EQ(s.describe(),
              "plane z = 0.5 through the root (normal 0 0 1): 7 pairs, 11 on the plane");
}

TEST(MirrorFind, HandAndSnakeAreConsistentWhateverTheyFind) {
    for (const char* name : {"hand.skel", "snake.skel"}) {
        SkeletalModel model;
        loadFile(model, skeltest::dataPath(name));
        expectConsistent(model, skel::findSymmetry(model));
    }
}

// A decoy: a child of the root (7) whose offset is the reflection of the left
// arm's (2), with more of the arm's reflection below it than the right arm
// (5) has. The arm's partner must be a child of its parent's partner (the
// chest, 1, on the plane): a lookup that let another parent's child through
// would pair the arm with the decoy, whose subtree pairs better.
TEST(MirrorFind, AChildOfAnotherParentIsNeverAPartner) {
    SkeletalModel model;
    loadText(model,
             "0 0 0 -1\n"        // 0 root
             "0 1 0 0\n"         // 1 chest
             "0.5 0 0 1\n"       // 2 left arm
             "0.3 -0.2 0 2\n"    // 3 left hand
             "0.1 0.2 0 2\n"     // 4 left thumb, with no partner on the right
             "-0.5 0 0 1\n"      // 5 right arm
             "-0.3 -0.2 0 5\n"   // 6 right hand
             "-0.5 0 0 0\n"      // 7 decoy, a child of the root
             "-0.3 -0.2 0 7\n"   // 8 its hand
             "-0.1 0.2 0 7\n");  // 9 its thumb
    const Symmetry s = skel::findSymmetry(model);
    ASSERT_TRUE(s.found);
    expectConsistent(model, s);
    EXPECT_EQ(s.normal, glm::vec3(1, 0, 0));
    EXPECT_EQ(s.partner, (std::vector<int>{0, 1, 5, 6, -1, 2, 3, -1, -1, -1}));
}

TEST(MirrorFind, RandomSymmetricTreesInAnyFileOrder) {
    for (unsigned seed = 1; seed <= 60; ++seed) {
        std::mt19937 rng(seed);
        glm::vec3 normal;
        std::vector<int> expected;
        const std::string text = randomSymmetricSkel(rng, normal, expected);
        SkeletalModel model, copy;
        loadText(model, text);
        loadText(copy, text);
        const Symmetry s = skel::findSymmetry(model);
        ASSERT_TRUE(s.found) << "seed " << seed;
        expectConsistent(model, s);
        EXPECT_GT(std::abs(glm::dot(s.normal, normal)), 1.0f - 1e-4f) << "seed " << seed;
        EXPECT_EQ(s.partner, expected) << "seed " << seed << "\n" << text;
        EXPECT_EQ(s.unpaired, 0);
        // A random pose, flipped: the reflection of the figure.
        std::uniform_real_distribution<float> a(-90.0f, 90.0f);
        skel::Pose pose = model.pose();
        for (glm::vec3& angles : pose.angles) {
            angles = glm::vec3(a(rng), a(rng), a(rng));
        }
        ASSERT_TRUE(model.applyPose(pose));
        expectFlipReflects(model, copy, s, [](int) { return 0.0f; });
    }
}

TEST(MirrorFind, CapturedFigurePairsByGeometryAndTheNamesAgree) {
    SkeletalModel model, copy;
    loadFile(model, bvhPath("cmu_01_01_zyx.bvh"));
    loadFile(copy, bvhPath("cmu_01_01_zyx.bvh"));
    const Symmetry s = skel::findSymmetry(model);
    ASSERT_TRUE(s.found);
    expectConsistent(model, s);
    const int lHip = model.findJoint("LHipJoint");
    const int rHip = model.findJoint("RHipJoint");
    ASSERT_GE(lHip, 0);
    EXPECT_EQ(s.partner[lHip], rHip);
    EXPECT_EQ(s.partner[model.findJoint("LeftUpLeg")], model.findJoint("RightUpLeg"));
    EXPECT_EQ(s.partner[model.findJoint("LeftHand")], model.findJoint("RightHand"));
    EXPECT_EQ(s.partner[model.findJoint("Head")], model.findJoint("Head"));
    // Every pair with side names is Left with Right of the same part.
    int named = 0;
    for (std::size_t j = 0; j < model.jointCount(); ++j) {
        const int p = s.partner[j];
        const std::string& name = model.jointName(static_cast<int>(j));
        if (p >= 0 && p != static_cast<int>(j) && skel::nameSide(name) != 0) {
            EXPECT_EQ(model.jointName(p), swapSides(name));
            ++named;
        }
    }
    EXPECT_GE(named, 20);
    // The normal points to the side the names call Left.
    EXPECT_GT(glm::dot(restPosition(model, model.findJoint("LeftUpLeg")) -
                           restPosition(model, model.findJoint("RightUpLeg")),
                       s.normal),
              0.0f);
    // A frame of the clip, flipped: the reflection, within how far the
    // captured skeleton's own halves differ along each joint's path.
    const glm::mat3 m = glm::mat3(1.0f) - 2.0f * glm::outerProduct(s.normal, s.normal);
    const auto asymmetry = [&](int joint) {
        float sum = 0.0f;
        for (int j = joint; j >= 0 && s.partner[j] >= 0; j = model.parent(j)) {
            sum += glm::length(model.offset(s.partner[j]) - m * model.offset(j));
        }
        return sum;
    };
    ASSERT_TRUE(model.setFrame(300));
    ASSERT_TRUE(copy.setFrame(300));
    expectFlipReflects(model, copy, s, asymmetry);
}

TEST(MirrorFind, AFigureWithoutSymmetrySaysSoAndNothingChanges) {
    SkeletalModel model;
    loadText(model, "0 0 0 -1\n0.3 0.1 0 0\n0.1 0.25 0.05 0\n0.2 -0.3 0.1 1\n");
    const Symmetry s = skel::findSymmetry(model);
    EXPECT_FALSE(s.found);
    EXPECT_EQ(s.pairs, 0);
    EXPECT_EQ(s.describe(), "no mirror symmetry found");
    skel::Pose out{{glm::vec3(1, 2, 3)}};
    skel::Diagnostic d;
    EXPECT_FALSE(skel::mirrorPose(model, s, MirrorMode::kFlip, out, &d));
    EXPECT_EQ(d.str().rfind("test.skel: error: no mirror symmetry found", 0), 0u) << d.str();
    EXPECT_EQ(out.angles, std::vector<glm::vec3>{glm::vec3(1, 2, 3)}) << "out was touched";
}

TEST(MirrorPose, ASymmetryOfAnotherFigureIsRefused) {
    SkeletalModel human, quadruped;
    loadFile(human, skeltest::dataPath("human.skel"));
    loadFile(quadruped, skeltest::dataPath("quadruped.skel"));
    skel::Pose out;
    skel::Diagnostic d;
    EXPECT_FALSE(
        skel::mirrorPose(human, skel::findSymmetry(quadruped), MirrorMode::kFlip, out, &d));
    EXPECT_NE(d.message.find("25 joints"), std::string::npos) << d.str();
}

TEST(MirrorPose, DataPosesFlipToTheirReflection) {
    for (const auto& [skel, pose] :
         {std::pair<const char*, const char*>{"human.skel", "human-wave.pose"},
          {"human.skel", "human-kick.pose"},
          {"quadruped.skel", "quadruped-walk.pose"}}) {
        SkeletalModel model, copy;
        loadFile(model, skeltest::dataPath(skel));
        loadFile(copy, skeltest::dataPath(skel));
        skel::Diagnostic d;
        ASSERT_TRUE(model.loadPose(skeltest::dataPath(std::string("poses/") + pose).c_str(), &d))
            << d.str();
        expectFlipReflects(model, copy, skel::findSymmetry(model), [](int) { return 0.0f; });
    }
}

TEST(MirrorPose, OneSideOntoTheOther) {
    SkeletalModel model;
    loadFile(model, skeltest::dataPath("human.skel"));
    ASSERT_TRUE(model.setJointTransform(11, 10, 20, 60));  // left shoulder
    ASSERT_TRUE(model.setJointTransform(9, 0, 0, -5));     // right shoulder
    ASSERT_TRUE(model.setJointTransform(1, 5, 10, 0));     // torso, on the plane
    const Symmetry s = skel::findSymmetry(model);
    const auto expectAngles = [](const skel::Pose& p, int j, glm::vec3 want) {
        EXPECT_TRUE(skeltest::near(p.angles[j], want, 1e-3f)) << "joint " << j;
    };
    const skel::Pose l2r = mirrored(model, s, MirrorMode::kLeftToRight);
    expectAngles(l2r, 9, {10, -20, -60});
    expectAngles(l2r, 11, {10, 20, 60});
    expectAngles(l2r, 1, {5, 10, 0});
    const skel::Pose r2l = mirrored(model, s, MirrorMode::kRightToLeft);
    expectAngles(r2l, 9, {0, 0, -5});
    expectAngles(r2l, 11, {0, 0, 5});
    expectAngles(r2l, 1, {5, 10, 0});
    const skel::Pose flip = mirrored(model, s, MirrorMode::kFlip);
    expectAngles(flip, 9, {10, -20, -60});
    expectAngles(flip, 11, {0, 0, 5});
    expectAngles(flip, 1, {5, -10, 0});
    for (int j : {0, 2, 3, 4, 5, 6, 7, 8, 10, 12}) {
        EXPECT_EQ(l2r.angles[j], glm::vec3(0.0f));
    }
}

TEST(MirrorPose, CapturedLeftToRightKeepsTheLeftAndThePlane) {
    SkeletalModel model;
    loadFile(model, bvhPath("cmu_01_01_zyx.bvh"));
    ASSERT_TRUE(model.setFrame(120));
    const Symmetry s = skel::findSymmetry(model);
    const skel::Pose out = mirrored(model, s, MirrorMode::kLeftToRight);
    for (std::size_t j = 0; j < model.jointCount(); ++j) {
        const std::string& name = model.jointName(static_cast<int>(j));
        if (skel::nameSide(name) >= 0) {
            EXPECT_EQ(out.angles[j], model.jointAngles(static_cast<int>(j))) << name;
        }
    }
    const int right = model.findJoint("RightArm");
    EXPECT_NE(out.angles[right], model.jointAngles(right));
}

TEST(MirrorPose, MirroredAnglesAreWrappedIntoTheHalfOpenTurn) {
    // The captured clip has angles past 180 (the mirror wrote 214.8 for one,
    // issue 41); every mirrored joint's come out in (-180, 180], and the
    // rotation is the one of the unwrapped angles.
    SkeletalModel model;
    loadFile(model, bvhPath("cmu_01_01_zyx.bvh"));
    const Symmetry s = skel::findSymmetry(model);
    int wrapped = 0;
    for (int f = 0; f < model.clip().frameCount; f += 50) {
        ASSERT_TRUE(model.setFrame(f));
        const skel::Pose out = mirrored(model, s, MirrorMode::kFlip);
        for (std::size_t j = 0; j < model.jointCount(); ++j) {
            for (int a = 0; a < 3; ++a) {
                const float v = out.angles[j][a];
                ASSERT_TRUE(v > -180.0f && v <= 180.0f) << f << " " << j << " " << v;
                ASSERT_FALSE(v == 0.0f && std::signbit(v));
            }
            const int p = s.partner[j];
            if (p >= 0) {
                const glm::vec3 a = model.jointAngles(p);
                wrapped +=
                    std::abs(a.x) > 180.0f || std::abs(a.y) > 180.0f || std::abs(a.z) > 180.0f;
            }
        }
    }
    EXPECT_GT(wrapped, 0) << "the clip has no angle past 180 to wrap: the test cannot fail";
}
