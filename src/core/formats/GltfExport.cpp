#include "skeleton/formats/GltfExport.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <streambuf>

#include "skeleton/model/Bounds.h"
#include "skeleton/model/Shapes.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel {

namespace {

// The assignment's human is 0.84 units tall and drawn with joints of radius
// 0.02 (render::Style, render::fitToAssignmentFigure): a figure of any size
// gets spheres of that share of it, and bones of half their radius
// (kBoneRadius).
constexpr float kJointShare = 0.02f / 0.84f;
constexpr float kBoneShare = kBoneRadius / 0.84f;
// The figure's detail: enough for a smooth look in a viewer, little enough
// that a 38-joint figure stays about 8,000 vertices.
constexpr int kSphereSlices = 16;
constexpr int kSphereStacks = 8;
constexpr int kCylinderSlices = 12;

int components(int type) {
    switch (type) {
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        case TINYGLTF_TYPE_MAT4:
            return 16;
        default:
            return 1;
    }
}

// The asset's one buffer, filled as accessors are added: each accessor has a
// view of its own, starting on a 4-byte boundary.
class Assembler {
  public:
    explicit Assembler(tinygltf::Model& model) : m_model(model) { m_model.buffers.emplace_back(); }

    void reserve(std::size_t bytes) { m_model.buffers[0].data.reserve(bytes); }
    std::size_t size() const { return m_model.buffers[0].data.size(); }

    // `count` elements of `type` (TINYGLTF_TYPE_*) of T, copied from `data`;
    // `target` is the view's (0 for none). Returns the accessor's index.
    template <typename T>
    int add(const std::vector<T>& data, int componentType, int type, int target = 0) {
        std::vector<unsigned char>& bytes = m_model.buffers[0].data;
        bytes.resize((bytes.size() + 3) / 4 * 4, 0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = bytes.size();
        view.byteLength = data.size() * sizeof(T);
        view.target = target;
        const auto* first = reinterpret_cast<const unsigned char*>(data.data());
        bytes.insert(bytes.end(), first, first + view.byteLength);
        m_model.bufferViews.push_back(view);

        tinygltf::Accessor accessor;
        accessor.bufferView = static_cast<int>(m_model.bufferViews.size()) - 1;
        accessor.componentType = componentType;
        accessor.type = type;
        accessor.count = data.size() / static_cast<std::size_t>(components(type));
        m_model.accessors.push_back(accessor);
        return static_cast<int>(m_model.accessors.size()) - 1;
    }

    // Sets an accessor's min and max to the bounds of its floats.
    void bound(int accessor, const std::vector<float>& data) {
        tinygltf::Accessor& a = m_model.accessors[static_cast<std::size_t>(accessor)];
        const std::size_t n = static_cast<std::size_t>(components(a.type));
        a.minValues.assign(n, std::numeric_limits<double>::infinity());
        a.maxValues.assign(n, -std::numeric_limits<double>::infinity());
        for (std::size_t i = 0; i < data.size(); ++i) {
            a.minValues[i % n] = std::min(a.minValues[i % n], static_cast<double>(data[i]));
            a.maxValues[i % n] = std::max(a.maxValues[i % n], static_cast<double>(data[i]));
        }
    }

  private:
    tinygltf::Model& m_model;
};

// Each record joint's world position at rest (no rotation, offsets only):
// the records list parents before children.
std::vector<glm::vec3> restWorld(const SkelData& data) {
    std::vector<glm::vec3> world(data.size());
    for (std::size_t k = 0; k < data.size(); ++k) {
        const int p = data.parents[k];
        world[k] = (p < 0 ? glm::vec3(0.0f) : world[static_cast<std::size_t>(p)]) + data.offsets[k];
    }
    return world;
}

// Nodes 0 .. n-1: the joints, named, at their rest offsets.
void addJointNodes(const SkelData& data, tinygltf::Model& model) {
    const ChildTable table(data.parents);
    model.nodes.resize(data.size());
    for (std::size_t k = 0; k < data.size(); ++k) {
        tinygltf::Node& node = model.nodes[k];
        node.name = data.names[k];
        const glm::vec3& t = data.offsets[k];
        node.translation = {t.x, t.y, t.z};
        const ChildTable::Row row = table.children(static_cast<int>(k));
        node.children.assign(row.begin(), row.end());
    }
}

void addChannel(tinygltf::Animation& animation, int input, int output, int node, const char* path) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = output;
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = path;
    animation.channels.push_back(channel);
}

// The motion: per joint with channels, its translations and rotations in
// every frame, keyed at frame * frameTime.
void addMotion(const SkelData& data, const Clip& clip, Assembler& out, tinygltf::Model& model) {
    if (clip.frameCount < 1) {
        return;
    }
    std::vector<float> times(static_cast<std::size_t>(clip.frameCount));
    for (int f = 0; f < clip.frameCount; ++f) {
        times[static_cast<std::size_t>(f)] = static_cast<float>(f * clip.frameTime);
    }
    tinygltf::Animation animation;
    animation.name = "motion";
    int input = -1;
    std::vector<float> translations;
    std::vector<float> rotations;
    int first = 0;  // Where joint k's values start within a frame.
    for (std::size_t k = 0; k < data.size(); first += data.channels[k].count, ++k) {
        const ChannelList& channels = data.channels[k];
        if (channels.count == 0) {
            continue;
        }
        if (input < 0) {
            input = out.add(times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR);
            out.bound(input, times);
        }
        translations.clear();
        rotations.clear();
        glm::quat previous(1.0f, 0.0f, 0.0f, 0.0f);
        for (int f = 0; f < clip.frameCount; ++f) {
            glm::vec3 t = data.offsets[k];
            glm::vec3 degrees(0.0f);
            readChannelValues(channels, clip.frame(f) + first, t, degrees);
            translations.insert(translations.end(), {t.x, t.y, t.z});
            glm::quat q = glm::normalize(glm::quat_cast(rotationDegrees(channels, degrees)));
            if (glm::dot(q, previous) < 0.0f) {
                q = -q;
            }
            previous = q;
            rotations.insert(rotations.end(), {q.x, q.y, q.z, q.w});
        }
        const int node = static_cast<int>(k);
        if (channels.hasPosition()) {
            addChannel(animation, input,
                       out.add(translations, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3),
                       node, "translation");
        }
        if (channels.hasRotation()) {
            addChannel(animation, input,
                       out.add(rotations, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4), node,
                       "rotation");
        }
    }
    if (!animation.channels.empty()) {
        model.animations.push_back(std::move(animation));
    }
}

// The skin over every joint node, bound at rest.
void addSkin(const std::vector<glm::vec3>& rest, Assembler& out, tinygltf::Model& model) {
    std::vector<float> inverseBind;
    inverseBind.reserve(16 * rest.size());
    tinygltf::Skin skin;
    skin.name = "skeleton";
    skin.skeleton = 0;
    for (std::size_t k = 0; k < rest.size(); ++k) {
        const glm::mat4 m = glm::translate(glm::mat4(1.0f), -rest[k]);
        const float* v = &m[0][0];
        inverseBind.insert(inverseBind.end(), v, v + 16);
        skin.joints.push_back(static_cast<int>(k));
    }
    skin.inverseBindMatrices =
        out.add(inverseBind, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4);
    model.skins.push_back(std::move(skin));
}

// The figure's vertex attributes and triangles as they are appended.
struct FigureArrays {
    std::vector<float> positions;
    std::vector<float> normals;
    std::vector<std::uint16_t> joints;
    std::vector<float> weights;
    std::vector<std::uint32_t> indices;

    // `piece` placed by `place`, every vertex weighted 1 to `joint`.
    void append(const MeshData& piece, const glm::mat4& place, int joint) {
        const auto base = static_cast<std::uint32_t>(positions.size() / 3);
        // `place` scales along orthogonal axes (a sphere's radius; a bone's
        // radius across and length along): normals turn with its unit axes.
        const glm::mat3 normalMatrix(glm::normalize(glm::vec3(place[0])),
                                     glm::normalize(glm::vec3(place[1])),
                                     glm::normalize(glm::vec3(place[2])));
        for (const MeshVertex& v : piece.vertices) {
            const glm::vec3 p(place * glm::vec4(v.position, 1.0f));
            const glm::vec3 n = glm::normalize(normalMatrix * v.normal);
            positions.insert(positions.end(), {p.x, p.y, p.z});
            normals.insert(normals.end(), {n.x, n.y, n.z});
            joints.insert(joints.end(), {static_cast<std::uint16_t>(joint), 0, 0, 0});
            weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
        }
        for (const std::uint32_t i : piece.indices) {
            indices.push_back(base + i);
        }
    }
};

// The mesh of spheres and cylinders at rest, its material and its node.
void addFigure(const SkelData& data, const std::vector<glm::vec3>& rest, float size, Assembler& out,
               tinygltf::Model& model) {
    const MeshData sphere = makeSphere(kSphereSlices, kSphereStacks);
    const MeshData cylinder = makeCylinder(kCylinderSlices);
    const float jointRadius = kJointShare * size;
    const float widen = kBoneShare * size / kBoneRadius;  // boneLocalMatrix's radius to ours.
    FigureArrays figure;
    for (std::size_t k = 0; k < data.size(); ++k) {
        const glm::mat4 place =
            glm::scale(glm::translate(glm::mat4(1.0f), rest[k]), glm::vec3(jointRadius));
        figure.append(sphere, place, static_cast<int>(k));
    }
    for (std::size_t k = 0; k < data.size(); ++k) {
        const int parent = data.parents[k];
        if (parent < 0 || !(glm::length(data.offsets[k]) > 0.0f)) {
            continue;
        }
        glm::mat4 place = glm::translate(glm::mat4(1.0f), rest[static_cast<std::size_t>(parent)]) *
                          boneLocalMatrix(data.offsets[k]);
        place[0] *= widen;
        place[1] *= widen;
        figure.append(cylinder, place, parent);
    }
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = 0;
    constexpr int kVertices = TINYGLTF_TARGET_ARRAY_BUFFER;
    constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
    const int position = out.add(figure.positions, kFloat, TINYGLTF_TYPE_VEC3, kVertices);
    out.bound(position, figure.positions);
    primitive.attributes["POSITION"] = position;
    primitive.attributes["NORMAL"] = out.add(figure.normals, kFloat, TINYGLTF_TYPE_VEC3, kVertices);
    primitive.attributes["JOINTS_0"] = out.add(
        figure.joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, kVertices);
    primitive.attributes["WEIGHTS_0"] =
        out.add(figure.weights, kFloat, TINYGLTF_TYPE_VEC4, kVertices);
    primitive.indices = out.add(figure.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    tinygltf::Mesh mesh;
    mesh.name = "figure";
    mesh.primitives.push_back(std::move(primitive));
    model.meshes.push_back(std::move(mesh));

    tinygltf::Material material;
    material.name = "skeleton";
    material.pbrMetallicRoughness.baseColorFactor = {0.6, 1.0, 0.6, 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.6;
    model.materials.push_back(std::move(material));

    tinygltf::Node node;
    node.name = "figure";
    node.mesh = 0;
    node.skin = 0;
    model.nodes.push_back(std::move(node));
}

// A stream that appends to a string reserved for the whole asset, so that
// tinygltf's output is written once, not grown and then copied out.
class StringSink : public std::streambuf {
  public:
    explicit StringSink(std::string& out) : m_out(out) {}

  protected:
    int_type overflow(int_type c) override {
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            m_out.push_back(traits_type::to_char_type(c));
        }
        return traits_type::not_eof(c);
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override {
        m_out.append(s, static_cast<std::size_t>(n));
        return n;
    }

  private:
    std::string& m_out;
};

// The first joint whose name JSON cannot hold (not UTF-8), or -1.
int badName(const SkelData& data) {
    for (std::size_t k = 0; k < data.size(); ++k) {
        try {
            (void)nlohmann::json(data.names[k]).dump();
        } catch (const nlohmann::json::exception&) {
            return static_cast<int>(k);
        }
    }
    return -1;
}

// The figure's size as the renderer measures it (render::fitFor): the largest
// side of its box in the clip's first frame; 1 for a single point.
float figureSize(const SkeletalModel& model) {
    const glm::vec3 box = clipBounds(model, 0).size();
    const float size = std::max({box.x, box.y, box.z});
    return size > 0.0f && std::isfinite(size) ? size : 1.0f;
}

}  // namespace

bool formatGltf(const SkeletalModel& model, ExportMotion motion, GltfContainer container,
                const std::string& name, std::string& out, Diagnostic& diag) {
    if (model.empty()) {
        return fail(&diag, name, 0, "the skeleton has no joints to write as glTF");
    }
    if (model.jointCount() > kMaxGltfJoints) {
        return fail(&diag, name, 0,
                    "the skeleton has " + counted(model.jointCount(), "joint") +
                        ", more than glTF's JOINTS_0 can skin (" + std::to_string(kMaxGltfJoints) +
                        ")");
    }
    SkelData data;
    Clip clip;
    exportRecords(model, motion, data, clip);
    if (const int bad = badName(data); bad >= 0) {
        return fail(
            &diag, name, 0,
            "joint " + std::to_string(bad) + "'s name is not UTF-8, which glTF's JSON needs");
    }
    tinygltf::Model gltf;
    gltf.asset.version = "2.0";
    gltf.asset.generator = "Hierarchical Skeleton (skeleton-cli convert)";
    Assembler assembler(gltf);
    const std::size_t perFrame = static_cast<std::size_t>(clip.channelCount) * 6;
    assembler.reserve(static_cast<std::size_t>(clip.frameCount) * perFrame + data.size() * 14'000);
    const std::vector<glm::vec3> rest = restWorld(data);
    addJointNodes(data, gltf);
    addMotion(data, clip, assembler, gltf);
    addSkin(rest, assembler, gltf);
    addFigure(data, rest, figureSize(model), assembler, gltf);
    tinygltf::Scene scene;
    scene.nodes = {0, static_cast<int>(gltf.nodes.size()) - 1};
    gltf.scenes.push_back(std::move(scene));
    gltf.defaultScene = 0;

    std::string bytes;
    const bool binary = container == GltfContainer::kBinary;
    // The JSON is small beside the buffer, which base64 makes 4/3 as long.
    bytes.reserve((binary ? assembler.size() : assembler.size() / 3 * 4) + 64 * 1024 +
                  gltf.accessors.size() * 256);
    StringSink sink(bytes);
    std::ostream stream(&sink);
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&gltf, stream, !binary, binary) ||
        (binary && bytes.size() > std::numeric_limits<std::uint32_t>::max())) {
        return fail(&diag, name, 0, "the glTF asset is larger than a GLB's 4 GiB");
    }
    out = std::move(bytes);
    return true;
}

}  // namespace skel
