// Keys (Keys.h): the key set, the motion between keys by hand and as a
// property, keys as a layer over a real clip, and a .skel figure animated
// from scratch and saved as BVH.
#include "skeleton/posing/Keys.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "TestUtil.h"
#include "core/model/ChannelLists.h"
#include "core/model/RandomClip.h"
#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/Export.h"

using skel::Channel;
using skel::ClipLayout;
using skel::KeySet;
using skeltest::angleBetween;
using skeltest::rowRotation;
using skeltest::threeRotations;

namespace {

// A pose's row in the layout BVH export gives the model (its one frame).
std::vector<float> exportedRow(const SkeletalModel& model, skel::SkelData& data) {
    skel::Clip clip;
    skel::exportRecords(model, skel::ExportMotion::kCurrentPose, data, clip);
    return clip.values;
}

}  // namespace

TEST(KeySet, SetMoveRemoveKeepOneKeyAFrameInOrder) {
    KeySet keys;
    keys.set(10, {1});
    keys.set(2, {2});
    keys.set(6, {3});
    keys.set(6, {4});  // Replaces.
    ASSERT_EQ(keys.keys().size(), 3u);
    EXPECT_EQ(keys.keys()[0].frame, 2);
    EXPECT_EQ(keys.keys()[1].values, std::vector<float>{4});
    EXPECT_TRUE(keys.move(6, 12));
    EXPECT_EQ(keys.keys().back().frame, 12);
    EXPECT_EQ(keys.at(6), nullptr);
    EXPECT_TRUE(keys.move(12, 2));  // Onto another key: replaces it.
    ASSERT_EQ(keys.keys().size(), 2u);
    EXPECT_EQ(keys.at(2)->values, std::vector<float>{4});
    EXPECT_FALSE(keys.move(5, 1));
    EXPECT_TRUE(keys.remove(10));
    EXPECT_FALSE(keys.remove(10));
    EXPECT_EQ(keys.keys().size(), 1u);
}

TEST(Keys, SlerpAndLinearPositionsByHand) {
    const ClipLayout layout{skeltest::channelList({Channel::kXposition, Channel::kZrotation})};
    KeySet keys;
    keys.set(0, {0.0f, 0.0f});
    keys.set(10, {8.0f, 90.0f});
    keys.set(14, {0.0f, 90.0f});
    skel::Clip clip;
    ASSERT_EQ(skel::animateFromKeys(layout, {0.0f, 0.0f}, keys, 0.5, clip), "");
    ASSERT_EQ(clip.frameCount, 15);
    EXPECT_EQ(clip.frameTime, 0.5);
    EXPECT_NEAR(clip.frame(5)[0], 4.0f, 1e-5);
    EXPECT_NEAR(clip.frame(5)[1], 45.0f, 1e-4);  // Slerp about one axis: linear in the angle.
    EXPECT_NEAR(clip.frame(2)[1], 18.0f, 1e-4);
    EXPECT_NEAR(clip.frame(12)[0], 4.0f, 1e-5);
    EXPECT_NEAR(clip.frame(12)[1], 90.0f, 1e-4);
    EXPECT_EQ(clip.frame(10)[1], 90.0f);  // A key frame is its key exactly.
}

TEST(Keys, BadKeysAreRefusedAndChangeNothing) {
    const ClipLayout layout{skeltest::channelList({Channel::kZrotation})};
    skel::Clip clip;
    clip.frameCount = 3;
    clip.channelCount = 1;
    clip.values = {1, 2, 3};
    KeySet keys;
    keys.set(1, {5});
    keys.set(3, {5});
    EXPECT_EQ(skel::applyKeys(layout, keys, clip),
              "a key at frame 3 is outside the clip (3 frames)");
    keys.remove(3);
    keys.set(0, {5, 6});
    EXPECT_NE(skel::applyKeys(layout, keys, clip), "");
    EXPECT_EQ(clip.values, (std::vector<float>{1, 2, 3}));
    skel::Clip out;
    EXPECT_NE(skel::animateFromKeys(layout, {0}, KeySet{}, 0.1, out), "");
    EXPECT_TRUE(out.empty());
}

TEST(Keys, BetweenKeysRotationsAreTheSlerpOfTheKeyedOnes) {
    std::mt19937 rng(3);
    for (int trial = 0; trial < 30; ++trial) {
        const ClipLayout layout = skeltest::randomLayout(rng, 1 + static_cast<int>(rng() % 8));
        const skel::Clip poses = skeltest::randomClip(rng, layout, 4);
        const std::vector<float> rest(poses.channelCount, 0.0f);
        KeySet keys;
        int frame = static_cast<int>(rng() % 3);
        for (int k = 0; k < 4; ++k, frame += 1 + static_cast<int>(rng() % 9)) {
            keys.set(frame,
                     std::vector<float>(poses.frame(k), poses.frame(k) + poses.channelCount));
        }
        skel::Clip clip;
        ASSERT_EQ(skel::animateFromKeys(layout, rest, keys, 1.0 / 30, clip), "");
        const auto& list = keys.keys();
        for (std::size_t k = 0; k + 1 < list.size(); ++k) {
            const int a = list[k].frame, b = list[k + 1].frame;
            ASSERT_EQ(std::memcmp(clip.frame(a), list[k].values.data(),
                                  sizeof(float) * list[k].values.size()),
                      0);
            for (int f = a + 1; f < b; ++f) {
                const double t = double(f - a) / (b - a);
                for (std::size_t j = 0; j < layout.size(); ++j) {
                    if (!threeRotations(layout[j])) {
                        continue;
                    }
                    const glm::dquat qa = rowRotation(layout, list[k].values.data(), int(j));
                    const glm::dquat qb = rowRotation(layout, list[k + 1].values.data(), int(j));
                    ASSERT_LT(angleBetween(rowRotation(layout, clip.frame(f), int(j)),
                                           glm::slerp(qa, qb, t)),
                              0.02)
                        << "frame " << f << " joint " << j;
                }
            }
        }
        for (int f = 0; f < list.front().frame; ++f) {  // Held before the first key.
            for (std::size_t j = 0; j < layout.size(); ++j) {
                if (threeRotations(layout[j])) {
                    ASSERT_LT(angleBetween(rowRotation(layout, clip.frame(f), int(j)),
                                           rowRotation(layout, list[0].values.data(), int(j))),
                              0.02);
                }
            }
        }
    }
}

TEST(Keys, OneKeyOverARealClipIsAConstantOffset) {
    SkeletalModel model;
    skeltest::loadFile(model, skeltest::bvhPath("cmu_01_01_zyx.bvh"));
    const ClipLayout layout = skel::clipLayout(model);
    skel::Clip clip = model.clip();
    const int at = 300;
    std::vector<float> edited(clip.frame(at), clip.frame(at) + clip.channelCount);
    const int elbow = model.findJoint("LeftForeArm");
    ASSERT_GE(elbow, 0);
    edited[model.joint(elbow).firstChannel] += 40.0f;
    KeySet keys;
    keys.set(at, edited);
    ASSERT_EQ(skel::applyKeys(layout, keys, clip), "");
    const skel::PoseOffset d = skel::poseOffset(layout, model.clip().frame(at), edited.data());
    for (int f = 0; f < clip.frameCount; f += 37) {
        const glm::dquat want =
            rowRotation(layout, model.clip().frame(f), elbow) * d.rotation[elbow];
        ASSERT_LT(angleBetween(rowRotation(layout, clip.frame(f), elbow), want), 0.02) << f;
        const int hip = model.findJoint("RightUpLeg");
        ASSERT_LT(angleBetween(rowRotation(layout, clip.frame(f), hip),
                               rowRotation(layout, model.clip().frame(f), hip)),
                  0.02);
    }
}

TEST(Keys, ASkelFigureAnimatedFromScratchSavesAsBvhAndPlaysInterpolated) {
    SkeletalModel figure;
    skeltest::loadFile(figure, skeltest::dataPath("human.skel"));
    skel::SkelData data;
    const std::vector<float> rest = exportedRow(figure, data);
    skel::Pose a = figure.pose(), b = figure.pose();
    a.angles[2] = glm::vec3(-60.0f, 0.0f, 10.0f);
    b.angles[2] = glm::vec3(30.0f, 20.0f, -40.0f);
    b.angles[5] = glm::vec3(0.0f, 0.0f, 80.0f);
    KeySet keys;
    ASSERT_TRUE(figure.applyPose(a));
    keys.set(0, exportedRow(figure, data));
    ASSERT_TRUE(figure.applyPose(b));
    keys.set(20, exportedRow(figure, data));
    skel::Clip clip;
    ASSERT_EQ(skel::animateFromKeys(data.channels, rest, keys, 1.0 / 24, clip), "");

    SkeletalModel played;
    skel::Diagnostic d;
    ASSERT_TRUE(played.loadSkeletonFromText(skel::formatBvh(data, clip), "keys.bvh", &d))
        << d.str();
    ASSERT_EQ(played.clip().frameCount, 21);
    ASSERT_TRUE(played.setFrame(5));
    // Exported joints are in depth-first order; find each by name.
    for (const int j : {2, 5}) {
        const int p = played.findJoint(figure.jointName(j));
        const glm::dquat qa(glm::dmat3(skel::rotationDegrees(skel::skelChannels(), a.angles[j])));
        const glm::dquat qb(glm::dmat3(skel::rotationDegrees(skel::skelChannels(), b.angles[j])));
        const glm::dquat now(glm::dmat3(glm::mat3(played.joint(p).transform)));
        EXPECT_LT(angleBetween(now, glm::slerp(qa, qb, 0.25)), 0.02) << figure.jointName(j);
    }
}
