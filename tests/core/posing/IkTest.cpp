// The IK chains and solver: validity first, then reaching, straightening,
// what must not move, and angles that never flip.
#include "skeleton/posing/Ik.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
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

// ---- Natural limbs: the chain rule over the real rigs, the pole, limits, loops.

namespace {

// A joint's name without a rig's prefix (mixamorig:LeftHand -> LeftHand).
std::string baseName(const std::string& name) {
    const std::size_t colon = name.rfind(':');
    return colon == std::string::npos ? name : name.substr(colon + 1);
}

bool contains(const std::string& s, const char* word) {
    return s.find(word) != std::string::npos;
}

// What the names of a rig call a girdle: a collar, a clavicle, CMU's hip
// joint, or a "Shoulder" whose child is the "Arm" (CMU, mixamo, pymo, walk01;
// mocapbank's LeftShoulder is the upper arm below its LeftCollar).
bool namedGirdle(const SkeletalModel& m, int j) {
    const std::string name = baseName(m.joint(j).name);
    if (contains(name, "Collar") || contains(name, "Clavicle") || contains(name, "HipJoint")) {
        return true;
    }
    const auto& kids = m.joint(j).children;
    return contains(name, "Shoulder") && kids.size() == 1 && baseName(kids[0]->name).size() >= 3 &&
           baseName(kids[0]->name).compare(baseName(kids[0]->name).size() - 3, 3, "Arm") == 0;
}

bool isLimbEnd(const SkeletalModel& m, int j) {
    static const char* const kEnds[] = {"LeftHand", "RightHand", "LeftWrist", "RightWrist",
                                        "LeftFoot", "RightFoot", "LeftAnkle", "RightAnkle"};
    const std::string name = baseName(m.joint(j).name);
    return std::find_if(std::begin(kEnds), std::end(kEnds),
                        [&](const char* e) { return name == e; }) != std::end(kEnds);
}

std::vector<std::string> realRigs() {
    std::vector<std::string> rigs;
    for (const std::string& name : skeltest::everyBvhFile()) {
        if (name.rfind("generated", 0) != 0) {
            rigs.push_back(name);
        }
    }
    return rigs;
}

}  // namespace

// The names decide which joints are girdles; the geometric rule must find
// every one of them, every hand and foot gets its two limb bones, and no
// default chain turns a girdle (it may be a chain's root only when its own
// child is dragged: that is the shoulder point itself).
TEST(IkChain, RealRigsTurnTheLimbAndNeverTheGirdle) {
    int limbs = 0, girdles = 0;
    for (const std::string& rig : realRigs()) {
        SkeletalModel m;
        loadFile(m, bvhPath(rig));
        for (int j = 0; j < static_cast<int>(m.jointCount()); ++j) {
            const std::string at = rig + " " + m.joint(j).name;
            if (namedGirdle(m, j)) {
                ++girdles;
                EXPECT_TRUE(skel::isGirdle(m, j)) << at;
            }
            const std::vector<int> chain = skel::defaultIkChain(m, j);
            for (std::size_t k = 1; k < chain.size(); ++k) {
                EXPECT_FALSE(namedGirdle(m, chain[k]) && k + 1 < chain.size()) << at;
            }
            if (!chain.empty() && chain.size() > 2) {
                EXPECT_FALSE(namedGirdle(m, chain[0])) << at << ": the chain turns a girdle";
            }
            if (isLimbEnd(m, j)) {
                ++limbs;
                const int parent = m.parent(j);
                EXPECT_EQ(chain, (std::vector<int>{m.parent(parent), parent, j})) << at;
            }
        }
    }
    EXPECT_GE(limbs, 20);  // Four limbs on each of the five human rigs at least.
    EXPECT_GE(girdles, 10);
}

namespace {

// The CMU figure at frame 120 (the issue's frame), its left arm's chain.
struct CmuArm {
    SkeletalModel model;
    std::vector<int> chain;
    int hand = -1;

    CmuArm() {
        loadFile(model, bvhPath("cmu_01_01_zyx.bvh"));
        model.setFrame(120);
        hand = model.findJoint("LeftHand");
        chain = skel::defaultIkChain(model, hand);
    }
};

float armLength(const SkeletalModel& m, const std::vector<int>& chain) {
    return glm::length(position(m, chain[1]) - position(m, chain[0])) +
           glm::length(position(m, chain[2]) - position(m, chain[1]));
}

}  // namespace

// With the pole of the pose before, the elbow stays on its side for every
// target in reach; turned half round, it bends the other way.
TEST(IkPole, TheElbowKeepsItsSide) {
    CmuArm arm;
    ASSERT_EQ(arm.chain.size(), 3u);
    const glm::vec3 pole = skel::ikBendDirection(arm.model, arm.chain);
    ASSERT_GT(glm::length(pole), 0.5f) << "frame 120's elbow is bent";
    const glm::vec3 shoulder = position(arm.model, arm.chain[0]);
    const float reach = armLength(arm.model, arm.chain);
    std::mt19937 rng(41);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    SkeletalModel posed;
    loadFile(posed, bvhPath("cmu_01_01_zyx.bvh"));
    for (int t = 0; t < 60; ++t) {
        glm::vec3 d(u(rng), u(rng), u(rng));
        if (glm::length(d) < 0.2f) {
            continue;
        }
        const glm::vec3 target =
            shoulder + glm::normalize(d) * reach * (0.4f + 0.5f * std::abs(u(rng)));
        for (const float turn : {0.0f, glm::pi<float>()}) {
            skel::IkOptions o;
            o.tolerance = toleranceOf(arm.model);
            o.pole = skel::turnIkPole(arm.model, arm.chain, pole, turn);
            IkResult r;
            ASSERT_TRUE(skel::solveIk(arm.model, arm.chain, target, o, r));
            EXPECT_TRUE(r.reached) << "target " << t << " error " << r.error;
            posed.setFrame(120);
            ASSERT_TRUE(posed.applyPose(r.pose));
            const glm::vec3 bend = skel::ikBendDirection(posed, arm.chain);
            // The side is the pole's, measured across the new shoulder-hand line.
            const glm::vec3 axis = glm::normalize(target - shoulder);
            const glm::vec3 side = o.pole - axis * glm::dot(o.pole, axis);
            if (glm::length(side) > 0.1f && glm::length(bend) > 0.0f) {
                EXPECT_GT(glm::dot(bend, glm::normalize(side)), 0.99f) << "target " << t;
            }
        }
    }
}

// Limits clamp the result, and the limited joint never leaves them.
TEST(IkLimits, TheResultStaysWithinTheLimits) {
    CmuArm arm;
    std::vector<skel::PoseJoint> joints;
    for (std::size_t i = 0; i < arm.model.jointCount(); ++i) {
        joints.push_back(
            {arm.model.joint(i).name, arm.model.joint(i).channels, arm.model.joint(i).endSite});
    }
    skel::JointLimits limits;
    skel::Diagnostic d;
    ASSERT_TRUE(
        skel::parseLimits("LeftForeArm x -20 20\nLeftForeArm y -20 20\nLeftForeArm z -20 "
                          "20\nLeftArm z -30 30\n",
                          "arm.limits", joints, limits, d))
        << d.str();
    const int elbow = arm.chain[1], upper = arm.chain[0];
    const glm::vec3 shoulder = position(arm.model, upper);
    const float reach = armLength(arm.model, arm.chain);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int t = 0; t < 40; ++t) {
        const glm::vec3 target =
            shoulder + glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + 0.01f) * reach * 0.7f;
        skel::IkOptions o;
        o.tolerance = toleranceOf(arm.model);
        o.limits = &limits;
        IkResult r;
        ASSERT_TRUE(skel::solveIk(arm.model, arm.chain, target, o, r));
        for (int a = 0; a < 3; ++a) {
            EXPECT_GE(r.pose.angles[elbow][a], -20.0f);
            EXPECT_LE(r.pose.angles[elbow][a], 20.0f);
        }
        EXPECT_GE(r.pose.angles[upper].z, -30.0f);
        EXPECT_LE(r.pose.angles[upper].z, 30.0f);
    }
}

namespace {

// Targets around a closed loop in the plane across the arm: `laps` times
// round, `steps` a lap, ending where it began.
std::vector<glm::vec3> loopTargets(const glm::vec3& start, float radius, int steps, int laps) {
    std::vector<glm::vec3> out;
    for (int i = 0; i <= steps * laps; ++i) {
        const float a =
            2.0f * glm::pi<float>() * static_cast<float>(i % steps) / static_cast<float>(steps);
        out.push_back(start + radius * glm::vec3(std::sin(a), 1.0f - std::cos(a), 0.0f));
    }
    return out;
}

}  // namespace

// A drag solves from the pose at its press: round a loop three times, the
// arm comes back to the pose it started in, and each lap passes the same
// poses.
TEST(IkLoop, ADragRoundALoopReturnsToTheStartingPose) {
    for (const char* rig : {"cmu_01_01_zyx.bvh", "mixamo_colon_names_zyx.bvh", "walk01_zxy.bvh"}) {
        SkeletalModel m;
        loadFile(m, bvhPath(rig));
        m.setFrame(std::min(120, std::max(0, m.clip().frameCount - 1)));
        const int hand = m.findJoint(std::string(rig).rfind("mixamo", 0) == 0 ? "mixamorig:LeftHand"
                                                                              : "LeftHand");
        ASSERT_GE(hand, 0) << rig;
        const std::vector<int> chain = skel::defaultIkChain(m, hand);
        const skel::Pose start = m.pose();
        skel::IkOptions o;
        o.tolerance = toleranceOf(m);
        o.pole = skel::ikBendDirection(m, chain);
        o.from = &start;
        const std::vector<glm::vec3> targets =
            loopTargets(position(m, hand), 0.15f * armLength(m, chain), 24, 3);
        std::vector<skel::Pose> firstLap;
        for (std::size_t i = 0; i < targets.size(); ++i) {
            IkResult r;
            ASSERT_TRUE(skel::solveIk(m, chain, targets[i], o, r));
            ASSERT_TRUE(m.applyPose(r.pose));
            if (i < 24) {
                firstLap.push_back(r.pose);
            } else {
                for (const int j : chain) {
                    EXPECT_TRUE(skeltest::near(r.pose.angles[j], firstLap[i % 24].angles[j], 1e-3f))
                        << rig << " step " << i;
                }
            }
        }
        for (const int j : chain) {
            EXPECT_TRUE(skeltest::near(m.jointAngles(j), start.angles[j], 1e-3f)) << rig;
        }
    }
}

// Many drags, each from where the last one left the arm, round the loop:
// the hand and elbow come back to where they were, within 1% of the arm.
TEST(IkLoop, RepeatedDragsRoundALoopReturnWithinATolerance) {
    CmuArm arm;
    SkeletalModel& m = arm.model;
    const glm::vec3 elbowAt = position(m, arm.chain[1]), handAt = position(m, arm.hand);
    const float reach = armLength(m, arm.chain);
    const skel::Pose before = m.pose();
    const glm::mat4 handWas = m.jointMatList[arm.hand];
    const std::vector<glm::vec3> targets = loopTargets(handAt, 0.15f * reach, 24, 2);
    skel::IkDragStart drag;
    for (std::size_t i = 1; i < targets.size(); i += 4) {  // A drag of four steps.
        drag = skel::beginIkDrag(m, arm.chain, i == 1 ? nullptr : &drag);
        skel::IkOptions o;
        o.tolerance = toleranceOf(m);
        o.pole = drag.pole;
        o.from = &drag.from;
        for (std::size_t k = i; k < std::min(i + 4, targets.size()); ++k) {
            IkResult r;
            ASSERT_TRUE(skel::solveIk(m, arm.chain, targets[k], o, r));
            ASSERT_TRUE(m.applyPose(r.pose));
            drag.last = r.pose;
        }
    }
    EXPECT_LE(glm::length(position(m, arm.hand) - handAt), 0.01f * reach);
    EXPECT_LE(glm::length(position(m, arm.chain[1]) - elbowAt), 0.01f * reach);
    for (const int j : arm.chain) {
        EXPECT_TRUE(skeltest::near(m.jointAngles(j), before.angles[j], 1e-3f)) << j;
    }
    EXPECT_TRUE(skeltest::near(m.jointMatList[arm.hand], handWas, 1e-4f * reach));
}

// A drag after anything else moved the figure starts afresh, from the pose
// and bend it finds; one of another chain too.
TEST(IkLoop, ADragAfterAnotherChangeStartsAfresh) {
    CmuArm arm;
    SkeletalModel& m = arm.model;
    skel::IkDragStart first = skel::beginIkDrag(m, arm.chain, nullptr);
    EXPECT_EQ(first.from, m.pose());
    EXPECT_EQ(first.pole, skel::ikBendDirection(m, arm.chain));
    IkResult r;
    ASSERT_TRUE(skel::solveIk(m, arm.chain, position(m, arm.hand) + glm::vec3(0.5f, 0.5f, 0.0f),
                              toleranceOf(m), r));
    ASSERT_TRUE(m.applyPose(r.pose));
    first.last = r.pose;
    EXPECT_EQ(skel::beginIkDrag(m, arm.chain, &first).from, first.from) << "continued";
    skel::Pose moved = m.pose();
    moved.angles[arm.chain[1]].x += 5.0f;
    ASSERT_TRUE(m.applyPose(moved));
    EXPECT_EQ(skel::beginIkDrag(m, arm.chain, &first).from, moved) << "the pose changed";
    ASSERT_TRUE(m.applyPose(r.pose));
    const std::vector<int> shorter(arm.chain.begin() + 1, arm.chain.end());
    EXPECT_EQ(skel::beginIkDrag(m, shorter, &first).chain, shorter);
    EXPECT_EQ(skel::beginIkDrag(m, shorter, &first).from, r.pose);
}

TEST(IkValidity, BadOptionsAreRefused) {
    SkeletalModel model;
    loadFile(model, skeltest::dataPath("human.skel"));
    skel::Pose shortPose;
    shortPose.angles.resize(3);
    skel::Pose nanPose = model.pose();
    nanPose.angles[4].y = std::nanf("");
    skel::JointLimits otherLimits;
    otherLimits.min.resize(2);
    otherLimits.max.resize(2);
    skel::IkOptions o[4];
    o[0].from = &shortPose;
    o[1].from = &nanPose;
    o[2].pole = glm::vec3(0, INFINITY, 0);
    o[3].limits = &otherLimits;
    const char* const words[] = {"start pose has 3 joints", "not finite", "pole", "limits"};
    for (int k = 0; k < 4; ++k) {
        IkResult out;
        out.iterations = 77;
        skel::Diagnostic d;
        EXPECT_FALSE(skel::solveIk(model, {3, 4, 5}, glm::vec3(0.1f), o[k], out, &d)) << words[k];
        EXPECT_NE(d.message.find(words[k]), std::string::npos) << d.str();
        EXPECT_EQ(out.iterations, 77) << "out was touched";
    }
}
