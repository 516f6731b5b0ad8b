// The glTF writer, read back with tinygltf and played by this test's own
// LINEAR sampler (no reader of the product's): every node's world position at
// every frame equals the model's, within 1e-5 of the figure's size, for real
// and generated BVH files and the .skel models; times between frames
// interpolate as the model's setTime does; the skin binds the rest pose; the
// figure's every vertex lies on its joint's sphere or its bone's cylinder,
// weighted 1 to the joint it moves with; and the errors.
#include "skeleton/formats/GltfExport.h"

#include <tiny_gltf.h>

#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/norm.hpp>

#include "TestUtil.h"
#include "skeleton/analysis/ClipPositions.h"
#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/Export.h"
#include "skeleton/formats/GltfFile.h"
#include "skeleton/model/Bounds.h"
#include "skeleton/model/SkeletalModel.h"

using skel::ExportMotion;
using skel::GltfContainer;

namespace {

const char* const kTiny =
    "HIERARCHY\nROOT Hips\n{\n OFFSET 1 2 3\n CHANNELS 6 Xposition Yposition Zposition "
    "Zrotation Xrotation Yrotation\n JOINT Chest\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation "
    "Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 5 0\n  }\n }\n}\nMOTION\nFrames: 3\nFrame "
    "Time: 0.5\n0 0 0 0 0 0 0 0 0\n1 2 3 10 20 30 40 50 60\n2 4 6 20 40 60 170 0 0\n";

// The asset as bytes, then read back by tinygltf.
tinygltf::Model readBack(const SkeletalModel& model, ExportMotion motion = ExportMotion::kAsLoaded,
                         GltfContainer container = GltfContainer::kBinary) {
    std::string bytes;
    skel::Diagnostic diag;
    EXPECT_TRUE(skel::formatGltf(model, motion, container, "out.glb", bytes, diag)) << diag.str();
    tinygltf::TinyGLTF loader;
    tinygltf::Model gltf;
    std::string err;
    std::string warn;
    const bool ok =
        container == GltfContainer::kBinary
            ? loader.LoadBinaryFromMemory(&gltf, &err, &warn,
                                          reinterpret_cast<const unsigned char*>(bytes.data()),
                                          static_cast<unsigned>(bytes.size()))
            : loader.LoadASCIIFromString(&gltf, &err, &warn, bytes.data(),
                                         static_cast<unsigned>(bytes.size()), "");
    EXPECT_TRUE(ok) << err;
    EXPECT_EQ(warn, "");
    return gltf;
}

// Accessor `index`'s floats (tightly packed, as the writer makes them).
template <typename T = float>
std::vector<T> values(const tinygltf::Model& m, int index) {
    const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(index));
    const tinygltf::BufferView& v = m.bufferViews.at(static_cast<std::size_t>(a.bufferView));
    const std::size_t n = a.count * static_cast<std::size_t>(tinygltf::GetNumComponentsInType(
                                        static_cast<std::uint32_t>(a.type)));
    std::vector<T> out(n);
    EXPECT_EQ(v.byteLength, n * sizeof(T));
    std::memcpy(out.data(), m.buffers.at(0).data.data() + v.byteOffset + a.byteOffset,
                n * sizeof(T));
    return out;
}

// glTF's LINEAR sampling of one channel at time t, clamped at the ends:
// translations lerp, rotations slerp (unit quaternions, the shorter arc).
glm::vec4 sample(const std::vector<float>& times, const std::vector<float>& out, int width,
                 double t) {
    const auto key = [&](std::size_t k) {
        glm::vec4 v(0.0f);
        for (int c = 0; c < width; ++c) {
            v[c] = out[k * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)];
        }
        return v;
    };
    if (t <= times.front()) {
        return key(0);
    }
    // The last key at or before t.
    const auto k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) -
                                            times.begin() - 1);
    if (k + 1 == times.size()) {
        return key(k);
    }
    const float alpha = static_cast<float>((t - times[k]) / (times[k + 1] - times[k]));
    const glm::vec4 a = key(k);
    const glm::vec4 b = key(k + 1);
    if (width == 3) {
        return a + (b - a) * alpha;
    }
    const glm::quat q =
        glm::slerp(glm::quat(a.w, a.x, a.y, a.z), glm::quat(b.w, b.x, b.y, b.z), alpha);
    return glm::vec4(q.x, q.y, q.z, q.w);
}

// Every node's world matrix at time t: its TRS with the animation's
// channels in place, parents' first.
std::vector<glm::dmat4> worldAt(const tinygltf::Model& m, double t) {
    std::vector<glm::dvec3> translation(m.nodes.size(), glm::dvec3(0.0));
    std::vector<glm::dquat> rotation(m.nodes.size(), glm::dquat(1.0, 0.0, 0.0, 0.0));
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
        const auto& tr = m.nodes[n].translation;
        if (!tr.empty()) {
            translation[n] = glm::dvec3(tr[0], tr[1], tr[2]);
        }
        EXPECT_TRUE(m.nodes[n].rotation.empty() && m.nodes[n].scale.empty() &&
                    m.nodes[n].matrix.empty());
    }
    for (const tinygltf::Animation& a : m.animations) {
        for (const tinygltf::AnimationChannel& c : a.channels) {
            const tinygltf::AnimationSampler& s =
                a.samplers.at(static_cast<std::size_t>(c.sampler));
            EXPECT_EQ(s.interpolation, "LINEAR");
            const bool rot = c.target_path == "rotation";
            const glm::vec4 v = sample(values(m, s.input), values(m, s.output), rot ? 4 : 3, t);
            const auto node = static_cast<std::size_t>(c.target_node);
            if (rot) {
                rotation[node] = glm::dquat(v.w, v.x, v.y, v.z);
            } else {
                translation[node] = glm::dvec3(v);
            }
        }
    }
    std::vector<int> parent(m.nodes.size(), -1);
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
        for (const int c : m.nodes[n].children) {
            EXPECT_GT(static_cast<std::size_t>(c), n) << "a child before its parent";
            parent[static_cast<std::size_t>(c)] = static_cast<int>(n);
        }
    }
    std::vector<glm::dmat4> world(m.nodes.size());
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
        const glm::dmat4 local =
            glm::translate(glm::dmat4(1.0), translation[n]) * glm::mat4_cast(rotation[n]);
        world[n] = parent[n] < 0 ? local : world[static_cast<std::size_t>(parent[n])] * local;
    }
    return world;
}

// The model's joints depth-first, children in file order: node k is joint
// order[k].
void preOrder(const Joint* j, std::vector<int>& order) {
    order.push_back(j->index);
    for (const Joint* c : j->children) {
        preOrder(c, order);
    }
}

float sizeOf(const SkeletalModel& model) {
    const glm::vec3 s = skel::clipBounds(model).size();
    return std::max({s.x, s.y, s.z, 1e-3f});
}

// Each frame's joint positions (file order): the clip's, or the current pose
// as the only frame of a model without one.
std::vector<std::vector<glm::vec3>> expectedFrames(SkeletalModel& model) {
    std::vector<std::vector<glm::vec3>> frames;
    if (model.clip().empty()) {
        frames.emplace_back();
        for (const glm::mat4& m : model.jointMatList) {
            frames.back().emplace_back(m[3]);
        }
        return frames;
    }
    const skel::ClipPositions ours = skel::samplePositions(model);
    for (int f = 0; f < ours.frames; ++f) {
        const auto first = ours.world.begin() + static_cast<std::ptrdiff_t>(f) * ours.joints;
        frames.emplace_back(first, first + ours.joints);
    }
    return frames;
}

// Node world positions at every frame equal the model's.
void expectSameMotion(SkeletalModel& model, const std::string& what) {
    const tinygltf::Model gltf = readBack(model);
    std::vector<int> order;
    preOrder(model.rootJoint(), order);
    ASSERT_EQ(gltf.nodes.size(), model.jointCount() + 1) << what;
    for (std::size_t k = 0; k < order.size(); ++k) {
        ASSERT_EQ(gltf.nodes[k].name, model.jointName(order[k])) << what;
    }
    const double tolerance = 1e-5 * sizeOf(model);
    const double frameTime = model.clip().frameTime;
    const std::vector<std::vector<glm::vec3>> ours = expectedFrames(model);
    const std::vector<float> times = values(gltf, gltf.animations.at(0).samplers.at(0).input);
    ASSERT_EQ(times.size(), ours.size()) << what;
    for (std::size_t f = 0; f < ours.size(); ++f) {
        EXPECT_EQ(times[f], static_cast<float>(static_cast<double>(f) * frameTime)) << what;
        const std::vector<glm::dmat4> world = worldAt(gltf, times[f]);
        for (std::size_t k = 0; k < order.size(); ++k) {
            const glm::dvec3 theirs(world[k][3]);
            const glm::dvec3 mine(ours[f][static_cast<std::size_t>(order[k])]);
            ASSERT_LE(glm::length(theirs - mine), tolerance)
                << what << " frame " << f << " joint " << model.jointName(order[k]);
        }
    }
}

}  // namespace

TEST(GltfExport, EveryFrameOfEveryTestFilePlaysBackTheSame) {
    for (const char* name :
         {"cmu_01_01_zyx.bvh", "mixamo_colon_names_zyx.bvh", "mocapbank_crlf_zxy.bvh",
          "pfnn_rest_crlf_zyx.bvh", "pymo_walk_xyz_rootoffset.bvh", "sinusoidal_tiny_xyz.bvh",
          "walk01_zxy.bvh", skeltest::kGeneratedBow}) {
        SkeletalModel model;
        skel::Diagnostic diag;
        ASSERT_TRUE(model.loadSkeleton(skeltest::bvhPath(name).c_str(), &diag)) << diag.str();
        expectSameMotion(model, name);
    }
}

TEST(GltfExport, PosedSkelModelsPlayBackTheSame) {
    const std::pair<const char*, const char*> cases[] = {
        {"human.skel", "poses/human-wave.pose"},
        {"hand.skel", "poses/hand-fist.pose"},
        {"quadruped.skel", "poses/quadruped-sit.pose"},
        {"snake.skel", "poses/snake-coil.pose"}};
    for (const auto& [name, pose] : cases) {
        SkeletalModel model;
        ASSERT_TRUE(model.loadSkeleton(skeltest::dataPath(name).c_str()));
        ASSERT_TRUE(model.loadPose(skeltest::dataPath(pose).c_str()));
        expectSameMotion(model, name);
    }
}

// The tiny clip by hand: times 0, 0.5, 1; the root's translation is its
// position channels (replacing the OFFSET), the Chest's rotation
// Rz(Z) Rx(X) Ry(Y) as a quaternion; the End Site has no channel.
TEST(GltfExport, TheTinyClipKeysByHand) {
    SkeletalModel model;
    ASSERT_TRUE(model.loadSkeletonFromText(kTiny, "tiny.bvh"));
    const tinygltf::Model m = readBack(model);
    ASSERT_EQ(m.nodes.size(), 4u);
    EXPECT_EQ(m.nodes[0].name, "Hips");
    EXPECT_EQ(m.nodes[0].translation, (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(m.nodes[1].translation, (std::vector<double>{0, 10, 0}));
    EXPECT_EQ(m.nodes[0].children, std::vector<int>{1});
    EXPECT_EQ(m.nodes[3].name, "figure");
    EXPECT_EQ(m.scenes.at(0).nodes, (std::vector<int>{0, 3}));
    ASSERT_EQ(m.animations.size(), 1u);
    const tinygltf::Animation& a = m.animations[0];
    // Hips: translation and rotation; Chest: rotation; the End Site: none.
    ASSERT_EQ(a.channels.size(), 3u);
    const auto channel = [&](int node, const std::string& path) -> std::vector<float> {
        for (const auto& c : a.channels) {
            if (c.target_node == node && c.target_path == path) {
                const auto& sampler = a.samplers.at(static_cast<std::size_t>(c.sampler));
                EXPECT_EQ(values(m, sampler.input), (std::vector<float>{0.0f, 0.5f, 1.0f}));
                return values(m, sampler.output);
            }
        }
        ADD_FAILURE() << "no " << path << " channel for node " << node;
        return {};
    };
    EXPECT_EQ(channel(0, "translation"), (std::vector<float>{0, 0, 0, 1, 2, 3, 2, 4, 6}));
    const std::vector<float> chest = channel(1, "rotation");
    ASSERT_EQ(chest.size(), 12u);
    const auto axis = [](float degrees, const glm::vec3& u) {
        return glm::angleAxis(glm::radians(degrees), u);
    };
    const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    const glm::quat expected[] = {glm::quat(1, 0, 0, 0), axis(40, z) * axis(50, x) * axis(60, y),
                                  axis(170, z)};
    for (int f = 0; f < 3; ++f) {
        const glm::quat q(chest[4 * f + 3], chest[4 * f], chest[4 * f + 1], chest[4 * f + 2]);
        EXPECT_NEAR(std::abs(glm::dot(q, expected[f])), 1.0f, 1e-6f) << "frame " << f;
    }
}

// Keys on the same side as the one before: a turn past 180 degrees (Z 170 to
// 190 = -170) stays continuous, so slerp takes the short way, as the model's
// setTime does; between frames the two agree too.
TEST(GltfExport, QuaternionKeysStayOnOneSideAndTimesBetweenFramesAgree) {
    const std::string turn =
        "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n "
        "End Site\n {\n  OFFSET 1 0 0\n }\n}\nMOTION\nFrames: 4\nFrame Time: 0.25\n0 0 0\n170 "
        "0 0\n190 0 0\n350 10 0\n";
    for (const std::string& text :
         {turn, skeltest::readAll(skeltest::bvhPath("cmu_01_01_zyx.bvh"))}) {
        SkeletalModel model;
        ASSERT_TRUE(model.loadSkeletonFromText(text, "clip.bvh"));
        const tinygltf::Model m = readBack(model);
        for (const auto& c : m.animations.at(0).channels) {
            if (c.target_path != "rotation") {
                continue;
            }
            const std::vector<float> q = values(m, m.animations[0].samplers[c.sampler].output);
            for (std::size_t k = 4; k < q.size(); k += 4) {
                const float dot = q[k] * q[k - 4] + q[k + 1] * q[k - 3] + q[k + 2] * q[k - 2] +
                                  q[k + 3] * q[k - 1];
                ASSERT_GE(dot, 0.0f) << "node " << c.target_node << " key " << k / 4;
            }
        }
        std::vector<int> order;
        preOrder(model.rootJoint(), order);
        const double tolerance = 1e-5 * sizeOf(model);
        for (const double t : {0.1, 0.3, 0.4, 0.6, 1.2345, 17.001}) {
            model.setTime(t);
            const std::vector<glm::dmat4> world = worldAt(m, t);
            for (std::size_t k = 0; k < order.size(); ++k) {
                const glm::dvec3 mine(model.jointMatList[static_cast<std::size_t>(order[k])][3]);
                EXPECT_LE(glm::length(glm::dvec3(world[k][3]) - mine), tolerance)
                    << "t " << t << " joint " << order[k];
            }
        }
    }
}

// The skin: every joint, rooted at node 0, its inverse bind matrices those of
// the rest pose; the figure: every vertex on its joint's sphere or on the
// cylinder of a bone from its joint, weighted 1 to that joint, unit normals,
// the assignment's colour.
TEST(GltfExport, TheSkinBindsTheRestPoseAndTheFigureHangsOnIt) {
    for (const std::string& path :
         {skeltest::bvhPath("cmu_01_01_zyx.bvh"), skeltest::dataPath("hand.skel")}) {
        SkeletalModel model;
        ASSERT_TRUE(model.loadSkeleton(path.c_str()));
        const tinygltf::Model m = readBack(model);
        const std::size_t n = model.jointCount();
        ASSERT_EQ(m.skins.size(), 1u);
        const tinygltf::Skin& skin = m.skins[0];
        EXPECT_EQ(skin.skeleton, 0);
        const double eps = 1e-5 * sizeOf(model);
        ASSERT_EQ(skin.joints.size(), n);
        // Rest: no animation, every node at its own TRS.
        tinygltf::Model rest = m;
        rest.animations.clear();
        const std::vector<glm::dmat4> world = worldAt(rest, 0.0);
        const std::vector<float> ibm = values(m, skin.inverseBindMatrices);
        std::vector<glm::dvec3> at(n);
        for (std::size_t k = 0; k < n; ++k) {
            EXPECT_EQ(skin.joints[k], static_cast<int>(k));
            glm::mat4 inverse;
            std::memcpy(&inverse[0][0], ibm.data() + 16 * k, sizeof inverse);
            const glm::dmat4 product = world[k] * glm::dmat4(inverse);
            for (int c = 0; c < 4; ++c) {
                for (int r = 0; r < 4; ++r) {
                    EXPECT_NEAR(product[c][r], c == r ? 1.0 : 0.0, eps);
                }
            }
            at[k] = glm::dvec3(world[k][3]);
        }
        const tinygltf::Primitive& p = m.meshes.at(0).primitives.at(0);
        const std::vector<float> pos = values(m, p.attributes.at("POSITION"));
        const std::vector<float> normal = values(m, p.attributes.at("NORMAL"));
        const auto joints = values<std::uint16_t>(m, p.attributes.at("JOINTS_0"));
        const std::vector<float> weights = values(m, p.attributes.at("WEIGHTS_0"));
        const std::size_t vertices = pos.size() / 3;
        const glm::vec3 box = skel::clipBounds(model, 0).size();
        const double jointRadius = std::max({box.x, box.y, box.z}) * 0.02 / 0.84;
        std::size_t bones = 0;  // Of nonzero length: a cylinder each.
        for (std::size_t k = 1; k < n; ++k) {
            bones +=
                glm::length(m.nodes[k].translation.empty()
                                ? glm::dvec3(0.0)
                                : glm::dvec3(m.nodes[k].translation[0], m.nodes[k].translation[1],
                                             m.nodes[k].translation[2])) > 0.0;
        }
        EXPECT_EQ(vertices, n * (9 * 17) + bones * (4 * 12 + 6)) << path;
        const std::vector<int> parents = [&] {
            std::vector<int> out;
            for (const auto& node : m.nodes) {
                (void)node;
                out.push_back(-1);
            }
            for (std::size_t k = 0; k < m.nodes.size(); ++k) {
                for (const int c : m.nodes[k].children) {
                    out[static_cast<std::size_t>(c)] = static_cast<int>(k);
                }
            }
            return out;
        }();
        for (std::size_t v = 0; v < vertices; ++v) {
            ASSERT_EQ(glm::vec4(weights[4 * v], weights[4 * v + 1], weights[4 * v + 2],
                                weights[4 * v + 3]),
                      glm::vec4(1, 0, 0, 0));
            ASSERT_EQ(joints[4 * v + 1] + joints[4 * v + 2] + joints[4 * v + 3], 0);
            const std::size_t j = joints[4 * v];
            ASSERT_LT(j, n);
            const glm::dvec3 p3(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]);
            EXPECT_NEAR(glm::length(glm::vec3(normal[3 * v], normal[3 * v + 1], normal[3 * v + 2])),
                        1.0f, 1e-6f);
            bool onShape = std::abs(glm::length(p3 - at[j]) - jointRadius) < eps;
            // Or on a bone from j to a child c: within half the joint
            // radius of the segment, between its ends.
            for (std::size_t c = 0; c < n && !onShape; ++c) {
                if (parents[c] != static_cast<int>(j)) {
                    continue;
                }
                const glm::dvec3 d = at[c] - at[j];
                const double along = glm::dot(p3 - at[j], d) / glm::length(d);
                const double r = glm::length(p3 - (at[j] + along / glm::length(d) * d));
                onShape =
                    along > -eps && along < glm::length(d) + eps && r < jointRadius * 0.5 + eps;
            }
            ASSERT_TRUE(onShape) << path << " vertex " << v << " of joint " << j;
        }
        const auto& colour = m.materials.at(0).pbrMetallicRoughness.baseColorFactor;
        EXPECT_EQ(colour, (std::vector<double>{0.6, 1.0, 0.6, 1.0})) << path;
        EXPECT_EQ(m.nodes.back().skin, 0);
        EXPECT_EQ(m.nodes.back().mesh, 0);
    }
}

// A .gltf holds the same asset as a .glb, its buffer as a data URI.
TEST(GltfExport, TheTextFormHoldsTheSameAsset) {
    SkeletalModel model;
    ASSERT_TRUE(model.loadSkeleton(skeltest::bvhPath("walk01_zxy.bvh").c_str()));
    const tinygltf::Model glb = readBack(model);
    const tinygltf::Model gltf = readBack(model, ExportMotion::kAsLoaded, GltfContainer::kText);
    EXPECT_EQ(gltf.buffers.at(0).uri.rfind("data:application/octet-stream;base64,", 0), 0u);
    EXPECT_EQ(gltf.buffers.at(0).data, glb.buffers.at(0).data);
    EXPECT_EQ(gltf.nodes, glb.nodes);
    EXPECT_EQ(gltf.accessors, glb.accessors);
    EXPECT_EQ(gltf.animations, glb.animations);
}

// One frame of the current pose: one key a sampler, the pose's positions.
TEST(GltfExport, TheCurrentPoseIsOneKey) {
    SkeletalModel model;
    ASSERT_TRUE(model.loadSkeleton(skeltest::bvhPath("cmu_01_01_zyx.bvh").c_str()));
    ASSERT_TRUE(model.setFrame(1234));
    const tinygltf::Model m = readBack(model, ExportMotion::kCurrentPose);
    std::vector<int> order;
    preOrder(model.rootJoint(), order);
    const std::vector<glm::dmat4> world = worldAt(m, 0.0);
    const double tolerance = 1e-5 * sizeOf(model);
    ASSERT_EQ(m.animations.size(), 1u);
    for (const auto& sampler : m.animations[0].samplers) {
        EXPECT_EQ(m.accessors.at(static_cast<std::size_t>(sampler.input)).count, 1u);
        EXPECT_EQ(m.accessors.at(static_cast<std::size_t>(sampler.output)).count, 1u);
    }
    for (std::size_t k = 0; k < order.size(); ++k) {
        const glm::dvec3 mine(model.jointMatList[static_cast<std::size_t>(order[k])][3]);
        EXPECT_LE(glm::length(glm::dvec3(world[k][3]) - mine), tolerance) << k;
    }
}

TEST(GltfExport, WhatCannotBeWrittenIsRefused) {
    std::string out = "untouched";
    skel::Diagnostic diag;
    SkeletalModel empty;
    EXPECT_FALSE(skel::formatGltf(empty, ExportMotion::kAsLoaded, GltfContainer::kBinary, "o.glb",
                                  out, diag));
    EXPECT_EQ(diag.str(), "o.glb: error: the skeleton has no joints to write as glTF");
    EXPECT_EQ(out, "untouched");

    SkeletalModel bad;
    std::string text = kTiny;
    text.replace(text.find("Chest"), 5, "Ch\xffst");
    ASSERT_TRUE(bad.loadSkeletonFromText(text, "bad.bvh"));
    EXPECT_FALSE(
        skel::formatGltf(bad, ExportMotion::kAsLoaded, GltfContainer::kText, "o.gltf", out, diag));
    EXPECT_EQ(diag.str(), "o.gltf: error: joint 1's name is not UTF-8, which glTF's JSON needs");
    EXPECT_EQ(out, "untouched");

    // A star of 65,537 joints: more than JOINTS_0 can index.
    std::string star = "0 0 0 -1\n";
    for (std::size_t k = 1; k <= skel::kMaxGltfJoints; ++k) {
        star += "1 0 0 0\n";
    }
    SkeletalModel wide;
    ASSERT_TRUE(wide.loadSkeletonFromText(star, "star.skel"));
    EXPECT_FALSE(skel::formatGltf(wide, ExportMotion::kAsLoaded, GltfContainer::kBinary, "o.glb",
                                  out, diag));
    EXPECT_EQ(diag.str(),
              "o.glb: error: the skeleton has 65537 joints, more than glTF's JOINTS_0 can skin "
              "(65536)");
    EXPECT_EQ(out, "untouched");
}

namespace {

// `bytes` (a .glb) through the product's glTF reader, as a model.
bool readGltf(const std::string& bytes, SkeletalModel& out) {
    skel::SkelData data;
    skel::Clip clip;
    skel::Diagnostic diag;
    if (!skel::parseGltf(bytes, "out.glb", "", skel::GltfOptions{}, data, clip, diag) ||
        !out.loadSkeletonData(std::move(data), std::move(clip), "out.glb", &diag)) {
        ADD_FAILURE() << diag.str();
        return false;
    }
    return true;
}

std::string glbOf(const SkeletalModel& model) {
    std::string bytes;
    skel::Diagnostic diag;
    EXPECT_TRUE(skel::formatGltf(model, ExportMotion::kAsLoaded, GltfContainer::kBinary, "out.glb",
                                 bytes, diag))
        << diag.str();
    return bytes;
}

// Each joint's name and its parent's name, in the model's order.
std::vector<std::pair<std::string, std::string>> hierarchy(const SkeletalModel& m) {
    std::vector<std::pair<std::string, std::string>> out;
    for (std::size_t j = 0; j < m.jointCount(); ++j) {
        const int p = m.parent(static_cast<int>(j));
        out.emplace_back(m.jointName(static_cast<int>(j)), p < 0 ? "" : m.jointName(p));
    }
    return out;
}

}  // namespace

// BVH -> glTF -> the product's reader: the same world positions at every
// frame, within 1e-5 of the figure's size (quaternions and floats between);
// and glTF -> BVH -> glTF keeps every name and the hierarchy.
TEST(GltfExport, TheReaderPlaysBackWhatTheWriterWroteAndBvhKeepsItsShape) {
    for (const char* name : {"cmu_01_01_zyx.bvh", "mixamo_colon_names_zyx.bvh", "walk01_zxy.bvh",
                             "sinusoidal_tiny_xyz.bvh"}) {
        SkeletalModel bvh;
        ASSERT_TRUE(bvh.loadSkeleton(skeltest::bvhPath(name).c_str()));
        SkeletalModel gltf;
        ASSERT_TRUE(readGltf(glbOf(bvh), gltf)) << name;
        ASSERT_EQ(gltf.jointCount(), bvh.jointCount()) << name;
        ASSERT_EQ(gltf.clip().frameCount, bvh.clip().frameCount) << name;
        std::vector<int> same(bvh.jointCount());
        for (std::size_t j = 0; j < bvh.jointCount(); ++j) {
            same[j] = gltf.findJoint(bvh.jointName(static_cast<int>(j)));
            ASSERT_GE(same[j], 0) << name << ": " << bvh.jointName(static_cast<int>(j));
        }
        const double tolerance = 1e-5 * sizeOf(bvh);
        const std::vector<std::vector<glm::vec3>> ours = expectedFrames(bvh);
        for (int f = 0; f < gltf.clip().frameCount; ++f) {
            gltf.setFrame(f);
            for (std::size_t j = 0; j < bvh.jointCount(); ++j) {
                const glm::dvec3 theirs(gltf.jointMatList[static_cast<std::size_t>(same[j])][3]);
                ASSERT_LE(glm::length(theirs - glm::dvec3(ours[static_cast<std::size_t>(f)][j])),
                          tolerance)
                    << name << " frame " << f << " joint " << bvh.jointName(static_cast<int>(j));
            }
        }

        skel::SkelData data;
        skel::Clip clip;
        skel::exportRecords(gltf, ExportMotion::kAsLoaded, data, clip);
        SkeletalModel viaBvh;
        ASSERT_TRUE(viaBvh.loadSkeletonFromText(skel::formatBvh(data, clip), "via.bvh")) << name;
        SkeletalModel again;
        ASSERT_TRUE(readGltf(glbOf(viaBvh), again)) << name;
        EXPECT_EQ(hierarchy(again), hierarchy(gltf)) << name;
    }
}
