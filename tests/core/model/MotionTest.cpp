// Motion: joints with names and channels, clips sampled into the tree, and
// the one recursive walk, against hand-computed matrices and an independent
// flat computation.
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <random>

#include "ChannelLists.h"
#include "TestUtil.h"
#include "skeleton/model/SkeletalModel.h"

using skel::Channel;
using skel::ChannelList;
using skel::Clip;
using skel::Diagnostic;
using skel::SkelData;
using skeltest::channelList;
using skeltest::near;

namespace {

// Records for a tree: parents (parents first or not), offsets, channels.
SkelData records(const std::vector<int>& parents, const std::vector<glm::vec3>& offsets,
                 const std::vector<ChannelList>& chans, std::vector<std::uint8_t> endSites = {}) {
    SkelData d;
    const std::size_t n = parents.size();
    d.parents = parents;
    d.offsets = offsets;
    d.channels = chans;
    d.endSites = endSites.empty() ? std::vector<std::uint8_t>(n, 0) : endSites;
    d.lines.resize(n);
    d.depths.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
        d.names.push_back("j" + std::to_string(i));
        d.lines[i] = static_cast<int>(i) + 1;
        if (parents[i] < 0) {
            d.root = static_cast<int>(i);
        }
    }
    // Depths by repeated relaxation (tiny trees only).
    for (std::size_t pass = 0; pass < n; ++pass) {
        for (std::size_t i = 0; i < n; ++i) {
            d.depths[i] = parents[i] < 0              ? 0
                          : d.depths[parents[i]] >= 0 ? d.depths[parents[i]] + 1
                                                      : -1;
        }
    }
    for (const int depth : d.depths) {
        d.maxDepth = std::max(d.maxDepth, depth);
    }
    return d;
}

Clip clipOf(int channelCount, std::vector<float> values, double frameTime = 0.1) {
    Clip c;
    c.channelCount = channelCount;
    c.frameCount = static_cast<int>(values.size()) / channelCount;
    c.frameTime = frameTime;
    c.values = std::move(values);
    return c;
}

glm::mat4 rot(float degrees, glm::vec3 axis) {
    return glm::rotate(glm::mat4(1.0f), glm::radians(degrees), axis);
}
const glm::vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);

}  // namespace

TEST(Channels, NamesOrdersAndTheSkelDefault) {
    EXPECT_EQ(skel::skelChannels().rotationOrder(), "ZYX");
    Channel c{};
    ASSERT_TRUE(skel::channelFromName("xROTATION", c));
    EXPECT_EQ(c, Channel::kXrotation);
    EXPECT_STREQ(skel::channelName(Channel::kYposition), "Yposition");
    EXPECT_FALSE(skel::channelFromName("Wrotation", c));
    const ChannelList six =
        channelList({Channel::kXposition, Channel::kYposition, Channel::kZposition,
                     Channel::kZrotation, Channel::kXrotation, Channel::kYrotation});
    EXPECT_EQ(six.rotationOrder(), "ZXY");
    EXPECT_TRUE(six.hasRotation());
    EXPECT_FALSE(channelList({Channel::kXposition}).hasRotation());
}

// The .skel order composes exactly as the assignment's closed form does.
TEST(Channels, TheSkelOrderIsEulerXYZToTheBit) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> a(-720.0f, 720.0f);
    for (int i = 0; i < 20000; ++i) {
        const glm::vec3 d(a(rng), a(rng), a(rng));
        ASSERT_EQ(skel::rotationDegrees(skel::skelChannels(), d), skel::eulerXYZDegrees(d)) << i;
    }
}

// Each of the six orders, sampled from a clip: the joint's local transform is
// T(offset) * R with R the product in the listed order.
TEST(Sampling, EveryRotationOrderMatchesItsHandComputedProduct) {
    struct Order {
        std::array<Channel, 3> list;
        std::array<glm::vec3, 3> axes;
    };
    const Order orders[6] = {
        {{Channel::kXrotation, Channel::kYrotation, Channel::kZrotation}, {X, Y, Z}},
        {{Channel::kXrotation, Channel::kZrotation, Channel::kYrotation}, {X, Z, Y}},
        {{Channel::kYrotation, Channel::kXrotation, Channel::kZrotation}, {Y, X, Z}},
        {{Channel::kYrotation, Channel::kZrotation, Channel::kXrotation}, {Y, Z, X}},
        {{Channel::kZrotation, Channel::kXrotation, Channel::kYrotation}, {Z, X, Y}},
        {{Channel::kZrotation, Channel::kYrotation, Channel::kXrotation}, {Z, Y, X}},
    };
    for (const Order& o : orders) {
        const ChannelList c = channelList({o.list[0], o.list[1], o.list[2]});
        // A root at (1, 2, 3) with the rotation, and a child one unit along x.
        SkelData d = records({-1, 0}, {{1, 2, 3}, {1, 0, 0}}, {c, ChannelList{}}, {0, 1});
        const float v[3] = {20.0f, -35.0f, 50.0f};  // In the listed order.
        SkeletalModel m;
        Diagnostic diag;
        ASSERT_TRUE(m.loadSkeletonData(d, clipOf(3, {v[0], v[1], v[2]}), "t.bvh", &diag))
            << diag.str();
        const glm::mat4 expected = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) *
                                   rot(v[0], o.axes[0]) * rot(v[1], o.axes[1]) *
                                   rot(v[2], o.axes[2]);
        EXPECT_TRUE(near(m.jointMatList[0], expected, 1e-5f)) << c.rotationOrder();
        EXPECT_TRUE(near(m.jointMatList[1], expected * glm::translate(glm::mat4(1.0f), X), 1e-5f))
            << c.rotationOrder();
        // pose() holds the values by axis, and setJointTransform takes them so.
        glm::vec3 byAxis;
        for (int k = 0; k < 3; ++k) {
            byAxis[skel::channelAxis(o.list[k])] = v[k];
        }
        EXPECT_EQ(m.jointAngles(0), byAxis);
        const std::vector<glm::mat4> sampled = m.jointMatList;
        ASSERT_TRUE(m.setJointTransform(0, 0, 0, 0));
        ASSERT_TRUE(m.setJointTransform(0, byAxis.x, byAxis.y, byAxis.z));
        EXPECT_EQ(m.jointMatList, sampled) << c.rotationOrder();
    }
}

// Position channels replace their offset component; the others keep the
// offset's. Mixed layouts: positions after rotations, and only some axes.
TEST(Sampling, PositionChannelsReplaceTheirOffsetComponents) {
    const ChannelList root = channelList(
        {Channel::kZrotation, Channel::kXposition, Channel::kYposition, Channel::kZposition});
    const ChannelList partial = channelList({Channel::kYposition, Channel::kXrotation});
    SkelData d = records({-1, 0, 1}, {{5, 5, 5}, {0, 1, 2}, {0, 1, 0}},
                         {root, partial, ChannelList{}}, {0, 0, 1});
    SkeletalModel m;
    Diagnostic diag;
    ASSERT_TRUE(m.loadSkeletonData(d, clipOf(6, {90, 10, 20, 30, 7, 45}), "t.bvh", &diag))
        << diag.str();
    const glm::mat4 rootLocal = glm::translate(glm::mat4(1.0f), glm::vec3(10, 20, 30)) * rot(90, Z);
    const glm::mat4 midLocal = glm::translate(glm::mat4(1.0f), glm::vec3(0, 7, 2)) * rot(45, X);
    EXPECT_TRUE(near(m.jointMatList[0], rootLocal, 1e-5f));
    EXPECT_TRUE(near(m.jointMatList[1], rootLocal * midLocal, 1e-5f));
    EXPECT_TRUE(near(m.jointMatList[2],
                     rootLocal * midLocal * glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)),
                     1e-5f));
    EXPECT_EQ(m.offset(1), glm::vec3(0, 1, 2)) << "the rest offset stays as read";
}

// A bone whose child's offset is animated follows it every frame: it always
// runs from the parent joint to the child joint.
TEST(Sampling, BonesOfAnimatedOffsetsFollowEveryFrame) {
    const ChannelList pos =
        channelList({Channel::kXposition, Channel::kYposition, Channel::kZposition});
    SkelData d = records({-1, 0}, {{0, 0, 0}, {0, 1, 0}}, {ChannelList{}, pos});
    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeletonData(d, clipOf(3, {0, 1, 0, 0, 0, 3, 2, 0, 0}), "t.bvh"));
    const glm::vec3 ends[3] = {{0, 1, 0}, {0, 0, 3}, {2, 0, 0}};
    for (int f = 0; f < 3; ++f) {
        ASSERT_TRUE(m.setFrame(f));
        EXPECT_TRUE(near(glm::vec3(m.jointMatList[1][3]), ends[f], 0.0f));
        EXPECT_EQ(m.boneMatList[0], m.jointMatList[0] * skel::boneLocalMatrix(ends[f])) << f;
        // The unit cylinder's far end lands on the child joint.
        EXPECT_TRUE(near(glm::vec3(m.boneMatList[0] * glm::vec4(0, 0, 0.5f, 1)), ends[f], 1e-6f));
    }
}

TEST(Sampling, FramesOutOfRangeAndModelsWithoutMotionChangeNothing) {
    SkelData d = records({-1}, {{0, 0, 0}}, {channelList({Channel::kZrotation})});
    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeletonData(d, clipOf(1, {10, 20}), "t.bvh"));
    ASSERT_TRUE(m.setFrame(1));
    const std::vector<glm::mat4> before = m.jointMatList;
    Diagnostic diag;
    EXPECT_FALSE(m.setFrame(2, &diag));
    EXPECT_EQ(diag.str(), "t.bvh: error: frame 2 is out of range: the clip has 2 frames (0..1)");
    EXPECT_FALSE(m.setFrame(-1));
    m.setTime(std::nan(""));
    EXPECT_EQ(m.jointMatList, before);

    SkeletalModel still;
    ASSERT_TRUE(still.loadSkeletonFromText("0 0 0 -1\n", "one.skel"));
    EXPECT_FALSE(still.setFrame(0, &diag));
    EXPECT_EQ(diag.message, "frame 0 is out of range: the model has no motion");
    still.setTime(1.0);
    EXPECT_EQ(still.jointMatList[0], glm::mat4(1.0f));
}

// Between frames: translations linearly, rotations by slerp; t = 0 and 1 are
// the frames themselves, exactly; the ends clamp.
TEST(Sampling, TimesBetweenFramesInterpolate) {
    const ChannelList six =
        channelList({Channel::kXposition, Channel::kYposition, Channel::kZposition,
                     Channel::kZrotation, Channel::kXrotation, Channel::kYrotation});
    SkelData d = records({-1}, {{0, 0, 0}}, {six});
    SkeletalModel m;
    ASSERT_TRUE(
        m.loadSkeletonData(d, clipOf(6, {0, 0, 0, 0, 0, 0, 10, 20, -4, 90, 0, 0}, 0.5), "t.bvh"));
    ASSERT_TRUE(m.setFrame(0));
    const glm::mat4 first = m.jointMatList[0];
    ASSERT_TRUE(m.setFrame(1));
    const glm::mat4 second = m.jointMatList[0];
    m.setTime(0.0);
    EXPECT_EQ(m.jointMatList[0], first);
    m.setTime(0.5);
    EXPECT_EQ(m.jointMatList[0], second);
    m.setTime(-3.0);
    EXPECT_EQ(m.jointMatList[0], first);
    m.setTime(99.0);
    EXPECT_EQ(m.jointMatList[0], second);
    m.setTime(0.25);  // Halfway.
    EXPECT_TRUE(near(m.jointMatList[0],
                     glm::translate(glm::mat4(1.0f), glm::vec3(5, 10, -2)) * rot(45, Z), 1e-5f));
    EXPECT_EQ(m.jointAngles(0), glm::vec3(0, 0, 90)) << "the nearest frame's values (a tie: later)";
    m.setTime(0.1);
    EXPECT_EQ(m.jointAngles(0), glm::vec3(0, 0, 0));
}

// 170 degrees to -170 degrees about z is 20 degrees the short way, through
// 180, not 340 through 0.
TEST(Sampling, SlerpTakesTheShorterArc) {
    SkelData d = records({-1}, {{0, 0, 0}}, {channelList({Channel::kZrotation})});
    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeletonData(d, clipOf(1, {170, -170}), "t.bvh"));
    m.setTime(0.05);
    EXPECT_TRUE(near(m.jointMatList[0], rot(180, Z), 1e-5f));
    m.setTime(0.025);
    EXPECT_TRUE(near(m.jointMatList[0], rot(175, Z), 1e-5f));
}

TEST(Joints, NamesChannelsAndEndSites) {
    SkeletalModel skel;
    ASSERT_TRUE(skel.loadSkeletonFromText("0 0 0 -1\n0 1 0 0\n", "two.skel"));
    EXPECT_EQ(skel.jointName(1), "joint1");
    EXPECT_EQ(skel.joint(1).rotationOrder(), "ZYX");
    EXPECT_EQ(skel.findJoint("joint1"), 1);
    EXPECT_EQ(skel.findJoint("nope"), -1);

    SkelData d = records({-1, 0, 1}, {{0, 0, 0}, {0, 1, 0}, {0, 1, 0}},
                         {channelList({Channel::kZrotation, Channel::kXrotation}),
                          channelList({Channel::kYrotation}), ChannelList{}},
                         {0, 0, 1});
    d.names = {"Hips", "Hips", "Hips End"};
    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeletonData(d, Clip{}, "t.bvh"));
    EXPECT_EQ(m.findJoint("Hips"), -2);
    EXPECT_TRUE(m.joint(2).endSite);
    EXPECT_EQ(m.joint(1).firstChannel, 2);
    Diagnostic diag;
    EXPECT_FALSE(m.setJointTransform(2, 0, 0, 0, &diag));
    EXPECT_EQ(diag.message, "joint 2 (Hips End) is an End Site, which cannot turn");
    EXPECT_FALSE(m.setJointTransform(1, 5, 0, 0, &diag));
    EXPECT_EQ(diag.message, "joint 1 (Hips) has no Xrotation channel");
    EXPECT_TRUE(m.setJointTransform(1, 0, 5, 0));
    EXPECT_TRUE(m.setJointTransform(0, 10, 0, 20));
}

TEST(Joints, BadRecordsAreRefusedAndChangeNothing) {
    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeletonFromText("0 0 0 -1\n0 1 0 0\n", "two.skel"));
    ASSERT_TRUE(m.setJointTransform(1, 0, 0, 30));
    const std::vector<glm::mat4> before = m.jointMatList;
    const ChannelList rz = channelList({Channel::kZrotation});
    Diagnostic diag;

    SkelData cycle = records({-1, 2, 1}, {{0, 0, 0}, {0, 1, 0}, {0, 1, 0}}, {rz, rz, rz});
    cycle.depths = {0, 1, 1};
    cycle.maxDepth = 1;
    EXPECT_FALSE(m.loadSkeletonData(cycle, Clip{}, "c.bvh", &diag));
    EXPECT_NE(diag.message.find("not in the root's tree"), std::string::npos) << diag.str();

    const SkelData good = records({-1, 0}, {{0, 0, 0}, {0, 1, 0}}, {rz, rz});
    EXPECT_FALSE(m.loadSkeletonData(good, clipOf(1, {1, 2, 3}), "short.bvh", &diag));
    EXPECT_NE(diag.message.find("values"), std::string::npos) << diag.str();
    Clip nan = clipOf(2, {1, std::nanf("")});
    EXPECT_FALSE(m.loadSkeletonData(good, nan, "nan.bvh", &diag));
    Clip still = clipOf(2, {1, 2});
    still.frameTime = 0.0;
    EXPECT_FALSE(m.loadSkeletonData(good, still, "zero.bvh", &diag));
    SkelData endWithKids = good;
    endWithKids.endSites = {1, 0};
    endWithKids.channels = {ChannelList{}, rz};
    EXPECT_FALSE(m.loadSkeletonData(endWithKids, Clip{}, "end.bvh", &diag));

    Clip negative = clipOf(2, {1, 2});
    negative.frameCount = -1;
    EXPECT_FALSE(m.loadSkeletonData(good, negative, "negative.bvh", &diag));
    SkelData twice = good;
    twice.channels[1] = channelList({Channel::kZrotation, Channel::kZrotation});
    EXPECT_FALSE(m.loadSkeletonData(twice, Clip{}, "twice.bvh", &diag));
    EXPECT_NE(diag.message.find("one twice"), std::string::npos) << diag.str();
    Clip far = clipOf(2, {1, 2});
    SkelData moving = good;
    moving.channels[1] = channelList({Channel::kXposition});
    far.values = {0, 2e6f};
    EXPECT_FALSE(m.loadSkeletonData(moving, far, "far.bvh", &diag));
    EXPECT_NE(diag.message.find("Xposition"), std::string::npos) << diag.str();

    EXPECT_EQ(m.jointMatList, before);
    EXPECT_EQ(m.sourceName(), "two.skel");
    EXPECT_EQ(m.jointAngles(1), glm::vec3(0, 0, 30));
}

// .pose lines may name joints; a name must be known and unique.
TEST(Joints, PoseFilesNameJoints) {
    SkelData d = records({-1, 0, 0}, {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}},
                         {skel::skelChannels(), skel::skelChannels(), skel::skelChannels()});
    d.names = {"Hips", "Left Arm", "Arm"};
    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeletonData(d, Clip{}, "t.bvh"));
    Diagnostic diag;
    ASSERT_TRUE(m.loadPoseFromText("Left   Arm 0 -30 0\n2 5 0 0\nHips 0 0 1\n", "p.pose", &diag))
        << diag.str();
    EXPECT_EQ(m.jointAngles(1), glm::vec3(0, -30, 0));
    EXPECT_EQ(m.jointAngles(2), glm::vec3(5, 0, 0));
    EXPECT_EQ(m.jointAngles(0), glm::vec3(0, 0, 1));
    EXPECT_FALSE(m.loadPoseFromText("Hips 1 1 1\nLeg 0 0 0\n", "p.pose", &diag));
    EXPECT_EQ(diag.str(),
              "p.pose:2: error: joint 'Leg' is not a joint of the skeleton (3 joints; a line may "
              "also name one by index)");
    EXPECT_EQ(m.jointAngles(0), glm::vec3(0, 0, 1)) << "a failed pose changes nothing";

    d.names = {"Hips", "Arm", "Arm"};
    ASSERT_TRUE(m.loadSkeletonData(d, Clip{}, "t.bvh"));
    EXPECT_FALSE(m.loadPoseFromText("Arm 1 1 1\n", "p.pose", &diag));
    EXPECT_EQ(diag.str(),
              "p.pose:1: error: joint name 'Arm' is not unique: joints 1 and 2 have it; name the "
              "joint by index");
}

namespace {

// An independent forward kinematics in double precision: each joint's world
// matrix from its parent's, parents visited first, with every rotation made
// from axis-angle matrices rather than the core's code.
std::vector<glm::dmat4> flatReference(const SkelData& d, const Clip& c, int frame) {
    const std::size_t n = d.size();
    std::vector<glm::dmat4> world(n);
    std::vector<int> order(n);
    for (std::size_t i = 0; i < n; ++i) {
        order[i] = static_cast<int>(i);
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) { return d.depths[a] < d.depths[b]; });
    std::vector<int> first(n);
    for (std::size_t i = 0, k = 0; i < n; ++i) {
        first[i] = static_cast<int>(k);
        k += d.channels[i].count;
    }
    for (const int i : order) {
        glm::dvec3 t = d.offsets[i];
        glm::dmat4 r(1.0);
        const float* v = c.frame(frame) + first[i];
        for (const Channel ch : d.channels[i]) {
            const double value = *v++;
            const int axis = skel::channelAxis(ch);
            if (skel::isRotation(ch)) {
                glm::dvec3 a(0.0);
                a[axis] = 1.0;
                r = r * glm::rotate(glm::dmat4(1.0), glm::radians(value), a);
            } else {
                t[axis] = value;
            }
        }
        const glm::dmat4 local = glm::translate(glm::dmat4(1.0), t) * r;
        world[i] = d.parents[i] < 0 ? local : world[d.parents[i]] * local;
    }
    return world;
}

}  // namespace

// Random trees (any file order) with random channel layouts (0 to 6 channels
// in random orders, End Sites at leaves) over random frames: every joint and
// bone matrix equals the flat reference.
TEST(Properties, RandomTreesWithRandomChannelsMatchAFlatReference) {
    std::mt19937 rng(909);
    std::uniform_real_distribution<float> value(-180.0f, 180.0f);
    std::uniform_real_distribution<float> coord(-2.0f, 2.0f);
    for (int trial = 0; trial < 300; ++trial) {
        const int n = 1 + static_cast<int>(rng() % 30);
        // A random tree in random file order: joint k of creation picks an
        // earlier one as its parent; then the file order is shuffled.
        std::vector<int> createdParent(n, -1);
        for (int k = 1; k < n; ++k) {
            createdParent[k] = static_cast<int>(rng() % k);
        }
        std::vector<int> perm(n);
        for (int k = 0; k < n; ++k) {
            perm[k] = k;
        }
        std::shuffle(perm.begin(), perm.end(), rng);  // creation -> file index
        std::vector<int> parents(n);
        std::vector<glm::vec3> offsets(n);
        std::vector<ChannelList> chans(n);
        std::vector<bool> hasKids(n, false);
        for (int k = 1; k < n; ++k) {
            hasKids[createdParent[k]] = true;
        }
        std::vector<std::uint8_t> ends(n, 0);
        for (int k = 0; k < n; ++k) {
            const int i = perm[k];
            parents[i] = createdParent[k] < 0 ? -1 : perm[createdParent[k]];
            offsets[i] = glm::vec3(coord(rng), coord(rng), coord(rng));
            if (!hasKids[k] && k > 0 && rng() % 3 == 0) {
                ends[i] = 1;  // An End Site: no channels.
                continue;
            }
            std::array<Channel, 6> all = {Channel::kXposition, Channel::kYposition,
                                          Channel::kZposition, Channel::kXrotation,
                                          Channel::kYrotation, Channel::kZrotation};
            std::shuffle(all.begin(), all.end(), rng);
            const int count = static_cast<int>(rng() % 7);
            for (int c = 0; c < count; ++c) {
                chans[i].list[chans[i].count++] = all[c];
            }
        }
        SkelData d = records(parents, offsets, chans, ends);
        int channelCount = 0;
        for (const ChannelList& c : chans) {
            channelCount += c.count;
        }
        const int frames = 1 + static_cast<int>(rng() % 4);
        std::vector<float> values(static_cast<std::size_t>(frames * channelCount));
        for (float& v : values) {
            v = value(rng);
        }
        Clip clip;
        clip.channelCount = channelCount;
        clip.frameCount = channelCount == 0 ? 0 : frames;
        clip.values = channelCount == 0 ? std::vector<float>{} : values;
        SkeletalModel m;
        Diagnostic diag;
        ASSERT_TRUE(m.loadSkeletonData(d, clip, "random.bvh", &diag)) << diag.str();
        for (int f = 0; f < clip.frameCount; ++f) {
            ASSERT_TRUE(m.setFrame(f));
            const std::vector<glm::dmat4> ref = flatReference(d, clip, f);
            for (int i = 0; i < n; ++i) {
                ASSERT_TRUE(near(m.jointMatList[i], glm::mat4(ref[i]), 2e-4f))
                    << "joint " << i << ", frame " << f << ", trial " << trial;
            }
            for (std::size_t k = 0; k < m.boneCount(); ++k) {
                const int c = m.boneChild(k);
                ASSERT_EQ(m.boneOf(c), k);
                const glm::vec3 local = glm::vec3(m.joint(c).transform[3]);
                ASSERT_EQ(m.boneMatList[k],
                          m.jointMatList[m.parent(c)] * skel::boneLocalMatrix(local));
            }
        }
    }
}
