// The glTF reader: files written at test time with tinygltf's writer, each
// with positions worked out by hand; the samplers by hand; a property over
// random node trees; the errors; the Khronos sample files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <random>

#include "GltfBuilder.h"
#include "TestUtil.h"
#include "formats/GltfSampler.h"
#include "skeleton/formats/GltfFile.h"
#include "skeleton/model/SkeletalModel.h"

namespace {

using skeltest::GltfBuilder;

const float kS45 = static_cast<float>(std::sqrt(0.5));

bool load(SkeletalModel& model, const std::string& bytes, const skel::GltfOptions& options,
          skel::Diagnostic& diag, skel::GltfSummary* summary = nullptr) {
    skel::SkelData data;
    skel::Clip clip;
    return skel::parseGltf(bytes, "t.gltf", "", options, data, clip, diag, summary) &&
           model.loadSkeletonData(std::move(data), std::move(clip), "t.gltf", &diag);
}

void loadOk(SkeletalModel& model, const std::string& bytes, const skel::GltfOptions& options = {}) {
    skel::Diagnostic diag;
    ASSERT_TRUE(load(model, bytes, options, diag)) << diag.str();
}

std::string errorOf(const std::string& bytes, const skel::GltfOptions& options = {}) {
    SkeletalModel model;
    skel::Diagnostic diag;
    EXPECT_FALSE(load(model, bytes, options, diag));
    return diag.str();
}

glm::vec3 at(const SkeletalModel& model, const std::string& name) {
    const int j = model.findJoint(name);
    EXPECT_GE(j, 0) << name;
    return j < 0 ? glm::vec3(NAN) : glm::vec3(model.jointMatList[static_cast<std::size_t>(j)][3]);
}

#define EXPECT_NEAR3(a, b)                    \
    do {                                      \
        const glm::vec3 a_ = (a), b_ = (b);   \
        EXPECT_NEAR(a_.x, b_.x, 1e-4f) << #a; \
        EXPECT_NEAR(a_.y, b_.y, 1e-4f) << #a; \
        EXPECT_NEAR(a_.z, b_.z, 1e-4f) << #a; \
    } while (0)

// hips (joint, at (1,0,0), scale 2) > between (no joint, at (0,1,0), 90
// degrees about z) > arm (joint, at (1,0,0)) > hand (joint, at (0,0,3));
// and a mesh node under hips that is no joint.
GltfBuilder chain() {
    GltfBuilder b;
    const int hips = b.node("hips", {1, 0, 0});
    b.at(hips).scale = {2, 2, 2};
    const int between = b.node("between", {0, 1, 0}, hips);
    b.at(between).rotation = {0, 0, kS45, kS45};
    const int arm = b.node("arm", {1, 0, 0}, between);
    b.node("hand", {0, 0, 3}, arm);
    b.node("mesh", {5, 5, 5}, hips);
    b.skin({hips, arm, 3});
    return b;
}

// a (root at the origin) > b (at (1,0,0)), the scene's node tree.
GltfBuilder pair() {
    GltfBuilder b;
    const int a = b.node("a", {0, 0, 0});
    b.node("b", {1, 0, 0}, a);
    b.animation("move");
    return b;
}

}  // namespace

// ---- The samplers, by hand.

TEST(GltfSampler, LinearUnevenKeysAndClamping) {
    skel::gltf::Track t;
    t.times = {1, 2, 5};
    t.values = {0, 0, 0, 2, 0, 0, 2, 0, 6};
    double v[3];
    skel::gltf::sampleTrack(t, 1.5, v);
    EXPECT_DOUBLE_EQ(v[0], 1.0);
    skel::gltf::sampleTrack(t, 4.0, v);  // 2/3 of the way from 2 to 5.
    EXPECT_DOUBLE_EQ(v[0], 2.0);
    EXPECT_NEAR(v[2], 4.0, 1e-12);
    skel::gltf::sampleTrack(t, 0.0, v);  // Before the first key.
    EXPECT_DOUBLE_EQ(v[0], 0.0);
    skel::gltf::sampleTrack(t, 9.0, v);  // After the last.
    EXPECT_DOUBLE_EQ(v[2], 6.0);
}

TEST(GltfSampler, StepHoldsTheKeyBefore) {
    skel::gltf::Track t;
    t.interpolation = skel::gltf::Interpolation::kStep;
    t.times = {0, 1};
    t.values = {1, 2, 3, 4, 5, 6};
    double v[3];
    skel::gltf::sampleTrack(t, 0.999, v);
    EXPECT_EQ(v[0], 1.0);
    skel::gltf::sampleTrack(t, 1.0, v);
    EXPECT_EQ(v[0], 4.0);
}

TEST(GltfSampler, CubicSplineIsHermiteWithScaledTangents) {
    // Keys at 0 and 2: value 0 with out-tangent 1, then value 1 with in-tangent
    // 0. At s = 1/2: h10 * dt * 1 + h01 * 1 = 0.125 * 2 + 0.5 = 0.75.
    skel::gltf::Track t;
    t.interpolation = skel::gltf::Interpolation::kCubicSpline;
    t.times = {0, 2};
    t.values = {9, 9, 9, 0, 0, 0, 1, 0, 0,  // in (unused), value, out
                0, 0, 0, 1, 0, 0, 9, 9, 9};
    double v[3];
    skel::gltf::sampleTrack(t, 1.0, v);
    EXPECT_DOUBLE_EQ(v[0], 0.75);
    skel::gltf::sampleTrack(t, 3.0, v);  // Clamped to the value, not a tangent.
    EXPECT_DOUBLE_EQ(v[0], 1.0);
}

TEST(GltfSampler, RotationsSlerpTheShorterArcAndCubicIsNormalised) {
    const float s = kS45;  // Keys are the file's floats: sqrt(0.5) to 3e-8.
    skel::gltf::Track t;
    t.rotation = true;
    t.width = 4;
    t.times = {0, 1};
    t.values = {0, 0, 0, 1, 0, 0, -s, -s};  // 90 degrees about z, written negated.
    double q[4];
    skel::gltf::sampleTrack(t, 0.5, q);  // 45 degrees, not 135.
    EXPECT_NEAR(std::abs(q[2]), std::sin(M_PI / 8), 1e-7);
    EXPECT_NEAR(std::abs(q[3]), std::cos(M_PI / 8), 1e-7);
    t.interpolation = skel::gltf::Interpolation::kCubicSpline;
    t.values = {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, s, s, 0, 0, 0, 0};
    skel::gltf::sampleTrack(t, 0.5, q);  // Halfway sum, normalised: 45 degrees.
    EXPECT_NEAR(q[2], std::sin(M_PI / 8), 1e-7);
    EXPECT_NEAR(q[3], std::cos(M_PI / 8), 1e-7);
}

// A key within `snap` of t is t's value, STEP's next key included; a cursor
// changes no value, at increasing times or in any order.
TEST(GltfSampler, SnapTakesTheNearKeyAndACursorChangesNothing) {
    skel::gltf::Track t;
    t.times = {0, 1, 2.5f, 3};
    t.values = {0, 0, 0, 2, 0, 0, 2, 4, 0, 8, 4, 0};
    double v[3];
    skel::gltf::sampleTrack(t, 1 - 1e-7, v, 1e-6);
    EXPECT_EQ(v[0], 2.0);  // Key 1 exactly, where LINEAR alone gives 2 - 2e-7.
    t.interpolation = skel::gltf::Interpolation::kStep;
    skel::gltf::sampleTrack(t, 2.5 - 1e-7, v, 1e-6);
    EXPECT_EQ(v[1], 4.0);  // STEP: the key it nearly reached.
    skel::gltf::sampleTrack(t, 2.5 - 1e-5, v, 1e-6);
    EXPECT_EQ(v[1], 0.0);  // Beyond the snap: still key 1's.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 4.0);
    for (const auto kind : {skel::gltf::Interpolation::kLinear, skel::gltf::Interpolation::kStep}) {
        t.interpolation = kind;
        skel::gltf::Cursor forward;
        skel::gltf::Cursor anyOrder;
        for (int i = 0; i < 200; ++i) {
            const double time = -1.0 + 5.0 * i / 199.0;
            const double jump = u(rng);
            double a[3], b[3], c[3], d[3];
            skel::gltf::sampleTrack(t, time, a);
            skel::gltf::sampleTrack(t, time, b, 0.0, &forward);
            skel::gltf::sampleTrack(t, jump, c);
            skel::gltf::sampleTrack(t, jump, d, 0.0, &anyOrder);
            for (int k = 0; k < 3; ++k) {
                EXPECT_EQ(a[k], b[k]) << time;
                EXPECT_EQ(c[k], d[k]) << jump;
            }
        }
    }
}

// ---- Skeletons.

TEST(GltfFile, SkinJointsWithANonJointNodeBetweenAndScale) {
    SkeletalModel m;
    GltfBuilder b = chain();
    loadOk(m, b.write());
    ASSERT_EQ(m.jointCount(), 3u);
    EXPECT_EQ(m.jointName(0), "hips");
    EXPECT_EQ(m.jointName(1), "arm");
    EXPECT_EQ(m.parent(1), 0);
    EXPECT_EQ(m.parent(2), 1);
    // hips (1,0,0); between (1,0,0) + 2 (0,1,0); arm + 2 Rz90 (1,0,0); hand + 2 Rz90 (0,0,3).
    EXPECT_NEAR3(at(m, "hips"), glm::vec3(1, 0, 0));
    EXPECT_NEAR3(at(m, "arm"), glm::vec3(1, 4, 0));
    EXPECT_NEAR3(at(m, "hand"), glm::vec3(1, 4, 6));
    EXPECT_EQ(m.clip().frameCount, 1);  // The rest pose, as one frame.
}

TEST(GltfFile, GlbAndABinBesideTheGltfReadTheSame) {
    GltfBuilder b = chain();  // With a buffer: an animation that keeps the rest.
    b.channel(b.animation("still"), 2, "rotation", "LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0, 0, 1});
    SkeletalModel glb;
    loadOk(glb, b.write(true));
    EXPECT_NEAR3(at(glb, "hand"), glm::vec3(1, 4, 6));
    const std::string path = skeltest::tmpPath("chain.gltf");
    ASSERT_TRUE(b.writeWithBin(path, "chain.bin"));
    SkeletalModel beside;
    skel::Diagnostic diag;
    ASSERT_TRUE(beside.loadSkeleton(path.c_str(), &diag)) << diag.str();
    EXPECT_NEAR3(at(beside, "hand"), glm::vec3(1, 4, 6));
    std::remove(skeltest::tmpPath("chain.bin").c_str());
    EXPECT_FALSE(beside.loadSkeleton(path.c_str(), &diag));
    EXPECT_NE(diag.str().find("chain.bin"), std::string::npos) << diag.str();
    EXPECT_EQ(diag.str().rfind(path + ": error: ", 0), 0u) << diag.str();
}

TEST(GltfFile, NoSkinsIsTheNodeTreeWithOneRootAddedAboveSeveral) {
    GltfBuilder b;
    b.node("", {0, 1, 0});
    const int m = b.node("m", {0, 0, 0});
    b.at(m).matrix = {3, 0, 0, 0, 0, 3, 0, 0, 0, 0, 3, 0, 0, 2, 0, 1};  // T(0,2,0) S(3)
    b.at(m).translation.clear();
    b.node("c", {1, 0, 0}, m);
    SkeletalModel model;
    loadOk(model, b.write());
    ASSERT_EQ(model.jointCount(), 4u);
    EXPECT_EQ(model.jointName(0), "root");
    EXPECT_EQ(model.jointName(1), "node0");
    EXPECT_NEAR3(at(model, "node0"), glm::vec3(0, 1, 0));
    EXPECT_NEAR3(at(model, "c"), glm::vec3(3, 2, 0));
}

TEST(GltfFile, TheSkinDefaultsToTheOneTheAnimationMoves) {
    GltfBuilder b;
    const int a = b.node("a", {0, 0, 0});
    const int c = b.node("c", {0, 1, 0}, a);
    const int d = b.node("d", {5, 0, 0});
    const int e = b.node("e", {0, 2, 0}, d);
    b.skin({a, c}, "first");
    b.skin({d, e}, "second");
    b.channel(b.animation("wave"), c, "translation", "LINEAR", {0, 1}, {0, 1, 0, 0, 2, 0});
    b.channel(b.animation("run"), e, "translation", "LINEAR", {0, 0.5f}, {0, 2, 0, 0, 3, 0});
    const std::string file = b.write();
    skel::GltfOptions o;
    SkeletalModel m;
    skel::Diagnostic diag;
    skel::GltfSummary summary;
    ASSERT_TRUE(load(m, file, o, diag, &summary)) << diag.str();
    EXPECT_EQ(m.jointName(0), "a");
    ASSERT_EQ(summary.skins.size(), 2u);
    EXPECT_EQ(summary.skins[1], "second");
    ASSERT_EQ(summary.animations.size(), 2u);
    EXPECT_EQ(summary.animations[1].name, "run");
    EXPECT_DOUBLE_EQ(summary.animations[1].duration, 0.5);
    o.animation = "run";
    loadOk(m, file, o);
    EXPECT_EQ(m.jointName(0), "d");
    EXPECT_DOUBLE_EQ(m.clip().duration(), 0.5);
    o.animation = "0";
    o.skin = 1;
    loadOk(m, file, o);
    EXPECT_EQ(m.jointName(0), "d");
    EXPECT_NE(errorOf(file, {-1, "walk"}).find("no animation is named 'walk'"), std::string::npos);
    EXPECT_NE(errorOf(file, {2, ""}).find("--skin 2 is out of range"), std::string::npos);
    EXPECT_NE(errorOf(file, {-1, "2"}).find("--animation 2 is out of range"), std::string::npos);
}

// ---- Motion.

TEST(GltfFile, LinearUnevenKeysAtTheRateAndExactAtAnyTime) {
    GltfBuilder b = pair();
    b.channel(0, 1, "translation", "LINEAR", {0, 1, 3}, {1, 0, 0, 3, 0, 0, 3, 0, 4});
    const std::string file = b.write();
    SkeletalModel m;
    loadOk(m, file);
    EXPECT_DOUBLE_EQ(m.clip().frameTime, 1.0 / 30);  // Uneven keys: the default rate.
    EXPECT_EQ(m.clip().frameCount, 91);
    ASSERT_TRUE(m.setFrame(15));  // 0.5 s
    EXPECT_NEAR3(at(m, "b"), glm::vec3(2, 0, 0));
    ASSERT_TRUE(m.setFrame(90));
    EXPECT_NEAR3(at(m, "b"), glm::vec3(3, 0, 4));
    skel::GltfOptions o;
    o.rate = 4;
    loadOk(m, file, o);
    EXPECT_EQ(m.clip().frameCount, 13);
    o.exactTime = 2.37;  // Between frames of any rate: made a frame.
    loadOk(m, file, o);
    m.setTime(2.37);
    EXPECT_NEAR3(at(m, "b"), glm::vec3(3, 0, 2.74f));
}

TEST(GltfFile, EvenKeysGiveTheirOwnRateFromTheFirstKey) {
    GltfBuilder b = pair();
    const float f = 1.0f / 24;
    b.channel(0, 1, "translation", "LINEAR", {1 + f, 1 + 2 * f, 1 + 3 * f},
              {1, 0, 0, 2, 0, 0, 4, 0, 0});
    b.channel(0, 0, "rotation", "STEP", {1 + f, 1 + 3 * f}, {0, 0, 0, 1, 0, 0, kS45, kS45});
    SkeletalModel m;
    loadOk(m, b.write());
    EXPECT_NEAR(m.clip().frameTime, 1.0 / 24, 1e-6);
    EXPECT_EQ(m.clip().frameCount, 3);
    ASSERT_TRUE(m.setFrame(1));  // STEP: still unrotated.
    EXPECT_NEAR3(at(m, "b"), glm::vec3(2, 0, 0));
    ASSERT_TRUE(m.setFrame(2));  // Rotated 90 degrees about z.
    EXPECT_NEAR3(at(m, "b"), glm::vec3(0, 4, 0));
}

TEST(GltfFile, CubicSplineTranslationAndRotation) {
    GltfBuilder b = pair();
    b.channel(0, 1, "translation", "CUBICSPLINE", {0, 2},
              {0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0});
    b.channel(0, 0, "rotation", "CUBICSPLINE", {0, 2},
              {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, kS45, kS45, 0, 0, 0, 0});
    skel::GltfOptions o;
    o.exactTime = 1.0;
    SkeletalModel m;
    loadOk(m, b.write(), o);
    m.setTime(1.0);  // b at 0.75 along x, turned 45 degrees about z.
    const float c = 0.75f * kS45;
    EXPECT_NEAR3(at(m, "b"), glm::vec3(c, c, 0));
}

// The rule: every joint is where the product of its nodes' matrices puts it,
// for random trees of TRS and matrix nodes with non-uniform scale, some of
// them joints.
TEST(GltfFile, PropertyJointsAreAtTheirWorldMatrices) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int round = 0; round < 20; ++round) {
        GltfBuilder b;
        std::vector<glm::dmat4> world;
        std::vector<int> joints;
        for (int i = 0; i < 30; ++i) {
            const int parent = i == 0 ? -1 : static_cast<int>(rng() % static_cast<unsigned>(i));
            const glm::vec3 t(u(rng), u(rng), u(rng));
            const glm::quat q = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
            const glm::vec3 s(1.5f + u(rng), 1.5f + u(rng), 1.5f + u(rng));
            b.node("n" + std::to_string(i), {t.x, t.y, t.z}, parent);
            b.at(i).rotation = {q.x, q.y, q.z, q.w};
            b.at(i).scale = {s.x, s.y, s.z};
            const glm::dmat4 local = glm::translate(glm::dmat4(1.0), glm::dvec3(t)) *
                                     glm::mat4_cast(glm::dquat(q)) *
                                     glm::scale(glm::dmat4(1.0), glm::dvec3(s));
            world.push_back(parent < 0 ? local : world[static_cast<std::size_t>(parent)] * local);
            if (i == 0 || rng() % 2) {
                joints.push_back(i);
            }
        }
        b.skin(joints);
        SkeletalModel m;
        loadOk(m, b.write());
        ASSERT_EQ(m.jointCount(), joints.size());
        for (const int j : joints) {
            const glm::vec3 want(world[static_cast<std::size_t>(j)][3]);
            const glm::vec3 got = at(m, "n" + std::to_string(j));
            EXPECT_LT(glm::length(got - want), 1e-4f * (1 + glm::length(want)))
                << round << " " << j;
        }
    }
}

// ---- Errors: FILE: error: WHAT, naming what is at fault.

TEST(GltfFile, ErrorsNameTheNodeAccessorOrSampler) {
    {
        GltfBuilder b = pair();
        b.channel(0, 1, "translation", "LINEAR", {0, 1}, {1, 0, 0, 2, 0, 0, 3, 0, 0});
        EXPECT_EQ(errorOf(b.write()),
                  "t.gltf: error: sampler 0 of animation 0 has 2 key times but 3 output values "
                  "(LINEAR needs 2)");
    }
    {
        GltfBuilder b = pair();
        b.channel(0, 1, "translation", "LINEAR", {0, NAN}, {1, 0, 0, 2, 0, 0});
        EXPECT_NE(errorOf(b.write()).find("sampler 0 of animation 0, its input: accessor 0 holds "
                                          "a non-finite value (element 1)"),
                  std::string::npos);
    }
    {
        GltfBuilder b = pair();
        b.channel(0, 1, "translation", "LINEAR", {0, 1}, {1, 0, 0, 2, 0, 0});
        b.model.accessors[1].count = 1000;
        EXPECT_NE(errorOf(b.write()).find("accessor 1: its 1000 elements run past the end of "
                                          "bufferView 1"),
                  std::string::npos);
    }
    {
        GltfBuilder b = pair();
        b.channel(0, 1, "translation", "LINEAR", {1, 0}, {1, 0, 0, 2, 0, 0});
        EXPECT_NE(errorOf(b.write()).find("its key times do not increase"), std::string::npos);
    }
    {
        GltfBuilder b = pair();
        const int x = b.node("x", {0, 0, 0}, 1);
        b.model.nodes[static_cast<std::size_t>(x)].children.push_back(1);  // b > x > b
        b.model.nodes[0].children.clear();
        EXPECT_NE(errorOf(b.write()).find("is in a cycle of the node tree"), std::string::npos);
    }
    {
        GltfBuilder b = pair();
        b.node("x", {0, 0, 0}, 0);
        b.model.nodes[2].children.push_back(1);  // b under a and under x
        EXPECT_NE(errorOf(b.write()).find("node 1 (b) has two parents (nodes 0 and 2)"),
                  std::string::npos);
    }
    {
        GltfBuilder b = pair();
        b.model.buffers[0].data.clear();
        b.channel(0, 1, "translation", "LINEAR", {0, 1}, {1, 0, 0, 2, 0, 0});
        b.model.bufferViews[0].buffer = 3;
        EXPECT_NE(errorOf(b.write()).find("buffer"), std::string::npos);
    }
    EXPECT_EQ(errorOf("{\"asset\": {\"version\": \"2.0\"}}"),
              "t.gltf: error: the scene has no nodes: there is no skeleton to show");
    EXPECT_NE(errorOf("glTF\x02").find("not read as glTF"), std::string::npos);
    // Memory grows with the JSON's objects: bounded before tinygltf parses.
    std::string many = "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [";
    for (int i = 0; i < 2'000'001; ++i) {
        many += "{},";
    }
    many += "{}]}";
    EXPECT_EQ(errorOf(many),
              "t.gltf: error: its JSON has 2000004 objects, more than the limit of 2000000");
}

TEST(GltfFile, ContentDecidesAndAnExtensionNamesItsFormatWhenNothingFits) {
    EXPECT_TRUE(skel::isGltfText("glTF\x02\x00"));
    EXPECT_TRUE(skel::isGltfText("\xEF\xBB\xBF \n{\"asset\""));
    EXPECT_FALSE(skel::isGltfText("HIERARCHY"));
    EXPECT_FALSE(skel::isGltfTextKnown("gl"));
    EXPECT_FALSE(skel::isGltfTextKnown("  \n"));
    EXPECT_TRUE(skel::isGltfTextKnown("0 0 0 -1"));
    SkeletalModel m;
    skel::Diagnostic diag;
    const std::string bvh = skeltest::writeTmp("walk.bvh", "0 0 0 -1\n");
    EXPECT_FALSE(m.loadSkeleton(bvh.c_str(), &diag));
    EXPECT_EQ(diag.str(), bvh +
                              ":1: error: not a BVH file: its first line '0 0 0 -1' lacks the "
                              "word HIERARCHY that a BVH file starts with");
    const std::string empty = skeltest::writeTmp("empty.glb", "");
    EXPECT_FALSE(m.loadSkeleton(empty.c_str(), &diag));
    EXPECT_NE(diag.str().find(empty + ": error: the file is empty: a glTF file"),
              std::string::npos);
    const std::string skel = skeltest::writeTmp("fine.gltf.skel", "0 0 0 -1\n");
    EXPECT_TRUE(m.loadSkeleton(skel.c_str(), &diag)) << diag.str();  // .skel: as before.
    GltfBuilder b = chain();
    const std::string named = skeltest::writeTmp("chain.dat", b.write(true));
    EXPECT_TRUE(m.loadSkeleton(named.c_str(), &diag)) << diag.str();  // By content.
}

// ---- The Khronos sample files of tests/data/gltf/ (SOURCES.md), against
// values worked out from the numbers in the files.

namespace {

void loadSample(SkeletalModel& model, const std::string& name, const skel::GltfOptions& options) {
    skel::Diagnostic diag;
    ASSERT_TRUE(model.loadSkeleton(skeltest::gltfPath(name).c_str(), options, &diag)) << diag.str();
}

// Joint j's frame (its world matrix's rotation) against `want`.
void expectFrame(const SkeletalModel& model, int j, const glm::dmat3& want, const char* what) {
    const glm::mat4& w = model.jointMatList[static_cast<std::size_t>(j)];
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            EXPECT_NEAR(w[c][r], want[c][r], 2e-5) << what << " column " << c << " row " << r;
        }
    }
}

glm::dmat4 trs(const glm::dvec3& t, const glm::dquat& r, const glm::dvec3& s) {
    return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(glm::normalize(r)) *
           glm::scale(glm::dmat4(1.0), s);
}

}  // namespace

// SimpleSkin (CC0): node1 at (0,1,0) > node2 with no translation; its one
// LINEAR sampler turns node2 about z through 12 keys 0.5 s apart, keys whose
// quaternions (0, 0, z, w) are each a turn of 2 atan2(z, w). Between two keys
// about one axis, slerp turns by the angles' linear interpolation.
TEST(GltfSamples, SimpleSkinTurnsAboutZAsItsKeysSay) {
    SkeletalModel m;
    loadSample(m, "SimpleSkin.gltf", {});
    ASSERT_EQ(m.jointCount(), 2u);
    EXPECT_EQ(m.jointName(0), "node1");
    EXPECT_EQ(m.jointName(1), "node2");
    EXPECT_EQ(m.parent(1), 0);
    EXPECT_NEAR3(at(m, "node1"), glm::vec3(0, 1, 0));
    EXPECT_NEAR3(at(m, "node2"), glm::vec3(0, 1, 0));
    EXPECT_DOUBLE_EQ(m.clip().frameTime, 0.5);  // Even keys: their own rate.
    EXPECT_EQ(m.clip().frameCount, 12);
    const double z45 = 0.382999986410141, w45 = 0.9240000247955322;  // Keys 1, 4, 7, 10.
    const double a45 = 2 * std::atan2(z45, w45);
    const double pi = std::acos(-1.0);
    const double keys[12] = {0, a45, pi / 2, pi / 2, a45, 0, 0, -a45, -pi / 2, -pi / 2, -a45, 0};
    const double times[] = {0.0, 0.25, 0.5, 1.1, 1.25, 2.75, 3.6, 3.75, 4.3, 5.5, 7.0};
    for (const double t : times) {
        const double k = std::min(t / 0.5, 11.0);
        const std::size_t i = std::min(static_cast<std::size_t>(k), std::size_t{10});
        const double angle = keys[i] + (k - static_cast<double>(i)) * (keys[i + 1] - keys[i]);
        skel::GltfOptions o;
        o.exactTime = t;
        loadSample(m, "SimpleSkin.gltf", o);
        m.setTime(t);
        const glm::dmat3 want = glm::mat3_cast(glm::angleAxis(angle, glm::dvec3(0, 0, 1)));
        expectFrame(m, 1, want, ("node2 at " + std::to_string(t) + " s").c_str());
        EXPECT_NEAR3(at(m, "node2"), glm::vec3(0, 1, 0));
    }
}

// RiggedSimple (CC BY 4.0, Cesium): a root node with a matrix (z up to y
// up) > a node that is no joint > node2 (joint; TRS with a scale a hair off
// 1) > node3 (joint). The animation's samplers hold node2 still and bend
// node3 about x and back over three uneven keys, so the clip is at 30 fps.
TEST(GltfSamples, RiggedSimpleThroughItsMatrixRootAndScaledJoint) {
    SkeletalModel m;
    loadSample(m, "RiggedSimple.gltf", {});
    ASSERT_EQ(m.jointCount(), 2u);
    EXPECT_EQ(m.jointName(0), "node2");
    EXPECT_EQ(m.jointName(1), "node3");
    EXPECT_EQ(m.parent(1), 0);
    EXPECT_DOUBLE_EQ(m.clip().frameTime, 1.0 / 30);  // Keys 1.0000004 s, then 1.0416663 s apart.
    const glm::dmat4 root(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);  // Node 0's matrix.
    const glm::dmat4 node2 = root * trs({0.0, -3.156060017772689e-7, -4.1803297996521},
                                        {-0.7094652056694031, -0.7047404050827026, -0.0, -0.0},
                                        {1.0, 0.9999998807907105, 0.9999998807907105});
    const glm::dvec3 t3(0.0, 4.18717098236084, 0.0);
    const glm::dvec3 s3(1.0, 1.0, 1.0000001192092896);
    // node3's rotation keys (w, x, y, z), at 0.0416666, 1.0416670 and 2.0833330 s.
    const glm::dquat q0(-0.9999978542327881, -0.0020521103870123625, -9.947898149675893e-08,
                        -0.00029137087403796613);
    const glm::dquat q1(-0.9559963345527649, 0.2933785021305084, -8.614854596089572e-05,
                        -0.0002783441450446844);
    const double key0 = 0.04166661947965622, key1 = 1.0416669845581055, key2 = 2.0833330154418945;
    EXPECT_NEAR(m.clip().duration(), 31 * 2.0 / 30, 1e-9);  // 62 frames cover 2.0416664 s.
    EXPECT_NEAR3(at(m, "node2"), glm::vec3(node2[3]));
    const std::pair<double, glm::dquat> moments[] = {
        {0.0, q0},
        {0.5, glm::slerp(q0, q1, (key0 + 0.5 - key0) / (key1 - key0))},
        {key1 - key0, q1},
        {1.7, glm::slerp(q1, q0, (key0 + 1.7 - key1) / (key2 - key1))},
        {key2 - key0, q0}};
    for (const auto& [t, q] : moments) {
        skel::GltfOptions o;
        o.exactTime = t;
        loadSample(m, "RiggedSimple.gltf", o);
        m.setTime(t);
        const glm::dmat4 node3 = node2 * trs(t3, q, s3);
        const std::string what = "node3 at " + std::to_string(t) + " s";
        EXPECT_NEAR3(at(m, "node2"), glm::vec3(node2[3]));
        EXPECT_NEAR3(at(m, "node3"), glm::vec3(node3[3]));
        // Both frames are rotations to 2e-7: the scales are 1 to a float's ulp.
        expectFrame(m, 0, glm::dmat3(node2), ("node2 at " + std::to_string(t) + " s").c_str());
        expectFrame(m, 1, glm::dmat3(node3), what.c_str());
    }
}

// The summary `check` prints: skin and animation names and durations.
TEST(GltfSamples, SummariesNameTheSkinAndTheAnimation) {
    skel::GltfSummary summary;
    skel::Diagnostic diag;
    ASSERT_TRUE(skel::readGltfSummary(skeltest::gltfPath("RiggedSimple.gltf"), {}, summary, diag))
        << diag.str();
    ASSERT_EQ(summary.skins.size(), 1u);
    EXPECT_EQ(summary.skins[0], "Armature");
    ASSERT_EQ(summary.animations.size(), 1u);
    EXPECT_NEAR(summary.animations[0].duration, 2.0833330154418945 - 0.04166661947965622, 1e-12);
    EXPECT_FALSE(summary.keyRate);
    ASSERT_TRUE(skel::readGltfSummary(skeltest::gltfPath("SimpleSkin.gltf"), {}, summary, diag))
        << diag.str();
    EXPECT_EQ(summary.skins.back(), "");
    EXPECT_DOUBLE_EQ(summary.animations.back().duration, 5.5);
    EXPECT_TRUE(summary.keyRate);
}

// BoxAnimated (CC BY 4.0, Cesium): no skin, so the scene's node tree, whose
// two roots (node3, node0 > node1 > node2) get a root above them; two
// animations. #1 moves node0 up 2.52 and back down over four uneven keys
// (0, 1.25, 2.5, 3.7083 s: 30 fps); #0, the default, turns node2 from -1
// (the identity) to (1, 0, 0, ~0), half a turn about x, over 1.25 s from
// 1.25 s: its two keys give their own rate, and slerp takes the arc the
// sign of their dot product picks, here +x.
TEST(GltfSamples, BoxAnimatedIsItsNodeTreeAndEitherAnimation) {
    SkeletalModel m;
    loadSample(m, "BoxAnimated.gltf", {});
    ASSERT_EQ(m.jointCount(), 5u);
    const char* names[] = {"root", "node3", "node0", "node1", "node2"};
    const int parents[] = {-1, 0, 0, 2, 3};
    for (int j = 0; j < 5; ++j) {
        EXPECT_EQ(m.jointName(j), names[j]);
        EXPECT_EQ(m.parent(j), parents[j]) << names[j];
    }
    EXPECT_DOUBLE_EQ(m.clip().frameTime, 1.25);
    EXPECT_EQ(m.clip().frameCount, 2);
    const double pi = std::acos(-1.0);
    for (const double t : {0.0, 0.3, 0.625, 1.0, 1.25, 2.0}) {
        skel::GltfOptions o;
        o.exactTime = t;
        loadSample(m, "BoxAnimated.gltf", o);
        m.setTime(t);
        const double angle = pi * std::min(t / 1.25, 1.0);
        const glm::dmat3 want = glm::mat3_cast(glm::angleAxis(angle, glm::dvec3(1, 0, 0)));
        expectFrame(m, 4, want, ("node2 at " + std::to_string(t) + " s").c_str());
        EXPECT_NEAR3(at(m, "node2"), glm::vec3(0, 0, 0));
    }
    const double keys[] = {0.0, 1.25, 2.5, 3.708329916000366};
    const double heights[] = {0.0, 2.5199999809265137, 2.5199999809265137, 0.0};
    for (const double t : {0.0, 0.625, 1.25, 2.0, 3.0, 3.7, 5.0}) {
        skel::GltfOptions o;
        o.animation = "1";
        o.exactTime = t;
        loadSample(m, "BoxAnimated.gltf", o);
        EXPECT_NEAR(m.clip().frameTime, 1.0 / 30, 0.5 / 30);  // Uneven: 30 fps, T made a frame.
        m.setTime(t);
        const std::size_t k = t >= keys[3] ? 2 : t >= keys[2] ? 2 : t >= keys[1] ? 1 : 0;
        const double s = std::min((t - keys[k]) / (keys[k + 1] - keys[k]), 1.0);
        const float y = static_cast<float>(heights[k] + s * (heights[k + 1] - heights[k]));
        for (const char* name : {"node0", "node1", "node2"}) {
            EXPECT_NEAR3(at(m, name), glm::vec3(0, y, 0));
        }
        EXPECT_NEAR3(at(m, "node3"), glm::vec3(0, 0, 0));
    }
    skel::GltfSummary summary;
    skel::Diagnostic diag;
    ASSERT_TRUE(skel::readGltfSummary(skeltest::gltfPath("BoxAnimated.gltf"), {}, summary, diag))
        << diag.str();
    EXPECT_TRUE(summary.skins.empty());
    EXPECT_EQ(summary.skin, -1);
    ASSERT_EQ(summary.animations.size(), 2u);
    EXPECT_DOUBLE_EQ(summary.animations[0].duration, 1.25);
    EXPECT_NEAR(summary.animations[1].duration, 3.708329916000366, 1e-12);
}
