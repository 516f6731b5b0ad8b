// The scene of characters (issue 37): sampling at mixed rates and time
// offsets against cases worked out by hand, the scale rule, names, colours,
// and layouts that never overlap, over random boxes and random figures.
#include "skeleton/scene/Scene.h"

#include <cmath>
#include <random>
#include <sstream>

#include "ModelLoad.h"
#include "TestUtil.h"

using namespace skel;

namespace {

// A figure whose root moves along x by `step` units a frame (x = step * f)
// and turns its one child about z by `degrees` a frame; two legs make the
// root its top joint. Offsets are multiplied by `unit`.
std::string walker(int frames, double frameTime, double step, double degrees, double unit = 1.0) {
    std::ostringstream s;
    s << "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n"
      << " CHANNELS 4 Xposition Yposition Zposition Zrotation\n"
      << " JOINT Chest\n {\n  OFFSET 0 " << 3 * unit << " 0\n  CHANNELS 1 Zrotation\n"
      << "  End Site\n  {\n   OFFSET 0 " << 4 * unit << " 0\n  }\n }\n"
      << " JOINT LegL\n {\n  OFFSET " << unit << " 0 0\n  CHANNELS 1 Zrotation\n"
      << "  End Site\n  {\n   OFFSET 0 " << -5 * unit << " 0\n  }\n }\n"
      << " JOINT LegR\n {\n  OFFSET " << -unit << " 0 0\n  CHANNELS 1 Zrotation\n"
      << "  End Site\n  {\n   OFFSET 0 " << -5 * unit << " 0\n  }\n }\n}\n"
      << "MOTION\nFrames: " << frames << "\nFrame Time: " << frameTime << "\n";
    for (int f = 0; f < frames; ++f) {
        s << step * f << " 0 0 0 " << degrees * f << " 0 0\n";
    }
    return s.str();
}

SkeletalModel load(const std::string& text, const char* name = "test.bvh") {
    SkeletalModel m;
    Diagnostic d;
    EXPECT_TRUE(m.loadSkeletonFromText(text, name, &d)) << d.str();
    return m;
}

float rootX(const Character& c) {
    return c.joints[static_cast<std::size_t>(c.model.rootIndex())][3].x;
}

}  // namespace

// ---- Time.

// A: 25 fps, 26 frames (1 s), 1 unit a frame. B: 10 fps, 6 frames (0.5 s),
// 10 units a frame, starting 0.25 s into the scene.
TEST(SceneTime, MixedRatesAndOffsetsSampleEachClipAtItsOwnTime) {
    Scene scene;
    scene.add(load(walker(26, 0.04, 1.0, 0.0)), "a.bvh");
    scene.add(load(walker(6, 0.1, 10.0, 0.0)), "b.bvh");
    scene[1].timeOffset = 0.25;
    EXPECT_DOUBLE_EQ(scene.duration(), 1.0);  // max(0 + 1, 0.25 + 0.5)

    scene.setTime(0.5);
    EXPECT_NEAR(rootX(scene[0]), 12.5f, 1e-4f);  // A half-way from frame 12 to 13
    EXPECT_NEAR(rootX(scene[1]), 25.0f, 1e-4f);  // B at 0.25 s: half-way from frame 2 to 3
    scene.setTime(0.1);                          // B has not started: its first frame
    EXPECT_NEAR(rootX(scene[0]), 2.5f, 1e-4f);
    EXPECT_NEAR(rootX(scene[1]), 0.0f, 1e-6f);
    scene.setTime(0.9);  // B has ended: its last frame
    EXPECT_NEAR(rootX(scene[0]), 22.5f, 1e-4f);
    EXPECT_NEAR(rootX(scene[1]), 50.0f, 1e-4f);

    scene[1].outside = Outside::kLoop;  // 0.9 - 0.25 = 0.65 s = 0.15 s into the second lap
    scene.setTime(0.9);
    EXPECT_NEAR(rootX(scene[1]), 15.0f, 1e-3f);
    scene.setTime(0.0);  // -0.25 s: 0.25 s into the lap before
    EXPECT_NEAR(rootX(scene[1]), 25.0f, 1e-3f);
}

TEST(SceneTime, LocalTimeHoldsOrWraps) {
    Scene scene;
    scene.add(load(walker(11, 0.1, 1.0, 0.0)), "a.bvh");  // 1 s
    Character& c = scene[0];
    c.timeOffset = 2.0;
    EXPECT_DOUBLE_EQ(Scene::localTime(c, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(Scene::localTime(c, 2.5), 0.5);
    EXPECT_DOUBLE_EQ(Scene::localTime(c, 7.0), 1.0);
    c.outside = Outside::kLoop;
    EXPECT_NEAR(Scene::localTime(c, 4.25), 0.25, 1e-12);
    EXPECT_NEAR(Scene::localTime(c, 1.75), 0.75, 1e-12);
    EXPECT_DOUBLE_EQ(scene.duration(), 3.0);
    for (double t = -3.0; t < 9.0; t += 0.0137) {
        const double u = Scene::localTime(c, t);
        EXPECT_GE(u, 0.0);
        EXPECT_LT(u, 1.0);
    }
}

// The interpolation is the viewer's: the same matrices as setTime on a
// model of its own, for rotations between frames too.
TEST(SceneTime, SamplesWithTheModelsOwnInterpolation) {
    const std::string text = walker(5, 0.125, 2.0, 40.0);
    Scene scene;
    scene.add(load(walker(9, 0.05, 1.0, 0.0)), "first.bvh");
    scene.add(load(text), "second.bvh");
    scene[1].timeOffset = 0.1;
    SkeletalModel alone = load(text);
    for (double t : {0.0, 0.13, 0.2, 0.31, 0.47, 0.6}) {
        scene.setTime(t);
        alone.setTime(std::clamp(t - 0.1, 0.0, 0.5));
        ASSERT_EQ(scene[1].joints.size(), alone.jointMatList.size());
        for (std::size_t j = 0; j < alone.jointMatList.size(); ++j) {
            EXPECT_TRUE(skeltest::near(scene[1].joints[j], alone.jointMatList[j], 1e-5f))
                << "t " << t << " joint " << j;
        }
    }
    scene.setTime(std::nan(""));  // Changes nothing.
    EXPECT_EQ(scene[1].model.pose(), alone.pose());
}

// ---- Scale.

TEST(SceneScale, SpanIsTheLargestSideOfTheRestBoxBelowTheTopJoint) {
    // From the legs' ends (y -5) to the chest's (y 7); x only -1 to 1. The
    // motion (moving, turning) does not count.
    EXPECT_NEAR(skeletonSpan(load(walker(2, 0.1, 0, 0))), 12.0, 1e-9);
    EXPECT_NEAR(skeletonSpan(load(walker(4, 0.1, 3, 50))), 12.0, 1e-9);
    EXPECT_NEAR(skeletonSpan(load(walker(2, 0.1, 0, 0, 2.54))), 12.0 * 2.54, 1e-5);
    // A reference root far above the hips, as Bandai-Namco's: not counted.
    const std::string reference =
        "HIERARCHY\nROOT joint_Root\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition "
        "Zposition Zrotation Xrotation Yrotation\n JOINT Hips\n {\n  OFFSET 0 93 -452\n"
        "  CHANNELS 3 Zrotation Xrotation Yrotation\n"
        "  JOINT A\n  {\n   OFFSET 0 2 0\n   CHANNELS 1 Zrotation\n   End Site\n   {\n"
        "    OFFSET 0 1 0\n   }\n  }\n"
        "  JOINT B\n  {\n   OFFSET 0 -4 0\n   CHANNELS 1 Zrotation\n   End Site\n   {\n"
        "    OFFSET 3 0 0\n   }\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n"
        "0 0 0 0 0 0 0 0 0 0 0\n";
    EXPECT_NEAR(skeletonSpan(load(reference)), 7.0, 1e-6);  // B's y -4 to A's end's 3
    // A chain without branches: all of it (the snake's 40 joints).
    SkeletalModel snake;
    skeltest::loadFile(snake, skeltest::dataPath("snake.skel"));
    const glm::vec3 size = restBounds(snake).size();
    EXPECT_NEAR(skeletonSpan(snake), std::max({size.x, size.y, size.z}), 1e-6);
    EXPECT_GT(skeletonSpan(snake), 0.5);
}

TEST(SceneScale, OneRigGetsExactlyOneScaleAndOtherUnitsMatchTheFirst) {
    Scene scene;
    scene.add(load(walker(3, 0.1, 1, 5)), "a.bvh");
    scene.add(load(walker(7, 0.02, 3, -2, 2.54)), "inches.bvh");
    scene.add(load(walker(4, 0.05, 1, 1, 2.54)), "inches-other-clip.bvh");
    scene.add(load(walker(9, 0.1, 0, 0)), "same-rig-as-first.bvh");
    EXPECT_EQ(scene[0].scale, 1.0f);
    EXPECT_EQ(scene[3].scale, 1.0f);            // Exactly.
    EXPECT_EQ(scene[1].scale, scene[2].scale);  // Exactly.
    EXPECT_NEAR(scene[1].scale, 1 / 2.54, 1e-6);
    // Positions scale; joints stay rigid, bones keep their radius.
    scene.setTime(0.0);
    const Character& c = scene[1];
    for (std::size_t j = 0; j < c.joints.size(); ++j) {
        EXPECT_TRUE(skeltest::near(glm::vec3(c.joints[j][3]),
                                   glm::vec3(c.model.jointMatList[j][3]) * c.scale, 1e-5f));
        EXPECT_TRUE(
            skeltest::near(glm::mat3(c.joints[j]), glm::mat3(c.model.jointMatList[j]), 0.0f));
    }
    for (std::size_t b = 0; b < c.bones.size(); ++b) {
        EXPECT_EQ(glm::length(glm::vec3(c.bones[b][0])),
                  glm::length(glm::vec3(c.model.boneMatList[b][0])));
        EXPECT_NEAR(glm::length(glm::vec3(c.bones[b][2])),
                    glm::length(glm::vec3(c.model.boneMatList[b][2])) * c.scale, 1e-5f);
    }
    // The first removed, the next one is the reference.
    scene.remove(0);
    EXPECT_EQ(scene[0].scale, 1.0f);
    EXPECT_EQ(scene[1].scale, 1.0f);
    EXPECT_NEAR(scene[2].scale, 2.54, 1e-5);
    EXPECT_EQ(scene[2].name, "same-rig-as-first");
}

TEST(SceneScale, OneCharacterHasExactlyItsModelsMatrices) {
    SkeletalModel cmu;
    skeltest::loadFile(cmu, skeltest::bvhPath("cmu_01_01_zyx.bvh"));
    Scene scene;
    scene.add(std::move(cmu), "cmu.bvh");
    scene.setTime(3.3);
    EXPECT_EQ(scene[0].joints, scene[0].model.jointMatList);
    EXPECT_EQ(scene[0].bones, scene[0].model.boneMatList);
}

// ---- Names, colours, visibility.

TEST(SceneNames, FileStemsMadeUnique) {
    EXPECT_EQ(displayName("clips/walk.bvh", {}), "walk");
    EXPECT_EQ(displayName("walk", {}), "walk");
    EXPECT_EQ(displayName("-", {}), "stdin");
    EXPECT_EQ(displayName("a/.hidden", {}), ".hidden");
    EXPECT_EQ(displayName("a/b.c.bvh", {}), "b.c");
    EXPECT_EQ(displayName("other/walk.bvh", {"walk"}), "walk-2");
    EXPECT_EQ(displayName("walk.bvh", {"walk", "walk-2"}), "walk-3");
    Scene scene;
    for (const char* path : {"a/walk.bvh", "b/walk.bvh", "walk-2.bvh", "c/walk.BVH"}) {
        scene.add(load(walker(2, 0.1, 0, 0)), path);
    }
    EXPECT_EQ(scene[0].name, "walk");
    EXPECT_EQ(scene[1].name, "walk-2");
    EXPECT_EQ(scene[2].name, "walk-2-2");
    EXPECT_EQ(scene[3].name, "walk-3");
}

TEST(SceneColours, FirstIsTheAssignmentsOthersAreDistinctFromItAndTheSelection) {
    EXPECT_EQ(characterColour(0), glm::vec3(0.6f, 1.0f, 0.6f));
    const auto& palette = characterPalette();
    for (std::size_t i = 0; i < palette.size(); ++i) {
        EXPECT_EQ(characterColour(i + 1), palette[i]);
        EXPECT_EQ(characterColour(i + 1 + kPaletteSize), palette[i]);
        EXPECT_GT(glm::length(palette[i] - kFirstCharacterColour), 0.35f) << i;
        EXPECT_GT(glm::length(palette[i] - kSelectionColour), 0.35f) << i;
        for (std::size_t k = 0; k < i; ++k) {
            EXPECT_GT(glm::length(palette[i] - palette[k]), 0.3f) << i << " " << k;
        }
    }
    Scene scene;
    scene.add(load(walker(2, 0.1, 0, 0)), "a.bvh");
    scene.add(load(walker(2, 0.1, 0, 0)), "b.bvh");
    EXPECT_EQ(scene[0].colour, kFirstCharacterColour);
    EXPECT_EQ(scene[1].colour, palette[0]);
}

TEST(SceneVisibility, SoloShowsOnlyTheSoloedThatAreVisible) {
    Scene scene;
    for (const char* path : {"a.bvh", "b.bvh", "c.bvh"}) {
        scene.add(load(walker(2, 0.1, 0, 0)), path);
    }
    EXPECT_TRUE(scene.drawn(0) && scene.drawn(1) && scene.drawn(2));
    scene[1].visible = false;
    EXPECT_FALSE(scene.drawn(1));
    scene[2].solo = true;
    EXPECT_FALSE(scene.drawn(0));
    EXPECT_TRUE(scene.drawn(2));
    scene[1].solo = true;  // Soloed but hidden.
    EXPECT_FALSE(scene.drawn(1));
}

// ---- Layouts.

namespace {

// Placed boxes i and k lie apart on the ground (x and `depth`) by at least
// most of the margin.
::testing::AssertionResult apart(const Bounds& a, const Bounds& b, int depth, float margin) {
    const float gapX = std::max(b.min.x - a.max.x, a.min.x - b.max.x);
    const float gapD = std::max(b.min[depth] - a.max[depth], a.min[depth] - b.max[depth]);
    if (std::max(gapX, gapD) >= 0.999f * margin) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "gaps " << gapX << " and " << gapD << ", margin " << margin;
}

Bounds moved(const Bounds& b, const glm::vec3& by) {
    Bounds out;
    out.add(b.min + by);
    out.add(b.max + by);
    return out;
}

float marginOf(const std::vector<Bounds>& boxes, int depth) {
    float side = 0.0f;
    for (const Bounds& b : boxes) {
        side = std::max({side, b.size().x, b.size()[depth]});
    }
    return side > 0.0f ? kLayoutMargin * side : 1.0f;
}

}  // namespace

TEST(SceneLayouts, RowAndGridNeverOverlapOverRandomBoxes) {
    std::mt19937 rng(37);
    std::uniform_real_distribution<float> centre(-100.0f, 100.0f);
    std::uniform_real_distribution<float> side(0.0f, 60.0f);
    for (int trial = 0; trial < 400; ++trial) {
        const int up = trial % 2 == 0 ? 1 : 2;
        const int depth = up == 1 ? 2 : 1;
        std::vector<Bounds> boxes(1 + static_cast<std::size_t>(trial % 13));
        for (Bounds& b : boxes) {
            const glm::vec3 c(centre(rng), centre(rng), centre(rng));
            const glm::vec3 half = trial % 7 == 0 ? glm::vec3(0.0f)  // points, sometimes
                                                  : glm::vec3(side(rng), side(rng), side(rng));
            b.add(c - half);
            b.add(c + half);
        }
        const float margin = marginOf(boxes, depth);
        for (SceneLayout layout : {SceneLayout::kRow, SceneLayout::kGrid}) {
            const std::vector<glm::vec3> p = layoutPlacements(boxes, layout, up);
            ASSERT_EQ(p.size(), boxes.size());
            EXPECT_EQ(p[0], glm::vec3(0.0f));
            std::vector<float> lefts;
            for (std::size_t i = 0; i < boxes.size(); ++i) {
                EXPECT_EQ(p[i][up], 0.0f);
                const Bounds a = moved(boxes[i], p[i]);
                lefts.push_back(a.min.x);
                for (std::size_t k = 0; k < i; ++k) {
                    EXPECT_TRUE(apart(a, moved(boxes[k], p[k]), depth, margin))
                        << "trial " << trial << " boxes " << k << " and " << i;
                }
            }
            if (layout == SceneLayout::kRow) {
                EXPECT_TRUE(std::is_sorted(lefts.begin(), lefts.end()));  // Argument order.
            } else {
                std::sort(lefts.begin(), lefts.end());
                const auto columns = static_cast<std::size_t>(
                    std::ceil(std::sqrt(static_cast<double>(boxes.size())) - 1e-9));
                EXPECT_EQ(static_cast<std::size_t>(std::unique(lefts.begin(), lefts.end(),
                                                               [](float x, float y) {
                                                                   return std::abs(x - y) < 1e-3f;
                                                               }) -
                                                   lefts.begin()),
                          columns);
            }
        }
        EXPECT_EQ(layoutPlacements(boxes, SceneLayout::kOverlay, up),
                  std::vector<glm::vec3>(boxes.size(), glm::vec3(0.0f)));
    }
}

namespace {

// A random figure: `joints` joints under a root with position channels,
// offsets up to 40 units times `unit`, a few frames of random turns.
std::string randomFigure(std::mt19937& rng, int joints, double unit) {
    std::uniform_real_distribution<double> offset(-40.0, 40.0);
    std::uniform_real_distribution<double> angle(-60.0, 60.0);
    std::uniform_real_distribution<double> move(-30.0, 30.0);
    std::ostringstream s;
    s << "HIERARCHY\nROOT J0\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
         "Zrotation Xrotation Yrotation\n";
    for (int j = 1; j < joints; ++j) {
        s << " JOINT J" << j << "\n {\n  OFFSET " << offset(rng) * unit << " " << offset(rng) * unit
          << " " << offset(rng) * unit << "\n  CHANNELS 3 Zrotation Xrotation Yrotation\n }\n";
    }
    const int frames = 4;
    s << "}\nMOTION\nFrames: " << frames << "\nFrame Time: 0.1\n";
    for (int f = 0; f < frames; ++f) {
        s << move(rng) * unit << " " << move(rng) * unit << " " << move(rng) * unit;
        for (int c = 0; c < 3 * joints; ++c) {
            s << " " << angle(rng);
        }
        s << "\n";
    }
    return s.str();
}

}  // namespace

// Random figures in random units, laid out: on every frame, no joint of one
// lies within another's box on the ground.
TEST(SceneLayouts, RandomFiguresNeverOverlapOnAnyFrame) {
    std::mt19937 rng(2037);
    std::uniform_int_distribution<int> joints(2, 9);
    for (int trial = 0; trial < 40; ++trial) {
        Scene scene;
        const int n = 2 + trial % 6;
        for (int i = 0; i < n; ++i) {
            const double unit = i % 3 == 0 ? 1.0 : (i % 3 == 1 ? 2.54 : 0.01);
            scene.add(load(randomFigure(rng, joints(rng), unit)), "f.bvh");
        }
        const int up = 1 + trial % 2;
        scene.arrange(trial % 4 < 2 ? SceneLayout::kRow : SceneLayout::kGrid, up);
        for (int f = 0; f < 4; ++f) {
            scene.setTime(0.1 * f);
            std::vector<Bounds> boxes;
            for (std::size_t i = 0; i < scene.size(); ++i) {
                boxes.push_back(scene.currentBox(i));
                EXPECT_EQ(scene[i].placement[up], 0.0f);
            }
            for (std::size_t i = 0; i < boxes.size(); ++i) {
                for (std::size_t k = 0; k < i; ++k) {
                    EXPECT_TRUE(apart(boxes[i], boxes[k], up == 1 ? 2 : 1, 0.0f))
                        << "trial " << trial << " frame " << f << " figures " << k << ", " << i;
                }
            }
        }
    }
}

// Real figures in centimetres, inches, metres and CMU's units, one standing
// at rest, some in a T-pose, one lying along x: scaled, their first frames
// stand at about the same size (25.5 +- 1.1 in CMU's units; the generated
// Bandai-Namco stand-in is 19.8, bowing already in its first frame).
TEST(SceneScale, RealFiguresInOtherUnitsStandAtAComparableSize) {
    Scene scene;
    for (const char* name : {"cmu_01_01_zyx.bvh", "walk01_zxy.bvh", "mocapbank_crlf_zxy.bvh",
                             "mixamo_colon_names_zyx.bvh", "pfnn_rest_crlf_zyx.bvh",
                             "pymo_walk_xyz_rootoffset.bvh", skeltest::kGeneratedBow}) {
        SkeletalModel m;
        skeltest::loadFile(m, skeltest::bvhPath(name));
        scene.add(std::move(m), name);
    }
    float lo = 1e30f, hi = 0.0f;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        const glm::vec3 size = scene.firstFrameBox(i).size();
        const float side = std::max({size.x, size.y, size.z});
        lo = std::min(lo, side);
        hi = std::max(hi, side);
    }
    EXPECT_LT(hi / lo, 1.4f);
}

// The free functions the window uses for models it owns elsewhere are the
// scene's own rule: positions scaled and placed, rotations and thickness
// kept, and the same scale Scene::add gives.
TEST(SceneScale, SceneMatricesAndScaleOfAModelOwnedElsewhere) {
    SkeletalModel first = load(walker(3, 0.1, 2.0, 10.0));
    SkeletalModel inches = load(walker(3, 0.1, 2.0, 10.0, 2.54));
    first.setFrame(2);
    EXPECT_FLOAT_EQ(sceneScale(first, first), 1.0f);
    EXPECT_NEAR(sceneScale(first, inches), 1.0f / 2.54f, 1e-6f);
    std::vector<glm::mat4> joints, bones;
    sceneMatrices(first, 1.0f, glm::vec3(0.0f), joints, bones);
    EXPECT_EQ(joints, first.jointMatList);
    EXPECT_EQ(bones, first.boneMatList);
    const float s = 0.5f;
    const glm::vec3 at(3.0f, 0.0f, -2.0f);
    sceneMatrices(first, s, at, joints, bones);
    ASSERT_EQ(joints.size(), first.jointMatList.size());
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const glm::mat4& m = first.jointMatList[j];
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(joints[j][c], m[c]) << "joint " << j << "'s rotation stays";
        }
        const glm::vec3 p = glm::vec3(m[3]) * s + at;
        EXPECT_NEAR(glm::length(glm::vec3(joints[j][3]) - p), 0.0f, 1e-5f);
    }
    for (std::size_t b = 0; b < bones.size(); ++b) {
        const glm::mat4& m = first.boneMatList[b];
        EXPECT_EQ(bones[b][0], m[0]) << "bone " << b << "'s thickness stays";
        EXPECT_EQ(bones[b][1], m[1]);
        EXPECT_EQ(bones[b][2], m[2] * s) << "its length scales";
    }
    // Scene::add gives a character exactly these.
    Scene scene;
    scene.add(load(walker(3, 0.1, 2.0, 10.0)), "a.bvh");
    scene.add(load(walker(3, 0.1, 2.0, 10.0, 2.54)), "b.bvh");
    EXPECT_EQ(scene[1].scale, sceneScale(scene[0].model, scene[1].model));
    sceneMatrices(scene[1].model, scene[1].scale, scene[1].placement, joints, bones);
    EXPECT_EQ(joints, scene[1].joints);
    EXPECT_EQ(bones, scene[1].bones);
}

TEST(SceneScale, ReplacingAModelKeepsTheCharacterAndRescales) {
    Scene scene;
    scene.add(load(walker(3, 0.1, 2.0, 10.0)), "a.bvh");
    scene.add(load(walker(3, 0.1, 2.0, 10.0)), "b.bvh");
    scene[1].placement = glm::vec3(4.0f, 0.0f, 0.0f);
    scene[1].timeOffset = 0.5;
    scene[1].colour = glm::vec3(0.1f, 0.2f, 0.3f);
    EXPECT_FLOAT_EQ(scene[1].scale, 1.0f);
    scene.replace(1, load(walker(5, 0.1, 2.0, 10.0, 2.54), "c.bvh"));
    EXPECT_EQ(scene[1].name, "b");
    EXPECT_EQ(scene[1].colour, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(scene[1].placement, glm::vec3(4.0f, 0.0f, 0.0f));
    EXPECT_EQ(scene[1].timeOffset, 0.5);
    EXPECT_NEAR(scene[1].scale, 1.0f / 2.54f, 1e-6f);
    EXPECT_DOUBLE_EQ(scene.duration(), 0.5 + 0.4);
    // Its box is the new clip's, scaled and placed.
    const Bounds box = scene.clipBox(1);
    EXPECT_NEAR(box.max.x, 4.0f + (8.0f + 2.54f) / 2.54f, 1e-4f);
}
