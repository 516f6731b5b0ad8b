// Clip operations (ClipOps.h): trim, reverse and resample by hand on small
// clips, their round trips on the real files, and resampling against the
// viewer's own sampling (SkeletalModel::setTime).
#include "skeleton/model/ClipOps.h"

#include <gtest/gtest.h>

#include <random>

#include "ChannelLists.h"
#include "TestUtil.h"
#include "core/model/RandomClip.h"

using skel::Channel;
using skel::ClipLayout;

namespace {

// Frames f = 0..frames-1 of `channels` values each, value f * 10 + channel.
skel::Clip counting(int frames, int channels) {
    skel::Clip clip;
    clip.frameCount = frames;
    clip.channelCount = channels;
    for (int f = 0; f < frames; ++f) {
        for (int c = 0; c < channels; ++c) {
            clip.values.push_back(static_cast<float>(f * 10 + c));
        }
    }
    return clip;
}

}  // namespace

TEST(ClipOps, TrimKeepsTheRangeBothEndsIncluded) {
    skel::Clip clip = counting(5, 2);
    ASSERT_EQ(skel::trimClip(clip, 1, 3), "");
    EXPECT_EQ(clip.frameCount, 3);
    EXPECT_EQ(clip.values, (std::vector<float>{10, 11, 20, 21, 30, 31}));
    ASSERT_EQ(skel::trimClip(clip, 2, 2), "");
    EXPECT_EQ(clip.values, (std::vector<float>{30, 31}));
}

TEST(ClipOps, BadTrimsNameTheRangeAndChangeNothing) {
    skel::Clip clip = counting(5, 2);
    const skel::Clip before = clip;
    EXPECT_EQ(skel::trimClip(clip, 3, 1),
              "range 3:1 is reversed: the first frame must not be after the last");
    EXPECT_EQ(skel::trimClip(clip, -2, 1), "range -2:1 starts before frame 0");
    EXPECT_EQ(skel::trimClip(clip, 0, 5), "range 0:5 is past the clip's last frame, 4");
    EXPECT_EQ(clip.values, before.values);
    EXPECT_EQ(clip.frameCount, 5);
}

TEST(ClipOps, ReverseByHandAndTwiceIsTheOriginal) {
    skel::Clip clip = counting(3, 2);
    skel::reverseClip(clip);
    EXPECT_EQ(clip.values, (std::vector<float>{20, 21, 10, 11, 0, 1}));
    for (const std::string& name : skeltest::realClips()) {
        SkeletalModel model;
        skeltest::loadFile(model, skeltest::bvhPath(name));
        skel::Clip c = model.clip();
        skel::reverseClip(c);
        EXPECT_EQ(std::vector<float>(c.frame(0), c.frame(0) + c.channelCount),
                  std::vector<float>(model.clip().frame(c.frameCount - 1),
                                     model.clip().frame(c.frameCount - 1) + c.channelCount));
        skel::reverseClip(c);
        EXPECT_EQ(c.values, model.clip().values) << name;
    }
}

TEST(ClipOps, ResampleByHand) {
    // Xposition and Zrotation, 3 frames at 1 fps: x 0, 10, 20; z 0, 90, 180.
    const ClipLayout layout{skeltest::channelList({Channel::kXposition, Channel::kZrotation})};
    skel::Clip clip;
    clip.frameTime = 1.0;
    clip.frameCount = 3;
    clip.channelCount = 2;
    clip.values = {0, 0, 10, 90, 20, 180};
    skel::Clip twice = clip;
    ASSERT_EQ(skel::resampleClip(layout, 2.0, twice), "");
    ASSERT_EQ(twice.frameCount, 5);
    EXPECT_EQ(twice.frameTime, 0.5);
    const float x[] = {0, 5, 10, 15, 20}, z[] = {0, 45, 90, 135, 180};
    for (int f = 0; f < 5; ++f) {
        EXPECT_NEAR(twice.frame(f)[0], x[f], 1e-5) << f;
        EXPECT_NEAR(twice.frame(f)[1], z[f], 1e-3) << f;
    }
    // 0.8 fps: moments 0, 1.25 s (x 12.5); the next, 2.5 s, is past the end.
    skel::Clip slow = clip;
    ASSERT_EQ(skel::resampleClip(layout, 0.8, slow), "");
    ASSERT_EQ(slow.frameCount, 2);
    EXPECT_NEAR(slow.frame(1)[0], 12.5f, 1e-5);
    EXPECT_NEAR(slow.frame(1)[1], 112.5f, 1e-3);
}

TEST(ClipOps, BadRatesAreNamedAndChangeNothing) {
    const ClipLayout layout{skeltest::channelList({Channel::kZrotation})};
    skel::Clip clip = counting(4, 1);
    const skel::Clip before = clip;
    EXPECT_EQ(skel::resampleClip(layout, 0.0, clip), "rate 0 is not above 0 frames a second");
    EXPECT_EQ(skel::resampleClip(layout, -2.5, clip), "rate -2.5 is not above 0 frames a second");
    EXPECT_NE(skel::resampleClip(layout, std::nan(""), clip), "");
    EXPECT_NE(skel::resampleClip(layout, 1e12, clip), "");  // Past kMaxFrames.
    EXPECT_EQ(clip.values, before.values);
    EXPECT_EQ(clip.frameTime, before.frameTime);
}

TEST(ClipOps, ResamplingToTheSameRateIsTheOriginal) {
    for (const std::string& name : skeltest::realClips()) {
        SkeletalModel model;
        skeltest::loadFile(model, skeltest::bvhPath(name));
        skel::Clip c = model.clip();
        ASSERT_EQ(skel::resampleClip(skel::clipLayout(model), 1.0 / c.frameTime, c), "");
        EXPECT_EQ(c.frameCount, model.clip().frameCount) << name;
        EXPECT_EQ(c.values, model.clip().values) << name;
    }
}

TEST(ClipOps, ResamplingSamplesAsTheViewerDoes) {
    std::mt19937 rng(8);
    for (const char* name :
         {"cmu_01_01_zyx.bvh", "mocapbank_crlf_zxy.bvh", "sinusoidal_tiny_xyz.bvh"}) {
        SkeletalModel model;
        skeltest::loadFile(model, skeltest::bvhPath(name));
        const ClipLayout layout = skel::clipLayout(model);
        const double fps = 7.0 + static_cast<double>(rng() % 50);
        skel::Clip c = model.clip();
        ASSERT_EQ(skel::resampleClip(layout, fps, c), "");
        EXPECT_NEAR(c.duration(), model.clip().duration(), 1.0 / fps) << name;
        for (int k = 0; k < c.frameCount; k += 1 + c.frameCount / 40) {
            model.setTime(k / fps);
            for (std::size_t j = 0; j < model.jointCount(); ++j) {
                const Joint& joint = model.joint(j);
                // Rotation matrices entry by entry (angles from acos are too
                // coarse near 0 for float rotations).
                const glm::mat3 viewer(joint.transform);
                const glm::mat3 ours = glm::mat3_cast(
                    glm::quat(skeltest::rowRotation(layout, c.frame(k), static_cast<int>(j))));
                for (int a = 0; a < 9; ++a) {
                    ASSERT_NEAR(viewer[a / 3][a % 3], ours[a / 3][a % 3], 2e-5)
                        << name << " frame " << k << " joint " << j;
                }
                for (const Channel ch : joint.channels) {
                    if (!skel::isRotation(ch)) {
                        glm::vec3 t = joint.offset, deg(0.0f);
                        skel::readChannelValues(joint.channels, c.frame(k) + joint.firstChannel, t,
                                                deg);
                        ASSERT_NEAR(t[skel::channelAxis(ch)],
                                    joint.transform[3][skel::channelAxis(ch)], 1e-3);
                    }
                }
            }
        }
    }
}

TEST(ClipOps, ReplaceClipTakesAnEditedClipAndRefusesABadOne) {
    SkeletalModel model;
    skeltest::loadFile(model, skeltest::bvhPath("walk01_zxy.bvh"));
    skel::Clip c = model.clip();
    ASSERT_EQ(skel::trimClip(c, 3, 9), "");
    skel::reverseClip(c);
    skel::Diagnostic d;
    ASSERT_TRUE(model.replaceClip(c, &d)) << d.str();
    EXPECT_EQ(model.clip().values, c.values);
    skel::Clip bad = c;
    bad.values[5] = std::nanf("");
    EXPECT_FALSE(model.replaceClip(bad, &d));
    bad = c;
    bad.channelCount += 1;
    EXPECT_FALSE(model.replaceClip(bad, &d));
    bad = c;
    bad.frameTime = 0.0;
    EXPECT_FALSE(model.replaceClip(bad, &d));
    skel::Clip none;
    none.channelCount = c.channelCount;
    EXPECT_FALSE(model.replaceClip(none, &d));
    EXPECT_EQ(model.clip().values, c.values);  // Every refusal changed nothing.
    SkeletalModel figure;
    skeltest::loadFile(figure, skeltest::dataPath("human.skel"));
    EXPECT_FALSE(figure.replaceClip(c, &d));
}
