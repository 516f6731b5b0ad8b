// Compare (issue 37): exact cases - a clip against itself, shifted by a
// constant, turned by a known angle, sampled at another rate - on a small
// figure worked out by hand and on the CMU clip, and the joint matching.
#include "skeleton/analysis/Compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <glm/trigonometric.hpp>
#include <sstream>

#include "TestUtil.h"
#include "skeleton/formats/Export.h"
#include "skeleton/model/SkeletalModel.h"

using namespace skel;

namespace {

struct Sample {
    double x = 0.0;            // The root's x.
    double rootDegrees = 0.0;  // About z.
    double chestDegrees = 0.0;
};

// Hips (position and z turn) with a Chest 3 up and a leg 5 down, in the
// xy plane; `names` renames the four joints (the two End Sites too).
std::string figure(int frames, double frameTime, const std::function<Sample(int)>& at,
                   const std::vector<std::string>& names = {"Hips", "Chest", "Leg"}) {
    std::ostringstream s;
    s.precision(17);
    s << "HIERARCHY\nROOT " << names[0] << "\n{\n OFFSET 0 0 0\n"
      << " CHANNELS 4 Xposition Yposition Zposition Zrotation\n"
      << " JOINT " << names[1] << "\n {\n  OFFSET 0 3 0\n  CHANNELS 1 Zrotation\n"
      << "  End Site\n  {\n   OFFSET 0 2 0\n  }\n }\n"
      << " JOINT " << names[2] << "\n {\n  OFFSET 1 0 0\n  CHANNELS 1 Zrotation\n"
      << "  End Site\n  {\n   OFFSET 0 -5 0\n  }\n }\n}\n"
      << "MOTION\nFrames: " << frames << "\nFrame Time: " << frameTime << "\n";
    for (int f = 0; f < frames; ++f) {
        const Sample p = at(f);
        s << p.x << " 0 0 " << p.rootDegrees << " " << p.chestDegrees << " 0\n";
    }
    return s.str();
}

SkeletalModel load(const std::string& text, const char* name) {
    SkeletalModel m;
    Diagnostic d;
    EXPECT_TRUE(m.loadSkeletonFromText(text, name, &d)) << d.str();
    return m;
}

Comparison compare(SkeletalModel& a, SkeletalModel& b, Align align) {
    JointMatch match;
    std::string error;
    EXPECT_TRUE(matchJoints(a, b, {}, match, &error)) << error;
    return compareClips(a, b, match, align);
}

SkeletalModel loadCmu() {
    SkeletalModel m;
    Diagnostic d;
    EXPECT_TRUE(m.loadSkeleton(skeltest::bvhPath("cmu_01_01_zyx.bvh").c_str(), &d)) << d.str();
    return m;
}

// The CMU clip with `shift` added to the root's position in every frame.
SkeletalModel shiftedCmu(const glm::vec3& shift) {
    const SkeletalModel cmu = loadCmu();
    SkelData data;
    Clip clip;
    exportRecords(cmu, ExportMotion::kAsLoaded, data, clip);
    const Joint& root = cmu.joint(static_cast<std::size_t>(cmu.rootIndex()));
    for (int f = 0; f < clip.frameCount; ++f) {
        int k = root.firstChannel;
        for (const Channel c : root.channels) {
            if (!isRotation(c)) {
                clip.frame(f)[k] += shift[channelAxis(c)];
            }
            ++k;
        }
    }
    SkeletalModel out;
    Diagnostic d;
    EXPECT_TRUE(out.loadSkeletonData(std::move(data), std::move(clip), "shifted.bvh", &d))
        << d.str();
    return out;
}

}  // namespace

TEST(Compare, AClipAgainstItselfIsZero) {
    SkeletalModel a = loadCmu();
    SkeletalModel b = loadCmu();
    for (const Align align : {Align::kNone, Align::kRoot, Align::kFirst}) {
        const Comparison c = compare(a, b, align);
        EXPECT_EQ(c.frames, a.clip().frameCount);
        EXPECT_EQ(c.mpjpe, 0.0);
        EXPECT_EQ(c.meanRotationDeg, 0.0);
        for (const JointDifference& j : c.joints) {
            EXPECT_EQ(j.maxDistance, 0.0);
            EXPECT_EQ(j.meanRotationDeg, 0.0);
        }
    }
}

TEST(Compare, ShiftedByDIsDWithoutAlignmentAndZeroWithIt) {
    const glm::vec3 d(3.0f, -4.0f, 12.0f);  // |d| = 13
    SkeletalModel a = loadCmu();
    SkeletalModel b = shiftedCmu(d);
    const Comparison none = compare(a, b, Align::kNone);
    EXPECT_NEAR(none.mpjpe, 13.0, 1e-3);
    for (const JointDifference& j : none.joints) {
        EXPECT_NEAR(j.meanDistance, 13.0, 1e-3) << a.jointName(j.joint);
        EXPECT_NEAR(j.maxDistance, 13.0, 1e-3);
        EXPECT_NEAR(j.meanRotationDeg, 0.0, 1e-9);
    }
    for (const Align align : {Align::kRoot, Align::kFirst}) {
        const Comparison aligned = compare(a, b, align);
        EXPECT_EQ(aligned.mpjpe, 0.0) << "float rounding is not a distance";
        EXPECT_EQ(aligned.joints[aligned.worst].maxDistance, 0.0);
    }
}

// B is A with the root turned 30 degrees more about z: every joint's world
// rotation differs by 30 degrees; after removing the root, a joint r from it
// moves 2 r sin(15 degrees).
TEST(Compare, TurnedByAKnownAngle) {
    const auto motion = [](double extra) {
        return [extra](int f) { return Sample{0.5 * f, 10.0 * f + extra, 0.0}; };
    };
    SkeletalModel a = load(figure(8, 0.125, motion(0.0)), "a.bvh");
    SkeletalModel b = load(figure(8, 0.125, motion(30.0)), "b.bvh");
    const Comparison c = compare(a, b, Align::kRoot);
    ASSERT_EQ(c.joints.size(), 5u);  // Hips, Chest, Chest_End, Leg, Leg_End
    const double chord = 2.0 * std::sin(glm::radians(15.0));
    const double expected[5] = {0.0, 3.0 * chord, 5.0 * chord, 1.0 * chord,
                                std::sqrt(26.0) * chord};
    for (std::size_t k = 0; k < 5; ++k) {
        EXPECT_NEAR(c.joints[k].meanDistance, expected[k], 1e-4) << k;
        EXPECT_NEAR(c.joints[k].maxDistance, expected[k], 1e-4) << k;
        EXPECT_NEAR(c.joints[k].meanRotationDeg, 30.0, 1e-3) << k;
    }
    EXPECT_EQ(c.worst, 4u);
    EXPECT_NEAR(c.mpjpe, (0.0 + 3 + 5 + 1 + std::sqrt(26.0)) * chord / 5, 1e-4);
}

// A at 10 fps; B the same motion (x = 10 t) at 20 and 25 fps: B's frames
// between A's are interpolated, and every distance is 0. At twice the
// speed (x = 20 t), the root is 10 t apart: frame f of A, f units.
TEST(Compare, DifferentRatesAreComparedAtAsFrameTimes) {
    SkeletalModel a = load(figure(11, 0.1, [](int f) { return Sample{1.0 * f, 0, 0}; }), "a.bvh");
    for (const double frameTime : {0.05, 0.04}) {
        const int frames = static_cast<int>(std::lround(1.0 / frameTime)) + 1;
        SkeletalModel b = load(figure(frames, frameTime,
                                      [frameTime](int f) {
                                          return Sample{10.0 * frameTime * f, 0, 0};
                                      }),
                               "b.bvh");
        const Comparison same = compare(a, b, Align::kNone);
        EXPECT_EQ(same.frames, 11);
        EXPECT_NEAR(same.mpjpe, 0.0, 1e-5) << frameTime;
    }
    SkeletalModel fast = load(figure(21, 0.05,
                                     [](int f) {
                                         return Sample{1.0 * f, 0, 0};
                                     }),
                              "fast.bvh");
    const Comparison c = compare(a, fast, Align::kNone);
    EXPECT_EQ(c.frames, 11);
    EXPECT_NEAR(c.mpjpe, 5.0, 1e-4);  // The mean of 0, 1, ..., 10.
    EXPECT_NEAR(c.joints[0].maxDistance, 10.0, 1e-4);
    EXPECT_EQ(c.joints[0].maxFrame, 10);
    // A shorter B: only A's frames within it, 0 .. 0.5 s.
    SkeletalModel shorter = load(figure(6, 0.1,
                                        [](int f) {
                                            return Sample{1.0 * f, 0, 0};
                                        }),
                                 "short.bvh");
    EXPECT_EQ(compare(a, shorter, Align::kNone).frames, 6);
}

TEST(CompareMatch, ByNameByOrderOrNotAtAll) {
    const auto still = [](int) { return Sample{}; };
    const SkeletalModel a = load(figure(2, 0.1, still), "a.bvh");
    const SkeletalModel renamed =
        load(figure(2, 0.1, still, {"pelvis", "torso", "thigh"}), "r.bvh");
    const SkeletalModel swapped = load(figure(2, 0.1, still, {"Hips", "Leg", "Chest"}), "s.bvh");
    JointMatch m;
    std::string error;
    ASSERT_TRUE(matchJoints(a, swapped, {}, m, &error)) << error;
    EXPECT_TRUE(m.byName);
    EXPECT_EQ(m.b, (std::vector<int>{0, 3, 4, 1, 2}));  // Chest is B's joint 3.
    ASSERT_TRUE(matchJoints(a, renamed, {}, m, &error)) << error;
    EXPECT_FALSE(m.byName);
    EXPECT_EQ(m.b, (std::vector<int>{0, 1, 2, 3, 4}));
    ASSERT_TRUE(matchJoints(a, renamed, {3}, m, &error)) << error;  // Leg alone: by order
    EXPECT_EQ(m.a, std::vector<int>{3});
    EXPECT_EQ(m.b, std::vector<int>{3});

    const SkeletalModel cmu = loadCmu();
    EXPECT_FALSE(matchJoints(a, cmu, {}, m, &error));
    EXPECT_NE(error.find("a.bvh's joint 1 'Chest' has no joint of its name in"), std::string::npos)
        << error;
    EXPECT_NE(error.find("shapes differ at joint"), std::string::npos) << error;
    // Only the hips compared: CMU has a joint of that name.
    ASSERT_TRUE(matchJoints(a, cmu, {0}, m, &error)) << error;
    EXPECT_EQ(m.b, std::vector<int>{cmu.findJoint("Hips")});
}
