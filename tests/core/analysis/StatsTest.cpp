// Stats: every number of docs/stats.md on synthetic clips whose answers are
// worked out by hand here, the feet found by geometry, absent numbers, bad
// options, and the real CMU clip.
//
// The figure: Hips at (0, 1, 0) with position channels, LeftFoot and
// RightFoot under it (rest offsets (+-0.25, -1, 0), position channels, so
// the test sets each foot's place exactly) and a Head End Site 0.75 above.
// Every coordinate is a multiple of 1/512 and every frame time a power of
// two, so the positions are exact in floats.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "TestUtil.h"
#include "core/model/ChannelLists.h"
#include "skeleton/analysis/Stats.h"
#include "skeleton/model/SkeletalModel.h"
#include "skeleton/posing/Mirror.h"

using skel::Channel;
using skel::MotionStats;
using skel::StatsOptions;
using skeltest::channelList;

namespace {

constexpr int kHips = 0, kLeft = 1, kRight = 2, kHead = 3;

// World positions of the hips and the two feet in one frame.
struct Frame {
    glm::vec3 hips{0, 1, 0};
    glm::vec3 left{0.25f, 0, 0};
    glm::vec3 right{-0.25f, 0, 0};
};

// The figure with a clip of `frames` frames, frame f placed by place(f).
// The feet's channels hold their translation from the hips.
void build(SkeletalModel& model, int frames, double frameTime,
           const std::function<Frame(int)>& place,
           std::vector<std::string> names = {"Hips", "LeftFoot", "RightFoot", "Head"}) {
    const skel::ChannelList pos =
        channelList({Channel::kXposition, Channel::kYposition, Channel::kZposition});
    skel::SkelData d;
    d.parents = {-1, 0, 0, 0};
    d.offsets = {{0, 1, 0}, {0.25f, -1, 0}, {-0.25f, -1, 0}, {0, 0.75f, 0}};
    d.names = std::move(names);
    d.channels = {pos, pos, pos, skel::ChannelList{}};
    d.endSites = {0, 0, 0, 1};
    d.lines = {1, 2, 3, 4};
    d.depths = {0, 1, 1, 1};
    d.root = 0;
    d.maxDepth = 1;
    skel::Clip clip;
    clip.channelCount = 9;
    clip.frameCount = frames;
    clip.frameTime = frameTime;
    for (int f = 0; f < frames; ++f) {
        const Frame p = place(f);
        for (const glm::vec3& v : {p.hips, p.left - p.hips, p.right - p.hips}) {
            clip.values.insert(clip.values.end(), {v.x, v.y, v.z});
        }
    }
    skel::Diagnostic diag;
    ASSERT_TRUE(model.loadSkeletonData(d, clip, "figure.bvh", &diag)) << diag.str();
}

MotionStats stats(SkeletalModel& model, const StatsOptions& options = {}) {
    MotionStats s;
    skel::Diagnostic diag;
    EXPECT_TRUE(skel::computeStats(model, options, s, &diag)) << diag.str();
    return s;
}

// Frames 4..7 of 10, dt 1/8 s: the left foot on the ground, sliding 1/8 a
// frame along x (1 unit a second); in the air (y 0.5) before and after.
// The right foot stands still at (-0.25, 0, 0) throughout.
Frame slide(int f) {
    Frame p;
    const int on = std::min(std::max(f, 4), 7) - 4;  // Frames slid so far.
    p.left = glm::vec3(0.25f + 0.125f * static_cast<float>(on), f >= 4 && f <= 7 ? 0.0f : 0.5f, 0);
    return p;
}

}  // namespace

TEST(Stats, BadOptionsAndAClipOfNoFramesAreRefused) {
    SkeletalModel model;
    build(model, 3, 0.125, [](int) { return Frame{}; });
    MotionStats s;
    s.frames = 99;
    skel::Diagnostic diag;
    const auto refused = [&](const StatsOptions& o, const std::string& why) {
        EXPECT_FALSE(skel::computeStats(model, o, s, &diag));
        EXPECT_EQ(diag.str(), "figure.bvh: error: " + why);
        EXPECT_EQ(s.frames, 99);  // Untouched.
    };
    StatsOptions up;
    up.up = 0;
    refused(up, "the up axis must be 1 (y) or 2 (z), not 0");
    StatsOptions negative;
    negative.contactHeight = -0.5;
    refused(negative, "the contact height and skate speed must be 0 or more");
    StatsOptions nan;
    nan.ground = std::nan("");
    refused(nan, "the ground, contact height and skate speed must be finite");
    StatsOptions foot;
    foot.feet = {1, 4};
    refused(foot, "foot joint 4 is not a joint of the model (0..3)");

    SkeletalModel still;
    ASSERT_TRUE(still.loadSkeleton(skeltest::dataPath("human.skel").c_str()));
    EXPECT_FALSE(skel::computeStats(still, {}, s, &diag));
    EXPECT_EQ(diag.str(), skeltest::dataPath("human.skel") +
                              ": error: no motion to measure: the statistics need a clip with "
                              "frames");
}

TEST(Stats, TheFeetAreTheLowestLeafOnEachSideByGeometry) {
    SkeletalModel model;
    build(model, 1, 0.125, [](int) { return Frame{}; });
    const skel::Feet feet = skel::findFeet(model, 1);
    ASSERT_EQ(feet.joints, (std::vector<int>{kLeft, kRight})) << feet.absent;
    EXPECT_EQ(feet.sides, (std::vector<int>{1, -1}));
    // Along z, the lowest leaf of each side is still the only one on it.
    EXPECT_EQ(skel::findFeet(model, 2).joints, (std::vector<int>{kLeft, kRight}));
    // Names that say no side, or the wrong one, find the same two feet: the
    // geometry decides. Only which is called left follows the names (by
    // them the plane's normal points to Left; without them along +x).
    SkeletalModel plain, swapped;
    build(plain, 1, 0.125, [](int) { return Frame{}; }, {"a", "b", "c", "d"});
    EXPECT_EQ(skel::findFeet(plain, 1).joints, (std::vector<int>{kLeft, kRight}));
    build(swapped, 1, 0.125, [](int) { return Frame{}; },
          {"Hips", "RightFoot", "LeftFoot", "Head"});
    EXPECT_EQ(skel::findFeet(swapped, 1).joints, (std::vector<int>{kRight, kLeft}));

    // A chain has no mirror plane: no feet, and the ground is the lowest
    // joint's (here the end, at 0.5 - 1 = -0.5 in every frame).
    SkeletalModel chain;
    ASSERT_TRUE(chain.loadSkeletonFromText(
        "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\nEnd "
        "Site\n{\nOFFSET 0 -1 0\n}\n}\nMOTION\nFrames: 2\nFrame Time: 0.5\n0 0.5 0\n1 0.5 0\n",
        "chain.bvh"));
    const skel::Feet none = skel::findFeet(chain, 1);
    EXPECT_TRUE(none.joints.empty());
    EXPECT_EQ(none.absent, "no mirror symmetry found");
    const MotionStats s = stats(chain);
    EXPECT_TRUE(s.feet.empty());
    EXPECT_EQ(s.feetAbsent, "no mirror symmetry found");
    EXPECT_EQ(s.ground, -0.5);
}

TEST(Stats, ASlidingFootDuringAKnownContactWithTheOtherPlanted) {
    SkeletalModel model;
    build(model, 10, 0.125, slide);
    StatsOptions o;
    o.ground = 0.0;
    o.contactHeight = 0.25;
    o.skateSpeed = 0.75;
    const MotionStats s = stats(model, o);
    ASSERT_EQ(s.feet.size(), 2u);
    const skel::FootStats& left = s.feet[0];
    EXPECT_EQ(left.joint, kLeft);
    EXPECT_EQ(left.side, 1);
    EXPECT_EQ(left.contactFrames, 4);
    ASSERT_EQ(left.contacts.size(), 1u);
    EXPECT_EQ(left.contacts[0].first, 4);
    EXPECT_EQ(left.contacts[0].last, 7);
    // In contact at f and f+1 for f = 4, 5, 6: three frames at 0.125 / 0.125 s.
    EXPECT_EQ(left.skating.frames, 3);
    EXPECT_DOUBLE_EQ(left.skating.meanSpeed, 1.0);
    EXPECT_DOUBLE_EQ(left.skating.share, 1.0);  // 1 > 0.75 each time.
    const skel::FootStats& right = s.feet[1];
    EXPECT_EQ(right.joint, kRight);
    EXPECT_EQ(right.side, -1);
    EXPECT_EQ(right.contactFrames, 10);
    ASSERT_EQ(right.contacts.size(), 1u);
    EXPECT_EQ(right.contacts[0].last, 9);
    EXPECT_EQ(right.skating.frames, 9);
    EXPECT_EQ(right.skating.meanSpeed, 0.0);
    EXPECT_EQ(right.skating.share, 0.0);

    // A speed threshold above the slide: none of it counts as skating.
    o.skateSpeed = 1.5;
    EXPECT_EQ(stats(model, o).feet[0].skating.share, 0.0);
    // Feet named: only those, in the order given, without sides.
    o.feet = {kRight};
    const MotionStats named = stats(model, o);
    ASSERT_EQ(named.feet.size(), 1u);
    EXPECT_EQ(named.feet[0].joint, kRight);
    EXPECT_EQ(named.feet[0].side, 0);
}

TEST(Stats, TheDefaultsScaleWithTheFiguresSize) {
    SkeletalModel model;
    build(model, 10, 0.125, slide);
    const MotionStats s = stats(model);
    // Frame 0's box: x -0.25..0.25, y 0 (the right foot)..1.75 (the head).
    EXPECT_DOUBLE_EQ(s.size, 1.75);
    EXPECT_DOUBLE_EQ(s.contactHeight, 0.03 * 1.75);
    EXPECT_DOUBLE_EQ(s.skateSpeed, 0.3 * 1.75);
    EXPECT_FALSE(s.groundGiven || s.contactHeightGiven || s.skateSpeedGiven);
    // The right foot is at 0 in every frame: so is the lowest foot, and its
    // 5th percentile.
    EXPECT_EQ(s.ground, 0.0);
    EXPECT_EQ(s.feet[0].contactFrames, 4);           // 0.5 in the air is above 0.0525.
    EXPECT_DOUBLE_EQ(s.feet[0].skating.share, 1.0);  // 1 > 0.525.

    // The same figure twice the size: every default doubles, every count
    // stays.
    SkeletalModel big;
    build(big, 10, 0.125, [](int f) {
        Frame p = slide(f);
        p.hips *= 2.0f, p.left *= 2.0f, p.right *= 2.0f;
        return p;
    });
    const MotionStats b = stats(big);
    EXPECT_DOUBLE_EQ(b.size, 2.0 + 0.75);  // The head's offset is not scaled.
    EXPECT_DOUBLE_EQ(b.contactHeight, 0.03 * b.size);
    EXPECT_EQ(b.feet[0].contactFrames, 4);
    EXPECT_DOUBLE_EQ(b.feet[0].skating.meanSpeed, 2.0);
}

TEST(Stats, AJointDippingUnderTheGroundAndTheRobustGround) {
    // 100 frames, both feet on the ground, but the left foot 0.5 under it in
    // frames 40..42: the lowest foot is 0 in 97 frames and -0.5 in 3, so its
    // 5th percentile (rank floor(0.05 * 99) = 4 of 0..99) is 0.
    SkeletalModel model;
    build(model, 100, 0.125, [](int f) {
        Frame p;
        if (f >= 40 && f <= 42) {
            p.left.y = -0.5f;
        }
        return p;
    });
    const MotionStats s = stats(model);
    EXPECT_EQ(s.ground, 0.0);
    EXPECT_DOUBLE_EQ(s.penetration.depth, 0.5);
    EXPECT_EQ(s.penetration.frame, 40);  // The first frame it is that deep.
    EXPECT_EQ(s.penetration.joint, kLeft);
    // Against a ground given 0.25 lower, 0.25 deep.
    StatsOptions o;
    o.ground = -0.25;
    EXPECT_DOUBLE_EQ(stats(model, o).penetration.depth, 0.25);
    // Nothing under a ground given below every joint: depth 0, no frame.
    o.ground = -1.0;
    const MotionStats none = stats(model, o);
    EXPECT_EQ(none.penetration.depth, 0.0);
    EXPECT_EQ(none.penetration.frame, -1);
    EXPECT_EQ(none.penetration.joint, -1);
}

TEST(Stats, ConstantVelocityHasNoJitterAndAKnownPath) {
    // The whole figure moves (3, 0, 4)/64 a frame, dt 1/8 s: 5/64 a frame
    // on the ground, 0.625 a second, 7 steps in 8 frames.
    const auto move = [](int f) {
        Frame p;
        const glm::vec3 step = glm::vec3(3, 0, 4) * (static_cast<float>(f) / 64.0f);
        p.hips += step, p.left += step, p.right += step;
        return p;
    };
    SkeletalModel model;
    build(model, 8, 0.125, move);
    const MotionStats s = stats(model);
    ASSERT_TRUE(s.jitter.absent.empty()) << s.jitter.absent;
    EXPECT_EQ(s.jitter.meanJerk, 0.0);
    ASSERT_TRUE(s.path.absent.empty()) << s.path.absent;
    EXPECT_DOUBLE_EQ(s.path.length, 7 * 5.0 / 64);
    EXPECT_DOUBLE_EQ(s.path.meanSpeed, 0.625);
    // Both feet slide at 0.625 a second: above 0.3 S = 0.525.
    EXPECT_DOUBLE_EQ(s.feet[0].skating.meanSpeed, 0.625);
    EXPECT_DOUBLE_EQ(s.feet[1].skating.share, 1.0);
    // With z up the ground plane is x, y: only the 3/64 along x counts.
    StatsOptions zUp;
    zUp.up = 2;
    EXPECT_DOUBLE_EQ(stats(model, zUp).path.length, 7 * 3.0 / 64);
}

TEST(Stats, JitterIsTheMeanJerk) {
    // Every joint moves x = t^3 (t = f / 8 s): the third difference of
    // (f / 8)^3 is 6 / 512 = 6 dt^3, so the jerk is 6 for each of the four
    // joints in each of the 8 - 3 = 5 windows.
    SkeletalModel model;
    build(model, 8, 0.125, [](int f) {
        Frame p;
        const float x = static_cast<float>(f * f * f) / 512.0f;
        p.hips.x += x, p.left.x += x, p.right.x += x;
        return p;
    });
    EXPECT_DOUBLE_EQ(stats(model).jitter.meanJerk, 6.0);
}

TEST(Stats, ABoneThatStretchesByAKnownFactor) {
    // The left foot's translation from the hips is the rest offset in frames
    // 0 and 2, 1.5 times it in frame 1: (1.5 - 1) / 1 of its rest length.
    SkeletalModel model;
    build(model, 3, 0.125, [](int f) {
        Frame p;
        p.left = p.hips + glm::vec3(0.25f, -1, 0) * (f == 1 ? 1.5f : 1.0f);
        return p;
    });
    MotionStats s = stats(model);
    ASSERT_TRUE(s.boneLengthDrift.absent.empty());
    EXPECT_NEAR(s.boneLengthDrift.largest, 0.5, 1e-12);
    EXPECT_EQ(s.boneLengthDrift.joint, kLeft);
    // The right foot shrinks to 0.25 of its length: 0.75, now the largest.
    SkeletalModel shrink;
    build(shrink, 3, 0.125, [](int f) {
        Frame p;
        p.right = p.hips + glm::vec3(-0.25f, -1, 0) * (f == 2 ? 0.25f : 1.0f);
        return p;
    });
    s = stats(shrink);
    EXPECT_NEAR(s.boneLengthDrift.largest, 0.75, 1e-12);
    EXPECT_EQ(s.boneLengthDrift.joint, kRight);
    // A rigid clip: exactly 0, the first bone named.
    SkeletalModel rigid;
    build(rigid, 3, 0.125, [](int) { return Frame{}; });
    s = stats(rigid);
    EXPECT_EQ(s.boneLengthDrift.largest, 0.0);
    EXPECT_EQ(s.boneLengthDrift.joint, kLeft);
}

TEST(Stats, WhatAShortClipCannotMeasureIsAbsentNotZero) {
    SkeletalModel one;
    build(one, 1, 0.125, [](int) { return Frame{}; });
    MotionStats s = stats(one);
    EXPECT_EQ(s.jitter.absent, "needs 4 frames, the clip has 1");
    EXPECT_EQ(s.path.absent, "needs 2 frames, the clip has 1");
    EXPECT_EQ(s.feet[0].skating.absent, "needs 2 frames, the clip has 1");
    EXPECT_EQ(s.feet[0].contactFrames, 1);  // A contact needs one frame.
    EXPECT_TRUE(s.boneLengthDrift.absent.empty());

    SkeletalModel three;
    build(three, 3, 0.125, [](int) { return Frame{}; });
    s = stats(three);
    EXPECT_EQ(s.jitter.absent, "needs 4 frames, the clip has 3");
    EXPECT_TRUE(s.path.absent.empty());
    EXPECT_TRUE(s.feet[0].skating.absent.empty());

    // A foot never on the ground two frames running has no skating.
    SkeletalModel hop;
    build(hop, 4, 0.125, [](int f) {
        Frame p;
        p.left.y = f % 2 == 0 ? 0.0f : 0.5f;
        return p;
    });
    s = stats(hop);
    EXPECT_EQ(s.feet[0].contacts.size(), 2u);
    EXPECT_EQ(s.feet[0].skating.absent, "never in contact in two frames in a row");
    EXPECT_TRUE(s.feet[1].skating.absent.empty());
}

// The real clip (CMU 01_01, a walk with jumps): two feet found on opposite
// sides of its plane, each on the ground part of the time and not all of it,
// in several steps, skating slower than its threshold on average, its toes
// a little under the estimated ground now and then; a rigid rig drifts by
// exactly nothing.
TEST(Stats, TheCmuClipHasTwoFeetWithPlausibleContacts) {
    SkeletalModel model;
    ASSERT_TRUE(model.loadSkeleton(skeltest::bvhPath("cmu_01_01_zyx.bvh").c_str()));
    const MotionStats s = stats(model);
    ASSERT_EQ(s.feet.size(), 2u) << s.feetAbsent;
    EXPECT_EQ(s.feet[0].side, 1);
    EXPECT_EQ(s.feet[1].side, -1);
    const skel::Symmetry symmetry = skel::findSymmetry(model);
    for (const skel::FootStats& foot : s.feet) {
        SCOPED_TRACE(model.jointName(foot.joint));
        EXPECT_TRUE(model.joint(static_cast<std::size_t>(foot.joint)).children.empty());
        EXPECT_GT(foot.contactFrames, s.frames / 10);
        EXPECT_LT(foot.contactFrames, s.frames);
        EXPECT_GE(foot.contacts.size(), 2u);
        ASSERT_TRUE(foot.skating.absent.empty());
        EXPECT_LT(foot.skating.meanSpeed, s.skateSpeed);
    }
    EXPECT_EQ(symmetry.partner[static_cast<std::size_t>(s.feet[0].joint)], s.feet[1].joint);
    EXPECT_EQ(s.boneLengthDrift.largest, 0.0);
    // Under the 5th percentile of the lowest foot, but by little.
    EXPECT_GT(s.penetration.depth, 0.0);
    EXPECT_LT(s.penetration.depth, 0.05 * s.size);
    EXPECT_GT(s.path.length, s.size);  // It goes somewhere.
    EXPECT_TRUE(std::isfinite(s.jitter.meanJerk));
    EXPECT_GT(s.jitter.meanJerk, 0.0);
}
