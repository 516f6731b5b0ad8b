// The IK chains and solver: validity first, then reaching, straightening,
// what must not move, and angles that never flip.
#include "skeleton/posing/Ik.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <random>
#include <sstream>

#include "Figure.h"
#include "ModelLoad.h"
#include "TestUtil.h"
#include "skeleton/model/Bounds.h"
#include "skeleton/model/SkeletalModel.h"

using skel::IkResult;

using skeltest::bvhPath;
using skeltest::loadFile;
using skeltest::loadText;
using skeltest::position;

namespace {

// The tolerance the viewer passes: 1e-4 of the figure's size (the rest box's
// largest side).
float toleranceOf(const SkeletalModel& model) {
    return 1e-4f * skeltest::figureSize(model);
}

bool isBelow(const SkeletalModel& model, int joint, int ancestor) {
    for (int j = joint; j >= 0; j = model.parent(j)) {
        if (j == ancestor) {
            return true;
        }
    }
    return false;
}

// The chain's joints solveIk turns: above the end, with rotations, below any
// chain joint that branches.
std::vector<int> turnable(const SkeletalModel& model, const std::vector<int>& chain) {
    std::size_t first = 0;
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
        if (model.joint(chain[k]).children.size() > 1) {
            first = k + 1;
        }
    }
    std::vector<int> out;
    for (std::size_t k = first; k + 1 < chain.size(); ++k) {
        if (model.joint(chain[k]).channels.hasRotation()) {
            out.push_back(chain[k]);
        }
    }
    return out;
}

// A pose with the turnable joints of the chain moved by up to `spread`
// degrees about each axis they have.
skel::Pose randomChainPose(const SkeletalModel& model, const std::vector<int>& chain,
                           std::mt19937& rng, float spread) {
    std::uniform_real_distribution<float> u(-spread, spread);
    skel::Pose pose = model.pose();
    for (const int j : turnable(model, chain)) {
        for (int a = 0; a < 3; ++a) {
            if (model.joint(j).channels.has(static_cast<skel::Channel>(3 + a))) {
                pose.angles[j][a] += u(rng);
            }
        }
    }
    return pose;
}

// Applies the result to `after` (the same skeleton as `before`, posed as it
// was) and checks what must not change: joints neither in the chain nor
// below its end keep their world matrices exactly, the chain's root its
// position, and only the turned joints' angles change.
void expectOnlyTheChainMoved(const SkeletalModel& before, SkeletalModel& after,
                             const std::vector<int>& chain, const IkResult& result) {
    skel::Diagnostic d;
    ASSERT_TRUE(after.applyPose(result.pose, &d)) << d.str();
    const int end = chain.back();
    const std::vector<int> turned = turnable(before, chain);
    for (std::size_t j = 0; j < before.jointCount(); ++j) {
        const int i = static_cast<int>(j);
        const bool inChain = std::find(chain.begin(), chain.end(), i) != chain.end();
        if (!inChain && !isBelow(before, i, end)) {
            ASSERT_EQ(after.jointMatList[j], before.jointMatList[j]) << "joint " << j << " moved";
        }
        if (std::find(turned.begin(), turned.end(), i) == turned.end()) {
            ASSERT_EQ(result.pose.angles[j], before.jointAngles(i)) << "joint " << j << " turned";
        }
    }
    EXPECT_EQ(position(after, chain[0]), position(before, chain[0])) << "the chain's root moved";
}

// Solves for targets the chain reaches in random poses (fixed seed): each is
// reached within the tolerance, in at most kMaxIkIterations passes, and the
// model's own matrices agree.
void expectReaches(const std::string& load, bool isPath, int end, int bones, unsigned seed,
                   int targets = 40, float spread = 50.0f) {
    SkeletalModel model, posed;
    if (isPath) {
        loadFile(model, load);
        loadFile(posed, load);
    } else {
        loadText(model, load);
        loadText(posed, load);
    }
    const std::vector<int> chain =
        bones > 0 ? skel::ikChain(model, end, bones) : skel::defaultIkChain(model, end);
    ASSERT_GE(chain.size(), 2u);
    const float tol = toleranceOf(model);
    std::mt19937 rng(seed);
    for (int t = 0; t < targets; ++t) {
        ASSERT_TRUE(posed.applyPose(randomChainPose(model, chain, rng, spread)));
        const glm::vec3 target = position(posed, end);
        IkResult r;
        skel::Diagnostic d;
        ASSERT_TRUE(skel::solveIk(model, chain, target, tol, r, &d)) << d.str();
        EXPECT_TRUE(r.reached) << load << " end " << end << " target " << t << ": error " << r.error
                               << " > " << tol << " after " << r.iterations;
        EXPECT_LE(r.error, tol);
        EXPECT_LE(r.iterations, skel::kMaxIkIterations);
        expectOnlyTheChainMoved(model, posed, chain, r);
        EXPECT_LE(glm::length(position(posed, end) - target), tol * 1.5f) << "model disagrees";
    }
}

// A random chain of `n` bones below a fixed first bone from a root that also
// carries a two-joint side branch (which must never move). The chain's end
// is the last line.
std::string randomChainSkel(std::mt19937& rng, int n) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::uniform_real_distribution<float> len(0.05f, 0.3f);
    std::ostringstream s;
    s << "0 1 0 -1\n0.2 0 0 0\n0.1 -0.1 0 1\n0 -0.1 0 0\n";
    for (int i = 0; i < n; ++i) {
        glm::vec3 d(u(rng), u(rng), u(rng));
        d = glm::normalize(d + glm::vec3(0, -0.5f, 0)) * len(rng);
        s << d.x << ' ' << d.y << ' ' << d.z << ' ' << 3 + i << '\n';
    }
    return s.str();
}

// A BVH figure whose middle joint B has position channels only.
const char* const kPositionOnlyBvh = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT A
  {
    OFFSET 0 1 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT B
    {
      OFFSET 0 1 0.2
      CHANNELS 3 Xposition Yposition Zposition
      JOINT C
      {
        OFFSET 0.3 1 0
        CHANNELS 3 Zrotation Xrotation Yrotation
        End Site
        {
          OFFSET 0 1 0
        }
      }
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.0333333
0 0 0 0 0 0 0 0 0 0 1 0.2 0 0 0
)";

}  // namespace

TEST(IkValidity, BadChainsAndTargetsAreRefused) {
    SkeletalModel model;
    loadFile(model, skeltest::dataPath("human.skel"));
    const glm::vec3 target(0.1f, 0.2f, 0.3f);
    const float nan = std::nanf("");
    const struct {
        std::vector<int> chain;
        glm::vec3 target;
        float tolerance;
        const char* words;
    } cases[] = {
        {{}, target, 1e-4f, "at least two joints"},
        {{9}, target, 1e-4f, "at least two joints"},
        {{9, 99}, target, 1e-4f, "not a joint"},
        {{-1, 9}, target, 1e-4f, "not a joint"},
        {{0, 10}, target, 1e-4f, "not a path"},
        {{10, 9}, target, 1e-4f, "not a path"},
        {{9, 10}, glm::vec3(nan, 0, 0), 1e-4f, "not finite"},
        {{9, 10}, glm::vec3(0, INFINITY, 0), 1e-4f, "not finite"},
        {{9, 10}, target, -1.0f, "tolerance"},
        {{9, 10}, target, nan, "tolerance"},
    };
    for (const auto& c : cases) {
        IkResult out;
        out.iterations = 77;
        skel::Diagnostic d;
        EXPECT_FALSE(skel::solveIk(model, c.chain, c.target, c.tolerance, out, &d)) << c.words;
        EXPECT_NE(d.message.find(c.words), std::string::npos) << d.str();
        EXPECT_EQ(out.iterations, 77) << "out was touched";
    }
}

TEST(IkChain, DefaultEndsBelowTheNearestBranch) {
    SkeletalModel human, hand, snake;
    loadFile(human, skeltest::dataPath("human.skel"));
    loadFile(hand, skeltest::dataPath("hand.skel"));
    loadFile(snake, skeltest::dataPath("snake.skel"));
    EXPECT_EQ(skel::defaultIkChain(human, 10), (std::vector<int>{9, 10}));     // hand -> shoulder
    EXPECT_EQ(skel::defaultIkChain(human, 5), (std::vector<int>{3, 4, 5}));    // foot -> hip joint
    EXPECT_EQ(skel::defaultIkChain(human, 2), (std::vector<int>{1, 2}));       // hip -> torso
    EXPECT_EQ(skel::defaultIkChain(hand, 3), (std::vector<int>{0, 1, 2, 3}));  // thumb
    EXPECT_EQ(skel::defaultIkChain(hand, 20), (std::vector<int>{21, 20}));     // root's only child
    std::vector<int> whole(40);
    for (int i = 0; i < 40; ++i) {
        whole[i] = i;
    }
    EXPECT_EQ(skel::defaultIkChain(snake, 39), whole);
    EXPECT_TRUE(skel::defaultIkChain(human, 0).empty());
    EXPECT_TRUE(skel::defaultIkChain(human, 13).empty());
    EXPECT_TRUE(skel::defaultIkChain(human, -1).empty());
}

TEST(IkChain, BonesAreClampedToTheDepth) {
    SkeletalModel human;
    loadFile(human, skeltest::dataPath("human.skel"));
    EXPECT_EQ(skel::ikChain(human, 5, 1), (std::vector<int>{4, 5}));
    EXPECT_EQ(skel::ikChain(human, 5, 0), (std::vector<int>{4, 5}));
    EXPECT_EQ(skel::ikChain(human, 5, -3), (std::vector<int>{4, 5}));
    EXPECT_EQ(skel::ikChain(human, 5, 4), (std::vector<int>{1, 2, 3, 4, 5}));
    EXPECT_EQ(skel::ikChain(human, 5, 5), (std::vector<int>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(skel::ikChain(human, 5, 99), (std::vector<int>{0, 1, 2, 3, 4, 5}));
    EXPECT_TRUE(skel::ikChain(human, 0, 3).empty());
    EXPECT_TRUE(skel::ikChain(human, 42, 3).empty());
}

TEST(IkSolve, ReachesTargetsOnTheDataModels) {
    expectReaches(skeltest::dataPath("human.skel"), true, 10, 0, 1);  // hand -> shoulder
    expectReaches(skeltest::dataPath("human.skel"), true, 5, 0, 2);   // foot -> hip joint
    expectReaches(skeltest::dataPath("hand.skel"), true, 3, 0, 3);    // thumb
    expectReaches(skeltest::dataPath("hand.skel"), true, 11, 3, 4);   // middle finger
    expectReaches(skeltest::dataPath("snake.skel"), true, 39, 0, 5, 20, 15.0f);
    expectReaches(skeltest::dataPath("snake.skel"), true, 39, 8, 6, 20, 30.0f);
}

TEST(IkSolve, ReachesTargetsOnACapturedFigure) {
    SkeletalModel cmu;
    loadFile(cmu, bvhPath("cmu_01_01_zyx.bvh"));
    const int hand = cmu.findJoint("LeftHand");
    ASSERT_GE(hand, 0);
    expectReaches(bvhPath("cmu_01_01_zyx.bvh"), true, hand, 0, 7, 20, 40.0f);
}

TEST(IkSolve, ReachesTargetsOnRandomChains) {
    for (unsigned seed = 1; seed <= 100; ++seed) {
        std::mt19937 rng(seed);
        const int bones = 1 + static_cast<int>(seed % 12);
        const std::string text = randomChainSkel(rng, bones);
        SkeletalModel model;
        loadText(model, text);
        expectReaches(text, false, static_cast<int>(model.jointCount()) - 1, 0, seed + 100, 10);
    }
}

TEST(IkSolve, AnUnreachableTargetLeavesTheChainStraightTowardIt) {
    for (unsigned seed = 1; seed <= 30; ++seed) {
        std::mt19937 rng(seed);
        const std::string text = randomChainSkel(rng, 1 + static_cast<int>(seed % 10));
        SkeletalModel model, after;
        loadText(model, text);
        loadText(after, text);
        const int end = static_cast<int>(model.jointCount()) - 1;
        const std::vector<int> chain = skel::defaultIkChain(model, end);
        float reach = 0.0f;
        for (std::size_t k = 1; k < chain.size(); ++k) {
            reach += glm::length(model.offset(chain[k]));
        }
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        const glm::vec3 base = position(model, chain[0]);
        const glm::vec3 dir = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
        const glm::vec3 target = base + dir * (reach * 1.5f + 0.1f);
        const float tol = toleranceOf(model);
        IkResult r;
        ASSERT_TRUE(skel::solveIk(model, chain, target, tol, r));
        EXPECT_FALSE(r.reached);
        EXPECT_NEAR(r.error, glm::length(target - base) - reach, tol);
        expectOnlyTheChainMoved(model, after, chain, r);
        float along = 0.0f;
        for (const int j : chain) {
            const glm::vec3 p = position(after, j) - base;
            const float t = glm::dot(p, dir);
            EXPECT_LE(glm::length(p - t * dir), tol) << "seed " << seed << " joint " << j;
            EXPECT_GE(t, along - tol) << "joints out of order along the line";
            along = t;
        }
    }
}

TEST(IkSolve, JointsWithoutRotationsAndEndSitesAreNotTurned) {
    SkeletalModel model, posed;
    skel::Diagnostic d;
    ASSERT_TRUE(model.loadSkeletonFromText(kPositionOnlyBvh, "b.bvh", &d)) << d.str();
    ASSERT_TRUE(posed.loadSkeletonFromText(kPositionOnlyBvh, "b.bvh", &d)) << d.str();
    const std::vector<int> chain = skel::ikChain(model, 4, 4);  // Hips A B C End Site
    ASSERT_EQ(chain, (std::vector<int>{0, 1, 2, 3, 4}));
    ASSERT_TRUE(model.joint(4).endSite);
    std::mt19937 rng(12);
    const float tol = toleranceOf(model);
    for (int t = 0; t < 30; ++t) {
        ASSERT_TRUE(posed.applyPose(randomChainPose(model, chain, rng, 60.0f)));
        const glm::vec3 target = position(posed, 4);
        IkResult r;
        ASSERT_TRUE(skel::solveIk(model, chain, target, tol, r));
        EXPECT_TRUE(r.reached) << "error " << r.error;
        EXPECT_EQ(r.pose.angles[2], glm::vec3(0.0f)) << "the position-only joint turned";
        EXPECT_EQ(r.pose.angles[4], glm::vec3(0.0f)) << "the End Site turned";
        expectOnlyTheChainMoved(model, posed, chain, r);
    }
}

TEST(IkSolve, ABranchingJointInTheChainIsNotTurned) {
    // Chain head -> shoulder -> hand: the head also carries the legs and the
    // other arm, so it stays and only the shoulder turns.
    SkeletalModel model, after;
    loadFile(model, skeltest::dataPath("human.skel"));
    loadFile(after, skeltest::dataPath("human.skel"));
    const std::vector<int> chain = skel::ikChain(model, 10, 2);
    ASSERT_EQ(chain, (std::vector<int>{0, 9, 10}));
    IkResult r;
    ASSERT_TRUE(skel::solveIk(model, chain, glm::vec3(-0.5f, 0.3f, 0.6f), 1e-5f, r));
    EXPECT_EQ(r.pose.angles[0], model.jointAngles(0));
    EXPECT_NE(r.pose.angles[9], model.jointAngles(9));
    expectOnlyTheChainMoved(model, after, chain, r);
}

TEST(IkSolve, SmallTargetMovesNeverFlipAnAngle) {
    // A foot dragged round a circle and a captured arm waved, each solved
    // from the pose before: no angle changes by 180 or more in one step.
    struct Drag {
        std::string path;
        std::string joint;  // Or an index for .skel.
        int index;
    };
    for (const Drag& drag : {Drag{skeltest::dataPath("human.skel"), "", 5},
                             Drag{bvhPath("cmu_01_01_zyx.bvh"), "LeftHand", -1},
                             Drag{skeltest::dataPath("snake.skel"), "", 39}}) {
        SkeletalModel model;
        loadFile(model, drag.path);
        const int end = drag.index >= 0 ? drag.index : model.findJoint(drag.joint);
        const std::vector<int> chain = skel::defaultIkChain(model, end);
        const glm::vec3 start = position(model, end);
        const float size = 1e4f * toleranceOf(model);
        for (int step = 1; step <= 360; ++step) {
            const float t = glm::radians(static_cast<float>(step * 2));
            const glm::vec3 target =
                start +
                0.2f * size * glm::vec3(std::sin(t), 1.0f - std::cos(t), 0.5f * std::sin(t));
            IkResult r;
            ASSERT_TRUE(skel::solveIk(model, chain, target, toleranceOf(model), r));
            for (const int j : chain) {
                for (int a = 0; a < 3; ++a) {
                    ASSERT_LT(std::abs(r.pose.angles[j][a] - model.jointAngles(j)[a]), 180.0f)
                        << drag.path << " step " << step << " joint " << j;
                }
            }
            ASSERT_TRUE(model.applyPose(r.pose));
        }
    }
}

TEST(IkSolve, TheModelIsNotChanged) {
    SkeletalModel model;
    loadFile(model, skeltest::dataPath("human.skel"));
    const skel::Pose before = model.pose();
    const std::vector<glm::mat4> matrices = model.jointMatList;
    IkResult r;
    ASSERT_TRUE(skel::solveIk(model, {3, 4, 5}, glm::vec3(0.1f, -0.2f, 0.6f), 1e-5f, r));
    EXPECT_EQ(model.pose(), before);
    EXPECT_EQ(model.jointMatList, matrices);
}

TEST(IkSolve, AReachedTargetTakesNoPass) {
    SkeletalModel model;
    loadFile(model, skeltest::dataPath("human.skel"));
    IkResult r;
    ASSERT_TRUE(skel::solveIk(model, {3, 4, 5}, position(model, 5), 1e-5f, r));
    EXPECT_TRUE(r.reached);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.pose, model.pose());
}
