// Edits over a range (Layer.h): the weight curve, and its three promises on
// real and random clips: frames outside are bit-identical, frames inside get
// the whole offset, the ease frames a monotone, continuous part of it.
#include "skeleton/posing/Layer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "TestUtil.h"
#include "core/model/ChannelLists.h"
#include "core/model/RandomClip.h"

using skel::Channel;
using skel::ClipLayout;
using skel::EditRange;
using skeltest::angleBetween;
using skeltest::rowRotation;
using skeltest::threeRotations;

namespace {

// A row of the clip's frame `frame` with every rotation channel turned by up
// to 60 degrees and every position moved by up to 5.
std::vector<float> perturbed(std::mt19937& rng, const ClipLayout& layout, const skel::Clip& clip,
                             int frame) {
    std::uniform_real_distribution<float> turn(-60.0f, 60.0f), move(-5.0f, 5.0f);
    std::vector<float> row(clip.frame(frame), clip.frame(frame) + clip.channelCount);
    std::size_t k = 0;
    for (const skel::ChannelList& c : layout) {
        for (const Channel ch : c) {
            row[k++] += skel::isRotation(ch) ? turn(rng) : move(rng);
        }
    }
    return row;
}

EditRange randomRange(std::mt19937& rng, int frameCount) {
    EditRange r;
    r.first = static_cast<int>(rng() % frameCount);
    r.last = r.first + static_cast<int>(rng() % std::max(1, std::min(20, frameCount - r.first)));
    r.easeIn = static_cast<int>(rng() % 12);
    r.easeOut = static_cast<int>(rng() % 12);
    return r;
}

bool sameRow(const skel::Clip& a, const skel::Clip& b, int f) {
    return std::memcmp(a.frame(f), b.frame(f), sizeof(float) * a.channelCount) == 0;
}

// Checks the three promises of one edit of `before` at `frame` over `range`.
void checkEdit(const ClipLayout& layout, const skel::Clip& before, int frame,
               const std::vector<float>& edited, const EditRange& range) {
    skel::Clip after = before;
    ASSERT_EQ(skel::applyRangeEdit(layout, frame, edited, range, after), "");
    const skel::PoseOffset d = skel::poseOffset(layout, before.frame(frame), edited.data());
    EXPECT_EQ(std::memcmp(after.frame(frame), edited.data(), sizeof(float) * edited.size()), 0);
    for (int f = 0; f < before.frameCount; ++f) {
        const double w = skel::editWeight(range, f);
        if (w == 0.0) {
            ASSERT_TRUE(sameRow(before, after, f)) << "frame " << f << " is outside the range";
            continue;
        }
        for (std::size_t j = 0; j < layout.size(); ++j) {
            if (!threeRotations(layout[j])) {
                continue;  // One or two rotation channels: a projection.
            }
            const glm::dquat base = rowRotation(layout, before.frame(f), static_cast<int>(j));
            const glm::dquat now = rowRotation(layout, after.frame(f), static_cast<int>(j));
            const glm::dquat want = base * skel::scaledOffset(d, w).rotation[j];
            ASSERT_LT(angleBetween(now, want), 0.02) << "frame " << f << " joint " << j;
            // The part of the offset applied is w times the whole.
            const double whole = angleBetween(glm::dquat(1, 0, 0, 0), d.rotation[j]);
            ASSERT_NEAR(angleBetween(base, now), w * whole, 0.03) << "frame " << f;
        }
    }
}

}  // namespace

TEST(EditWeight, IsTheSmoothstepOfTheDocumentedFormula) {
    const EditRange r{3, 5, 2, 2};
    const double s13 = 7.0 / 27.0, s23 = 20.0 / 27.0;  // s(1/3), s(2/3) by hand
    const double want[] = {0, s13, s23, 1, 1, 1, s23, s13, 0, 0};
    for (int f = 0; f < 10; ++f) {
        EXPECT_NEAR(skel::editWeight(r, f), want[f], 1e-15) << f;
    }
    EXPECT_EQ(skel::smoothstep(0.0), 0.0);
    EXPECT_EQ(skel::smoothstep(1.0), 1.0);
    EXPECT_EQ(skel::smoothstep(0.5), 0.5);
    EXPECT_EQ(skel::smoothstep(-2.0), 0.0);
    EXPECT_EQ(skel::editWeight(EditRange{4, 4, 0, 0}, 4), 1.0);
    EXPECT_EQ(skel::editWeight(EditRange{4, 4, 0, 0}, 3), 0.0);
    EXPECT_EQ(skel::editWeight(EditRange{4, 4, 0, 0}, 5), 0.0);
}

TEST(EditWeight, IsOneInsideZeroOutsideAndEasesMonotoneAndContinuous) {
    std::mt19937 rng(41);
    for (int trial = 0; trial < 500; ++trial) {
        const EditRange r = randomRange(rng, 200);
        for (int f = r.first; f <= r.last; ++f) {
            ASSERT_EQ(skel::editWeight(r, f), 1.0);
        }
        EXPECT_EQ(skel::editWeight(r, r.first - r.easeIn - 1), 0.0);
        EXPECT_EQ(skel::editWeight(r, r.last + r.easeOut + 1), 0.0);
        EXPECT_EQ(skel::editWeight(r, r.first - r.easeIn - 50), 0.0);
        const double maxIn = 1.5 / (r.easeIn + 1) + 1e-12, maxOut = 1.5 / (r.easeOut + 1) + 1e-12;
        for (int f = r.first - r.easeIn; f <= r.first; ++f) {
            const double w = skel::editWeight(r, f), prev = skel::editWeight(r, f - 1);
            ASSERT_GT(w, prev) << "ease in rises strictly at " << f;
            ASSERT_LE(w - prev, maxIn) << "and without a jump";
            ASSERT_GT(w, 0.0);
        }
        for (int f = r.last; f <= r.last + r.easeOut; ++f) {
            const double w = skel::editWeight(r, f), next = skel::editWeight(r, f + 1);
            ASSERT_GT(w, next) << "ease out falls strictly at " << f;
            ASSERT_LE(w - next, maxOut);
        }
    }
}

TEST(EditRange, BadRangesAreNamedAndChangeNothing) {
    EXPECT_EQ(skel::checkEditRange(EditRange{7, 3, 0, 0}, 10),
              "range 7:3 is reversed: the first frame must not be after the last");
    EXPECT_EQ(skel::checkEditRange(EditRange{-1, 3, 0, 0}, 10), "range -1:3 starts before frame 0");
    EXPECT_EQ(skel::checkEditRange(EditRange{0, 10, 0, 0}, 10),
              "range 0:10 is past the clip's last frame, 9");
    EXPECT_NE(skel::checkEditRange(EditRange{0, 3, -1, 0}, 10), "");
    EXPECT_EQ(skel::checkEditRange(EditRange{0, 9, 30, 30}, 10), "");

    const ClipLayout layout{skeltest::channelList({Channel::kZrotation})};
    skel::Clip clip;
    clip.frameCount = 4;
    clip.channelCount = 1;
    clip.values = {1, 2, 3, 4};
    const skel::Clip before = clip;
    EXPECT_NE(skel::applyRangeEdit(layout, 1, {9}, EditRange{3, 1, 0, 0}, clip), "");
    EXPECT_EQ(skel::applyRangeEdit(layout, 0, {9}, EditRange{1, 2, 0, 0}, clip),
              "frame 0 is outside the range 1:2");
    EXPECT_NE(skel::applyRangeEdit(layout, 1, {9, 9}, EditRange{1, 2, 0, 0}, clip), "");
    EXPECT_EQ(clip.values, before.values);
}

TEST(RangeEdit, OneAxisByHand) {
    // One joint, Zrotation and Xposition; nine frames at rest; at frame 4 the
    // joint is turned 90 degrees and moved 27 along x, over 3:5 eased by 2.
    const ClipLayout layout{skeltest::channelList({Channel::kXposition, Channel::kZrotation})};
    skel::Clip clip;
    clip.frameCount = 9;
    clip.channelCount = 2;
    clip.values.assign(18, 0.0f);
    ASSERT_EQ(skel::applyRangeEdit(layout, 4, {27.0f, 90.0f}, EditRange{3, 5, 2, 2}, clip), "");
    const float x[] = {0, 7, 20, 27, 27, 27, 20, 7, 0};  // 27 * s(k/3)
    for (int f = 0; f < 9; ++f) {
        EXPECT_NEAR(clip.frame(f)[0], x[f], 1e-4) << f;
        EXPECT_NEAR(clip.frame(f)[1], x[f] * 90.0f / 27.0f, 1e-3) << f;
    }
}

TEST(RangeEdit, WithoutARangeOnlyTheFrameChanges) {
    SkeletalModel model;
    skeltest::loadFile(model, skeltest::bvhPath("walk01_zxy.bvh"));
    const ClipLayout layout = skel::clipLayout(model);
    skel::Clip clip = model.clip();
    std::mt19937 rng(7);
    const int f = clip.frameCount / 2;
    const std::vector<float> edited = perturbed(rng, layout, clip, f);
    ASSERT_EQ(skel::applyRangeEdit(layout, f, edited, EditRange{f, f, 0, 0}, clip), "");
    for (int g = 0; g < clip.frameCount; ++g) {
        if (g != f) {
            ASSERT_TRUE(sameRow(clip, model.clip(), g)) << g;
        }
    }
    EXPECT_EQ(std::memcmp(clip.frame(f), edited.data(), sizeof(float) * edited.size()), 0);
}

TEST(RangeEdit, RealClipsKeepEveryPromise) {
    std::mt19937 rng(2026);
    for (const std::string& name : skeltest::realClips()) {
        SCOPED_TRACE(name);
        SkeletalModel model;
        skeltest::loadFile(model, skeltest::bvhPath(name));
        const ClipLayout layout = skel::clipLayout(model);
        for (int trial = 0; trial < 3; ++trial) {
            const EditRange r = randomRange(rng, model.clip().frameCount);
            const int f = r.first + static_cast<int>(rng() % (r.last - r.first + 1));
            checkEdit(layout, model.clip(), f, perturbed(rng, layout, model.clip(), f), r);
        }
    }
}

TEST(RangeEdit, RandomClipsKeepEveryPromise) {
    std::mt19937 rng(99);
    for (int trial = 0; trial < 40; ++trial) {
        const ClipLayout layout = skeltest::randomLayout(rng, 1 + static_cast<int>(rng() % 12));
        const skel::Clip clip = skeltest::randomClip(rng, layout, 2 + static_cast<int>(rng() % 60));
        const EditRange r = randomRange(rng, clip.frameCount);
        const int f = r.first + static_cast<int>(rng() % (r.last - r.first + 1));
        checkEdit(layout, clip, f, perturbed(rng, layout, clip, f), r);
    }
}

TEST(RangeEdit, OnAStillClipTheEaseTurnsMonotonically) {
    std::mt19937 rng(5);
    const ClipLayout layout = skeltest::randomLayout(rng, 6);
    skel::Clip one = skeltest::randomClip(rng, layout, 1);
    skel::Clip clip = one;
    clip.frameCount = 40;
    for (int f = 1; f < 40; ++f) {
        clip.values.insert(clip.values.end(), one.values.begin(), one.values.end());
    }
    const skel::Clip before = clip;
    const EditRange r{15, 20, 10, 12};
    ASSERT_EQ(skel::applyRangeEdit(layout, 17, perturbed(rng, layout, clip, 17), r, clip), "");
    for (std::size_t j = 0; j < layout.size(); ++j) {
        if (!threeRotations(layout[j])) {
            continue;
        }
        const glm::dquat base = rowRotation(layout, before.frame(0), static_cast<int>(j));
        double previous = 0.0;
        for (int f = 0; f <= r.first; ++f) {  // Rising into the range ...
            const double a = angleBetween(base, rowRotation(layout, clip.frame(f), int(j)));
            ASSERT_GE(a, previous - 1e-3) << "joint " << j << " frame " << f;
            previous = a;
        }
        for (int f = r.last; f < 40; ++f) {  // ... and falling out of it.
            const double a = angleBetween(base, rowRotation(layout, clip.frame(f), int(j)));
            ASSERT_LE(a, previous + 1e-3) << "joint " << j << " frame " << f;
            previous = a;
        }
    }
}
