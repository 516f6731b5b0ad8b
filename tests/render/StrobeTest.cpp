// The GL-free pictures of a motion: strobe and onion-skin plans, their
// poses and fit, trails and footprints (render/Strobe.h, render/Trails.h).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "TestUtil.h"
#include "render/Picture.h"
#include "render/ScenePicture.h"
#include "skeleton/model/SkeletalModel.h"

using namespace skel;
using namespace skel::render;

namespace {

const glm::vec3 kColour(0.2f, 0.8f, 0.4f), kBack(1.0f, 1.0f, 1.0f);

// How far `c` is from kColour towards kBack, 0..1 (along the first channel).
float faded(const glm::vec3& c) {
    return (c.x - kColour.x) / (kBack.x - kColour.x);
}

SkeletalModel cmu() {
    SkeletalModel m;
    Diagnostic d;
    EXPECT_TRUE(m.loadSkeleton(skeltest::bvhPath("cmu_01_01_zyx.bvh").c_str(), &d)) << d.str();
    return m;
}

}  // namespace

// Every STEP-th frame from FIRST while <= LAST, in time order; the last in
// full colour, the oldest faded by F, linearly between; each DX further on x.
TEST(Strobe, PlanFollowsTheRangeTheFadeAndTheSpread) {
    for (const auto& [first, last, step] : {std::tuple{0, 100, 10}, {5, 5, 1}, {3, 20, 7}}) {
        const auto plan = planStrobe(first, last, step, 0.5, 0.6f, 2.0f, kColour, kBack);
        const int n = (last - first) / step + 1;
        ASSERT_EQ(static_cast<int>(plan.size()), n);
        for (int k = 0; k < n; ++k) {
            EXPECT_DOUBLE_EQ(plan[k].time, (first + k * step) * 0.5);
            EXPECT_FLOAT_EQ(plan[k].offset.x, 2.0f * static_cast<float>(k));
            EXPECT_EQ(plan[k].offset.y, 0.0f);
            const float expected =
                n > 1 ? 0.6f * static_cast<float>(n - 1 - k) / static_cast<float>(n - 1) : 0.0f;
            EXPECT_NEAR(faded(plan[k].colour), expected, 1e-6f);
        }
        EXPECT_EQ(plan.back().colour, kColour);
    }
    EXPECT_TRUE(planStrobe(10, 5, 1, 0.5, 0.6f, 0.0f, kColour, kBack).empty());
    EXPECT_TRUE(planStrobe(0, 5, 0, 0.5, 0.6f, 0.0f, kColour, kBack).empty());
}

// N ghosts each side inside the clip, faded by distance, the current frame last.
TEST(Strobe, OnionSkinFadesWithDistanceAndStaysInTheClip) {
    const auto plan = planOnionSkin(10, 100, 3, 3, 4, 1.0, 0.9f, kColour, kBack);
    const double times[] = {2, 6, 14, 18, 22, 10};  // Frame -2 is before the clip.
    const float fades[] = {0.6f, 0.3f, 0.3f, 0.6f, 0.9f, 0.0f};
    ASSERT_EQ(plan.size(), 6u);
    for (std::size_t i = 0; i < plan.size(); ++i) {
        EXPECT_DOUBLE_EQ(plan[i].time, times[i]);
        EXPECT_NEAR(faded(plan[i].colour), fades[i], 1e-6f);
    }
    const auto clipped = planOnionSkin(1, 100, 3, 3, 4, 1.0, 0.9f, kColour, kBack);
    ASSERT_EQ(clipped.size(), 4u);  // Nothing before frame 0.
    EXPECT_DOUBLE_EQ(clipped[0].time, 5.0);
    EXPECT_NEAR(faded(clipped[0].colour), 0.3f, 1e-6f);
    EXPECT_NEAR(faded(clipped[2].colour), 0.9f, 1e-6f);
    EXPECT_EQ(clipped.back().colour, kColour);
    EXPECT_DOUBLE_EQ(clipped.back().time, 1.0);
    // No ghosts after: the strobe of the same frames, colour for colour.
    const auto before = planOnionSkin(50, 100, 4, 0, 5, 0.5, 0.7f, kColour, kBack);
    const auto strobe = planStrobe(30, 50, 5, 0.5, 0.7f, 0.0f, kColour, kBack);
    ASSERT_EQ(before.size(), strobe.size());
    for (std::size_t i = 0; i < strobe.size(); ++i) {
        EXPECT_DOUBLE_EQ(before[i].time, strobe[i].time);
        EXPECT_LT(glm::length(before[i].colour - strobe[i].colour), 1e-6f);
    }
}

// Posing copies each frame's matrices, moved by the offset; the fit holds
// every drawn joint in the view's unit box; one figure is fitFor.
TEST(Strobe, PosesAreTheFramesMovedAndTheFitHoldsThemAll) {
    SkeletalModel m = cmu();
    const auto plan = planStrobe(100, 700, 150, m.clip().frameTime, 0.7f, 40.0f, kColour, kBack);
    const PosedStrobe posed = poseStrobe(m, plan);
    ASSERT_EQ(posed.joints.size(), plan.size());
    for (std::size_t i = 0; i < plan.size(); ++i) {
        ASSERT_TRUE(m.setFrame(100 + 150 * static_cast<int>(i)));
        for (std::size_t j = 0; j < m.jointCount(); ++j) {
            const glm::vec3 want = glm::vec3(m.jointMatList[j][3]) + plan[i].offset;
            EXPECT_LT(glm::length(glm::vec3(posed.joints[i][j][3]) - want), 1e-3f);
        }
    }
    const Bounds clip = clipBounds(m);
    const Fit fit = strobeFit(m, UpAxis::kY, clip, posed);
    const glm::vec3 lo = fit.matrix * glm::vec4(posed.box.min, 1.0f);
    const glm::vec3 hi = fit.matrix * glm::vec4(posed.box.max, 1.0f);
    EXPECT_LE(std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}), 0.84f + 1e-4f);
    const PosedStrobe one = poseStrobe(m, {plan.front()});
    const Fit single = strobeFit(m, UpAxis::kY, clip, one);
    EXPECT_EQ(single.matrix, fitFor(m, UpAxis::kY, clip).matrix);
}

// A trail is one segment a frame of the window, from the joint's positions,
// fading away from the current frame on both sides.
TEST(Trails, ASegmentAFrameOfTheWindowFadingWithAge) {
    SkeletalModel m = cmu();
    const ClipPositions p = samplePositions(m);
    LineList whole, window;
    appendTrail(whole, p, 23, 900, 0.0, kColour, kBack);
    EXPECT_EQ(whole.size(), 2u * (p.frames - 1));
    appendTrail(window, p, 23, 900, 0.5, kColour, kBack);  // 60 frames each side.
    ASSERT_EQ(window.size(), 2u * 120);
    EXPECT_EQ(window.front().position, p.at(840, 23));
    EXPECT_EQ(window.back().position, p.at(960, 23));
    for (std::size_t s = 0; s + 2 < window.size(); s += 2) {
        const int f = 840 + static_cast<int>(s / 2);
        const float a = faded(window[s].color), b = faded(window[s + 2].color);
        // The two segments at the current frame are both in full colour.
        EXPECT_TRUE(f < 899 ? b < a : f == 899 ? b == a : b > a) << f;
    }
    EXPECT_NEAR(faded(window.front().color), kTrailFade * 59 / 60.0f, 1e-5f);
    LineList none;
    appendTrail(none, p, 99, 900, 0.0, kColour, kBack);
    appendTrail(none, p, 3, p.frames, 0.0, kColour, kBack);
    EXPECT_TRUE(none.empty());
}

// One ring (20 segments) per contact interval on the ground, and a cross
// (2 more) in the rings of the intervals holding the current frame.
TEST(Trails, AFootprintForEachContactOnTheGround) {
    SkeletalModel m = cmu();
    const ClipPositions p = samplePositions(m);
    StatsOptions o;
    const MotionStats stats = computeStats(m, p, o);
    Ground ground;
    ground.height = 0.5f;
    ground.scale = 0.03f;
    for (const int current : {0, 250, 900}) {
        std::size_t rings = 0, crosses = 0;
        for (const FootStats& f : stats.feet) {
            for (const ContactInterval& c : f.contacts) {
                ++rings;
                crosses += current >= c.first && current <= c.last;
            }
        }
        LineList lines;
        appendFootprints(lines, p, stats, ground, current, kBack);
        EXPECT_EQ(lines.size(), 2 * (20 * rings + 2 * crosses)) << current;
        for (const LineVertex& v : lines) {
            EXPECT_GT(v.position.y, ground.height);
            EXPECT_LT(v.position.y, ground.height + 0.1f);
        }
    }
}

namespace {

// The CMU walk and a second clip, in a row; the second starts 0.25 s late.
Scene twoInARow() {
    Scene scene;
    for (const char* file : {"cmu_01_01_zyx.bvh", "walk01_zxy.bvh"}) {
        SkeletalModel m;
        Diagnostic d;
        EXPECT_TRUE(m.loadSkeleton(skeltest::bvhPath(file).c_str(), &d)) << d.str();
        scene.add(std::move(m), file);
    }
    scene[1].timeOffset = 0.25;
    scene.arrange(SceneLayout::kRow, 1);
    return scene;
}

float largestDifference(const glm::mat4& a, const glm::mat4& b) {
    float most = 0.0f;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            most = std::max(most, std::abs(a[c][r] - b[c][r]));
        }
    }
    return most;
}

}  // namespace

// A scene's strobe is each character's own strobe (poseStrobe at its local
// times) moved as the scene places it - positions scaled and placed, bone
// lengths scaled - plus the moment's offset, in its colour faded by the
// moment's fade; the box holds every drawn joint.
TEST(SceneStrobe, EachCharacterIsItsOwnStrobePlacedAndFaded) {
    Scene scene = twoInARow();
    ASSERT_NE(scene[1].scale, 1.0f);  // walk01 is in other units: the rule is tested with a scale.
    ASSERT_NE(scene[1].placement, glm::vec3(0.0f));
    const auto plan = planStrobe(0, 300, 50, 1.0 / 120.0, 0.6f, 3.0f, kColour, kBack);
    const PosedStrobe posed = poseSceneStrobe(scene, plan, kBack);
    ASSERT_EQ(posed.joints.size(), 2 * plan.size());
    for (std::size_t i = 0; i < 2; ++i) {
        Character& c = scene[i];
        std::vector<StrobeFigure> local = plan;
        for (StrobeFigure& s : local) {
            s.time = Scene::localTime(c, s.time);
            s.offset = glm::vec3(0.0f);
        }
        const PosedStrobe alone = poseStrobe(c.model, local);
        for (std::size_t k = 0; k < plan.size(); ++k) {
            const std::size_t f = 2 * k + i;  // Moment by moment, the characters in order.
            EXPECT_EQ(posed.colours[f], fadeTowards(c.colour, kBack, plan[k].fade));
            const glm::vec3 move = plan[k].offset + c.placement;
            for (std::size_t j = 0; j < alone.joints[k].size(); ++j) {
                glm::mat4 want = alone.joints[k][j];
                want[3] = glm::vec4(glm::vec3(want[3]) * c.scale + move, 1.0f);
                EXPECT_LT(largestDifference(posed.joints[f][j], want), 1e-3f * c.scale)
                    << i << " " << k << " " << j;
                const glm::vec3 p(posed.joints[f][j][3]);
                EXPECT_TRUE(glm::all(glm::lessThanEqual(posed.box.min, p)) &&
                            glm::all(glm::lessThanEqual(p, posed.box.max)));
            }
            for (std::size_t b = 0; b < alone.bones[k].size(); ++b) {
                glm::mat4 want = alone.bones[k][b];
                want[2] *= c.scale;
                want[3] = glm::vec4(glm::vec3(want[3]) * c.scale + move, 1.0f);
                EXPECT_LT(largestDifference(posed.bones[f][b], want), 1e-3f * c.scale);
            }
        }
    }
    EXPECT_FLOAT_EQ(plan.back().fade, 0.0f);
    EXPECT_FLOAT_EQ(plan.front().fade, 0.6f);
}

// Trails and footprints come from each character's positions in scene
// units: its model's, scaled and placed; a hidden character draws none.
TEST(SceneStrobe, MotionIsSampledInSceneUnits) {
    Scene scene = twoInARow();
    ScenePictureOptions options;
    options.trails = {{0}, {0}};
    options.footprints = true;
    const std::vector<MotionSamples> motion = sampleSceneMotion(scene, options);
    ASSERT_EQ(motion.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const ClipPositions own = samplePositions(scene[i].model);
        ASSERT_EQ(motion[i].positions.world.size(), own.world.size());
        for (const std::size_t p : {std::size_t{0}, own.world.size() / 2, own.world.size() - 1}) {
            const glm::vec3 want = own.world[p] * scene[i].scale + scene[i].placement;
            EXPECT_LT(glm::length(motion[i].positions.world[p] - want), 1e-4f * scene[i].scale);
        }
        EXPECT_FALSE(motion[i].stats.feet.empty());
    }
    ScenePicture both, one;
    composeScenePicture(scene, options, &motion, {}, 200, 150, 1.0, both);
    scene[1].visible = false;
    composeScenePicture(scene, options, &motion, {}, 200, 150, 1.0, one);
    EXPECT_EQ(both.frame.figures.size(), 2u);
    EXPECT_EQ(one.frame.figures.size(), 1u);
    EXPECT_LT(one.lines.size(), both.lines.size());
}
