#include "skeleton/formats/GltfFile.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <utility>

#include "formats/GltfAccess.h"
#include "formats/GltfSampler.h"
#include "skeleton/formats/Files.h"
#include "skeleton/model/Channels.h"

namespace skel {

namespace {

using gltf::Interpolation;
using gltf::Track;

// A node's transform at rest: its matrix, or its TRS.
struct NodeRest {
    bool hasMatrix = false;
    glm::dmat4 matrix{1.0};
    glm::dvec3 t{0.0};
    glm::dquat r{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 s{1.0};
};

// The tracks of the chosen animation that move one node (-1: none).
struct NodeTracks {
    int t = -1;
    int r = -1;
    int s = -1;
};

// The six channels every glTF joint gets.
ChannelList gltfChannels() {
    ChannelList c;
    c.list = {Channel::kXposition, Channel::kYposition, Channel::kZposition,
              Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
    c.count = 6;
    return c;
}

// A name as one line: control characters as spaces, runs of blanks as one,
// none at the ends, no final word "{" (the BVH writer's rule).
std::string cleanName(const std::string& raw) {
    std::string out;
    for (const char ch : raw) {
        const bool blank = static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f || ch == ' ';
        if (!blank) {
            out += ch;
        } else if (!out.empty() && out.back() != ' ') {
            out += ' ';
        }
    }
    while (!out.empty() && (out.back() == ' ' || out.back() == '{')) {
        out.pop_back();
    }
    return out;
}

std::string nodeLabel(const tinygltf::Model& m, int node) {
    const std::string name = cleanName(m.nodes[static_cast<std::size_t>(node)].name);
    return "node " + std::to_string(node) + (name.empty() ? "" : " (" + name + ")");
}

// The nearest rotation to m (its polar factor), one axis flipped first when
// m mirrors; the identity when m is degenerate (a zero scale).
glm::dmat3 nearestRotation(glm::dmat3 m) {
    // Already a rotation (no scale anywhere above): itself.
    const glm::dmat3 gram = glm::transpose(m) * m;
    double off = 0.0;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            off = std::max(off, std::abs(gram[c][r] - (c == r ? 1.0 : 0.0)));
        }
    }
    double det = glm::determinant(m);
    if (off < 1e-12 && det > 0.0) {
        return m;
    }
    if (!(std::abs(det) > 1e-300) || !std::isfinite(det)) {
        return glm::dmat3(1.0);
    }
    if (det < 0.0) {
        m[0] = -m[0];
        det = -det;
    }
    for (int i = 0; i < 64; ++i) {
        const double g = std::cbrt(1.0 / det);  // Scaled Newton: one step for a uniform scale.
        const glm::dmat3 next = 0.5 * (g * m + glm::transpose(glm::inverse(m)) / g);
        double change = 0.0;
        for (int c = 0; c < 3; ++c) {
            const glm::dvec3 d = next[c] - m[c];
            change = std::max(change, glm::dot(d, d));
        }
        m = next;
        det = glm::determinant(m);
        if (change < 1e-30) {
            break;
        }
    }
    return m;
}

class Reader {
  public:
    Reader(const tinygltf::Model& m, std::string_view file, Diagnostic& diag)
        : m_model(m), m_file(file), m_diag(diag) {}

    bool read(const GltfOptions& options, SkelData& out, Clip& clip, GltfSummary* summary);

  private:
    bool fail(const std::string& message) {
        return skel::fail(&m_diag, std::string(m_file), 0, message);
    }
    bool readNodes();
    bool readRest(int node);
    bool checkTree();
    bool readRoots();
    bool chooseAnimation(const std::string& which);
    bool chooseSkin(int requested);
    bool collectJoints();
    void addRoot();
    bool readTracks();
    bool readTrack(int channel, Track& track, bool& used);
    bool makeGrid(const GltfOptions& options);
    bool sampleFrame(double time, double snap, bool rest, float* row,
                     std::vector<glm::vec3>& previous);
    glm::dmat4 localMatrix(int node, double time, double snap, bool rest);
    void sample(int track, double time, double snap, double* out);
    void summarise(GltfSummary& summary) const;

    const tinygltf::Model& m_model;
    std::string_view m_file;
    Diagnostic& m_diag;

    std::vector<int> m_parent;  // Each node's parent, -1 for none.
    std::vector<NodeRest> m_rest;
    std::vector<int> m_roots;  // The scene's root nodes.
    int m_animation = -1;
    int m_skin = -1;

    std::vector<int> m_jointNode;    // Per joint: its node, -1 for an added root at the origin.
    std::vector<int> m_jointParent;  // Per joint: its parent joint, -1 for the root.
    std::vector<int> m_order;        // Nodes whose world matrix is needed, parents first.
    std::vector<Track> m_tracks;
    std::vector<NodeTracks> m_nodeTracks;
    double m_start = 0.0;
    double m_end = 0.0;
    double m_frameTime = 1.0 / kGltfDefaultRate;
    int m_frames = 1;
    bool m_keyRate = false;
    std::vector<gltf::Cursor> m_cursors;  // Per track, as the frames advance.
    std::vector<glm::dmat4> m_world;      // Scratch: per node.
    std::vector<glm::dmat3> m_rotation;   // Scratch: per joint, its world frame.
    std::vector<glm::dvec3> m_position;   // Scratch: per joint, its world position.
};

bool Reader::readRest(int node) {
    const tinygltf::Node& n = m_model.nodes[static_cast<std::size_t>(node)];
    NodeRest& rest = m_rest[static_cast<std::size_t>(node)];
    const auto allFinite = [](const std::vector<double>& v) {
        return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    if ((!n.matrix.empty() && n.matrix.size() != 16) ||
        (!n.translation.empty() && n.translation.size() != 3) ||
        (!n.rotation.empty() && n.rotation.size() != 4) ||
        (!n.scale.empty() && n.scale.size() != 3)) {
        return fail(nodeLabel(m_model, node) +
                    " has a matrix, translation, rotation or scale of the wrong size");
    }
    if (!allFinite(n.matrix) || !allFinite(n.translation) || !allFinite(n.rotation) ||
        !allFinite(n.scale)) {
        return fail(nodeLabel(m_model, node) + " has a non-finite transform value");
    }
    if (n.matrix.size() == 16) {
        rest.hasMatrix = true;
        rest.matrix = glm::make_mat4(n.matrix.data());  // Column-major, as glm.
    }
    if (n.translation.size() == 3) {
        rest.t = glm::make_vec3(n.translation.data());
    }
    if (n.scale.size() == 3) {
        rest.s = glm::make_vec3(n.scale.data());
    }
    if (n.rotation.size() == 4) {
        const glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
        const double len = glm::length(q);
        if (!(len > 1e-12)) {
            return fail(nodeLabel(m_model, node) + " has a rotation of length 0");
        }
        rest.r = q / len;
    }
    return true;
}

bool Reader::readNodes() {
    const std::size_t n = m_model.nodes.size();
    if (n > kMaxJoints) {
        return fail("the file has " + counted(n, "node") + ", more than the limit of " +
                    std::to_string(kMaxJoints));
    }
    m_parent.assign(n, -1);
    m_rest.assign(n, NodeRest{});
    for (std::size_t i = 0; i < n; ++i) {
        const int node = static_cast<int>(i);
        for (const int c : m_model.nodes[i].children) {
            if (c < 0 || static_cast<std::size_t>(c) >= n) {
                return fail(nodeLabel(m_model, node) + " lists child " + std::to_string(c) +
                            ", which is not a node");
            }
            if (c == node) {
                return fail(nodeLabel(m_model, node) + " is its own child");
            }
            if (m_parent[static_cast<std::size_t>(c)] != -1) {
                return fail(nodeLabel(m_model, c) + " has two parents (nodes " +
                            std::to_string(m_parent[static_cast<std::size_t>(c)]) + " and " +
                            std::to_string(node) + ")");
            }
            m_parent[static_cast<std::size_t>(c)] = node;
        }
        if (!readRest(node)) {
            return false;
        }
    }
    return checkTree() && readRoots();
}

// No cycles, and no node deeper than kMaxDepth.
bool Reader::checkTree() {
    const std::size_t n = m_parent.size();
    std::vector<int> depth(n, -1);
    std::vector<char> onPath(n, 0);
    std::vector<int> path;
    for (std::size_t i = 0; i < n; ++i) {
        path.clear();
        int j = static_cast<int>(i);
        while (j != -1 && depth[static_cast<std::size_t>(j)] < 0) {
            if (onPath[static_cast<std::size_t>(j)]) {
                return fail(nodeLabel(m_model, j) + " is in a cycle of the node tree");
            }
            onPath[static_cast<std::size_t>(j)] = 1;
            path.push_back(j);
            j = m_parent[static_cast<std::size_t>(j)];
        }
        int d = j == -1 ? -1 : depth[static_cast<std::size_t>(j)];
        for (std::size_t k = path.size(); k-- > 0;) {
            depth[static_cast<std::size_t>(path[k])] = ++d;
            if (d > kMaxDepth) {
                return fail(nodeLabel(m_model, path[k]) + " is deeper than the limit of " +
                            std::to_string(kMaxDepth) + " in the node tree");
            }
        }
    }
    return true;
}

bool Reader::readRoots() {
    int scene = m_model.defaultScene;
    if (scene < 0 && !m_model.scenes.empty()) {
        scene = 0;
    }
    if (scene >= static_cast<int>(m_model.scenes.size())) {
        return fail("the default scene " + std::to_string(scene) + " does not exist");
    }
    if (scene < 0) {
        for (std::size_t i = 0; i < m_parent.size(); ++i) {
            if (m_parent[i] == -1) {
                m_roots.push_back(static_cast<int>(i));
            }
        }
        return true;
    }
    for (const int node : m_model.scenes[static_cast<std::size_t>(scene)].nodes) {
        if (node < 0 || static_cast<std::size_t>(node) >= m_parent.size()) {
            return fail("scene " + std::to_string(scene) + " lists node " + std::to_string(node) +
                        ", which does not exist");
        }
        if (m_parent[static_cast<std::size_t>(node)] != -1) {
            return fail("scene " + std::to_string(scene) + " lists " + nodeLabel(m_model, node) +
                        " as a root, but it is a child of node " +
                        std::to_string(m_parent[static_cast<std::size_t>(node)]));
        }
        m_roots.push_back(node);
    }
    return true;
}

bool Reader::chooseAnimation(const std::string& which) {
    const std::size_t count = m_model.animations.size();
    if (which.empty()) {
        m_animation = count == 0 ? -1 : 0;
        return true;
    }
    if (count == 0) {
        return fail("--animation " + which + ": the file has no animations");
    }
    if (std::all_of(which.begin(), which.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        if (which.size() > 9 || std::stoul(which) >= count) {
            return fail("--animation " + which + " is out of range: the file has " +
                        counted(count, "animation") + " (0.." + std::to_string(count - 1) + ")");
        }
        m_animation = static_cast<int>(std::stoul(which));
        return true;
    }
    std::string names;
    for (std::size_t a = 0; a < count; ++a) {
        if (m_model.animations[a].name == which) {
            m_animation = static_cast<int>(a);
            return true;
        }
        names += (a ? ", '" : "'") + m_model.animations[a].name + "'";
    }
    return fail("no animation is named '" + which + "' (the file's: " + names + ")");
}

bool Reader::chooseSkin(int requested) {
    const std::size_t count = m_model.skins.size();
    if (requested >= 0 && static_cast<std::size_t>(requested) >= count) {
        return fail("--skin " + std::to_string(requested) + " is out of range: the file has " +
                    (count == 0
                         ? std::string("no skins")
                         : counted(count, "skin") + " (0.." + std::to_string(count - 1) + ")"));
    }
    m_skin = requested >= 0 ? requested : (count == 0 ? -1 : 0);
    if (requested < 0 && m_animation >= 0) {
        // The first skin with a joint the animation moves.
        const tinygltf::Animation& anim = m_model.animations[static_cast<std::size_t>(m_animation)];
        for (std::size_t s = 0; s < count; ++s) {
            const std::vector<int>& joints = m_model.skins[s].joints;
            const bool moved = std::any_of(anim.channels.begin(), anim.channels.end(),
                                           [&](const tinygltf::AnimationChannel& c) {
                                               return std::find(joints.begin(), joints.end(),
                                                                c.target_node) != joints.end();
                                           });
            if (moved) {
                m_skin = static_cast<int>(s);
                break;
            }
        }
    }
    if (m_skin < 0) {
        return true;
    }
    const tinygltf::Skin& skin = m_model.skins[static_cast<std::size_t>(m_skin)];
    const std::string label = "skin " + std::to_string(m_skin);
    if (skin.joints.empty()) {
        return fail(label + " has no joints");
    }
    std::vector<char> seen(m_parent.size(), 0);
    for (const int j : skin.joints) {
        if (j < 0 || static_cast<std::size_t>(j) >= m_parent.size()) {
            return fail(label + " lists joint node " + std::to_string(j) +
                        ", which does not exist");
        }
        if (seen[static_cast<std::size_t>(j)]++) {
            return fail(label + " lists " + nodeLabel(m_model, j) + " twice");
        }
    }
    return true;
}

// The joints in depth-first pre-order of the node tree, each joint's parent
// the nearest joint above it; the nodes whose world matrices they need.
bool Reader::collectJoints() {
    const std::size_t n = m_parent.size();
    std::vector<char> isJoint(n, static_cast<char>(m_skin < 0));
    std::vector<int> starts = m_roots;
    if (m_skin >= 0) {
        for (const int j : m_model.skins[static_cast<std::size_t>(m_skin)].joints) {
            isJoint[static_cast<std::size_t>(j)] = 1;
        }
        for (std::size_t i = 0; i < n; ++i) {  // Joints outside the scene too.
            if (m_parent[i] == -1 && std::find(starts.begin(), starts.end(), i) == starts.end()) {
                starts.push_back(static_cast<int>(i));
            }
        }
    }
    std::vector<int> jointOf(n, -1);
    std::vector<int> visited;
    std::vector<std::pair<int, int>> todo;  // (node, joint above it)
    for (std::size_t k = starts.size(); k-- > 0;) {
        todo.emplace_back(starts[k], -1);
    }
    while (!todo.empty()) {
        const auto [node, above] = todo.back();
        todo.pop_back();
        visited.push_back(node);
        int here = above;
        if (isJoint[static_cast<std::size_t>(node)]) {
            here = static_cast<int>(m_jointNode.size());
            jointOf[static_cast<std::size_t>(node)] = here;
            m_jointNode.push_back(node);
            m_jointParent.push_back(above);
        }
        const std::vector<int>& children = m_model.nodes[static_cast<std::size_t>(node)].children;
        for (std::size_t k = children.size(); k-- > 0;) {
            todo.emplace_back(children[k], here);
        }
    }
    if (m_jointNode.empty()) {
        return fail("the scene has no nodes: there is no skeleton to show");
    }
    addRoot();
    // The nodes needed: every joint's node and the nodes above it.
    std::vector<char> needed(n, 0);
    for (int node : m_jointNode) {
        for (; node >= 0 && !needed[static_cast<std::size_t>(node)];
             node = m_parent[static_cast<std::size_t>(node)]) {
            needed[static_cast<std::size_t>(node)] = 1;
        }
    }
    for (const int node : visited) {
        if (needed[static_cast<std::size_t>(node)]) {
            m_order.push_back(node);
        }
    }
    return true;
}

// One joint above several roots: the skin's `skeleton` node when that is no
// joint, else a root at the origin.
void Reader::addRoot() {
    if (std::count(m_jointParent.begin(), m_jointParent.end(), -1) < 2) {
        return;
    }
    int node = -1;
    if (m_skin >= 0) {
        const int s = m_model.skins[static_cast<std::size_t>(m_skin)].skeleton;
        if (s >= 0 && static_cast<std::size_t>(s) < m_parent.size() &&
            std::find(m_jointNode.begin(), m_jointNode.end(), s) == m_jointNode.end()) {
            node = s;
        }
    }
    for (int& p : m_jointParent) {
        p = p < 0 ? 0 : p + 1;
    }
    m_jointNode.insert(m_jointNode.begin(), node);
    m_jointParent.insert(m_jointParent.begin(), -1);
}

bool Reader::readTrack(int channel, Track& track, bool& used) {
    const tinygltf::Animation& anim = m_model.animations[static_cast<std::size_t>(m_animation)];
    const tinygltf::AnimationChannel& c = anim.channels[static_cast<std::size_t>(channel)];
    const std::string where = " of animation " + std::to_string(m_animation);
    const std::string channelLabel = "channel " + std::to_string(channel) + where;
    if (c.sampler < 0 || static_cast<std::size_t>(c.sampler) >= anim.samplers.size()) {
        return fail(channelLabel + " names sampler " + std::to_string(c.sampler) +
                    ", which does not exist");
    }
    const std::string path = c.target_path;
    used = path == "translation" || path == "rotation" || path == "scale";
    if (c.target_node < 0 || (!used && path != "weights")) {
        used = false;
        return true;  // Not a node's transform (an extension's target): ignored.
    }
    if (static_cast<std::size_t>(c.target_node) >= m_parent.size()) {
        return fail(channelLabel + " animates node " + std::to_string(c.target_node) +
                    ", which does not exist");
    }
    if (used && m_rest[static_cast<std::size_t>(c.target_node)].hasMatrix) {
        return fail(channelLabel + " animates " + nodeLabel(m_model, c.target_node) +
                    ", which has a matrix (glTF animates only nodes given by TRS)");
    }
    const tinygltf::AnimationSampler& s = anim.samplers[static_cast<std::size_t>(c.sampler)];
    const std::string label = "sampler " + std::to_string(c.sampler) + where;
    if (s.interpolation == "STEP") {
        track.interpolation = Interpolation::kStep;
    } else if (s.interpolation == "CUBICSPLINE") {
        track.interpolation = Interpolation::kCubicSpline;
    } else if (!s.interpolation.empty() && s.interpolation != "LINEAR") {
        return fail(label + " has an unknown interpolation '" + s.interpolation + "'");
    }
    std::string why;
    if (!gltf::readAccessor(m_model, s.input, 1, false, track.times, why)) {
        return fail(label + ", its input: " + why);
    }
    for (std::size_t k = 1; k < track.times.size(); ++k) {
        if (!(track.times[k] > track.times[k - 1])) {
            return fail(label + ": its key times do not increase (key " + std::to_string(k) +
                        " is not after key " + std::to_string(k - 1) + ")");
        }
    }
    if (!used) {
        return true;  // Morph weights: only their times count (for the clip's length).
    }
    track.rotation = path == "rotation";
    track.width = track.rotation ? 4 : 3;
    if (!gltf::readAccessor(m_model, s.output, track.width, track.rotation, track.values, why)) {
        return fail(label + ", its output: " + why);
    }
    const std::size_t per = track.interpolation == Interpolation::kCubicSpline ? 3 : 1;
    const std::size_t outputs = track.values.size() / static_cast<std::size_t>(track.width);
    if (outputs != per * track.times.size()) {
        return fail(label + " has " + counted(track.times.size(), "key time") + " but " +
                    counted(outputs, "output value") + " (" + s.interpolation + " needs " +
                    std::to_string(per * track.times.size()) + ")");
    }
    gltf::normaliseKeys(track);
    return true;
}

bool Reader::readTracks() {
    m_nodeTracks.assign(m_parent.size(), NodeTracks{});
    if (m_animation < 0) {
        return true;
    }
    const tinygltf::Animation& anim = m_model.animations[static_cast<std::size_t>(m_animation)];
    bool anyKeys = false;
    for (std::size_t c = 0; c < anim.channels.size(); ++c) {
        Track track;
        bool used = false;
        if (!readTrack(static_cast<int>(c), track, used)) {
            return false;
        }
        if (!track.times.empty()) {
            const double first = track.times.front();
            const double last = track.times.back();
            m_start = anyKeys ? std::min(m_start, first) : first;
            m_end = anyKeys ? std::max(m_end, last) : last;
            anyKeys = true;
        }
        if (!used) {
            continue;
        }
        NodeTracks& slot = m_nodeTracks[static_cast<std::size_t>(anim.channels[c].target_node)];
        const std::string& path = anim.channels[c].target_path;
        int& index = path == "translation" ? slot.t : path == "rotation" ? slot.r : slot.s;
        index = static_cast<int>(m_tracks.size());
        m_tracks.push_back(std::move(track));
    }
    return true;
}

// The frames: the keys' own spacing when every track's keys lie evenly on
// one grid, else 1/rate; adjusted so that exactTime is a frame.
bool Reader::makeGrid(const GltfOptions& options) {
    const double rate = options.rate > 0.0 ? options.rate : kGltfDefaultRate;
    // The grid: the densest track's mean gap (not the least single gap,
    // which float key times round by up to an ulp of the clip's length: at
    // 120 fps over 23 s that drifts a frame off the grid); every key must
    // lie on it.
    double step = 0.0;
    for (const Track& track : m_tracks) {
        if (track.times.size() >= 2) {
            const double gap = (static_cast<double>(track.times.back()) - track.times.front()) /
                               static_cast<double>(track.times.size() - 1);
            step = step == 0.0 ? gap : std::min(step, gap);
        }
    }
    // Even: each track's keys equally spaced, and every key on the grid.
    bool even = step > 0.0;
    for (std::size_t i = 0; i < m_tracks.size() && even; ++i) {
        const std::vector<float>& times = m_tracks[i].times;
        const double d = times.size() < 2 ? step
                                          : (static_cast<double>(times.back()) - times.front()) /
                                                static_cast<double>(times.size() - 1);
        for (std::size_t k = 0; k < times.size() && even; ++k) {
            const double onGrid = (times[k] - m_start) / step;
            even =
                std::abs(onGrid - std::round(onGrid)) <= 1e-3 &&
                (k == 0 || std::abs(static_cast<double>(times[k]) - times[k - 1] - d) <= 1e-3 * d);
        }
    }
    m_keyRate = even && step > 0.0;
    m_frameTime = m_keyRate ? step : 1.0 / rate;
    const double span = m_end - m_start;
    const double t = options.exactTime;
    if (t > 0.0 && span > 0.0) {
        const double m = std::max(1.0, std::round(t / m_frameTime));
        double dt = t / m;
        while (t / dt < m) {
            dt = std::nextafter(dt, 0.0);
        }
        m_frameTime = dt;
    }
    // On the keys' grid the last key is a frame; else the frames reach past it.
    const double frames = !(span > 0.0)           ? 1.0
                          : m_keyRate && t <= 0.0 ? std::round(span / m_frameTime) + 1.0
                                                  : std::ceil(span / m_frameTime - 1e-6) + 1.0;
    const std::size_t values = static_cast<std::size_t>(6) * m_jointNode.size();
    if (!(frames <= kMaxFrames) ||
        frames * static_cast<double>(values) > static_cast<double>(kMaxClipValues) ||
        frames * static_cast<double>(m_jointNode.size()) > kMaxGltfSamples) {
        return fail(
            "animation " + std::to_string(m_animation) + " would take " +
            std::to_string(static_cast<long long>(std::min(frames, 1e18))) + " frames of " +
            std::to_string(values) + " values at " + std::to_string(1.0 / m_frameTime) +
            " fps, more than the limits (kMaxFrames, kMaxClipValues, kMaxGltfSamples): give a "
            "lower --rate");
    }
    m_frames = static_cast<int>(frames);
    return true;
}

void Reader::sample(int track, double time, double snap, double* out) {
    const std::size_t i = static_cast<std::size_t>(track);
    gltf::sampleTrack(m_tracks[i], time, out, snap, &m_cursors[i]);
}

glm::dmat4 Reader::localMatrix(int node, double time, double snap, bool rest) {
    const NodeRest& r = m_rest[static_cast<std::size_t>(node)];
    if (r.hasMatrix) {
        return r.matrix;
    }
    glm::dvec3 t = r.t;
    glm::dquat q = r.r;
    glm::dvec3 s = r.s;
    const NodeTracks& tracks = m_nodeTracks[static_cast<std::size_t>(node)];
    if (!rest) {
        double v[4];
        if (tracks.t >= 0) {
            sample(tracks.t, time, snap, v);
            t = glm::dvec3(v[0], v[1], v[2]);
        }
        if (tracks.r >= 0) {
            sample(tracks.r, time, snap, v);
            q = glm::dquat(v[3], v[0], v[1], v[2]);
        }
        if (tracks.s >= 0) {
            sample(tracks.s, time, snap, v);
            s = glm::dvec3(v[0], v[1], v[2]);
        }
    }
    glm::dmat4 m = glm::mat4_cast(q);
    m[0] *= s.x;
    m[1] *= s.y;
    m[2] *= s.z;
    m[3] = glm::dvec4(t, 1.0);
    return m;
}

// One row of channel values at `time` (a key within `snap` of it taken as
// at it; the rest pose when `rest`).
bool Reader::sampleFrame(double time, double snap, bool rest, float* row,
                         std::vector<glm::vec3>& previous) {
    for (const int node : m_order) {
        const int p = m_parent[static_cast<std::size_t>(node)];
        const glm::dmat4 local = localMatrix(node, time, snap, rest);
        m_world[static_cast<std::size_t>(node)] =
            p < 0 ? local : m_world[static_cast<std::size_t>(p)] * local;
    }
    const std::size_t joints = m_jointNode.size();
    std::vector<glm::dmat3>& rotation = m_rotation;
    std::vector<glm::dvec3>& position = m_position;
    rotation.resize(joints);
    position.resize(joints);
    const ChannelList channels = gltfChannels();
    for (std::size_t j = 0; j < joints; ++j) {
        const int node = m_jointNode[j];
        const glm::dmat4 w = node < 0 ? glm::dmat4(1.0) : m_world[static_cast<std::size_t>(node)];
        rotation[j] = nearestRotation(glm::dmat3(w));
        position[j] = glm::dvec3(w[3]);
        glm::dvec3 t = position[j];
        glm::dmat3 r = rotation[j];
        if (const int p = m_jointParent[j]; p >= 0) {
            const glm::dmat3 back = glm::transpose(rotation[static_cast<std::size_t>(p)]);
            t = back * (position[j] - position[static_cast<std::size_t>(p)]);
            r = back * rotation[j];
        }
        for (int k = 0; k < 3; ++k) {
            if (!(std::abs(t[k]) <= kMaxCoordinate)) {
                return fail((node < 0 ? std::string("the root") : nodeLabel(m_model, node)) +
                            " is at a non-finite position, or one beyond " +
                            std::to_string(static_cast<int>(kMaxCoordinate)) +
                            " from its parent, at " + std::to_string(time) + " s");
            }
        }
        const glm::vec3 degrees = nearestRotationDegrees(channels, glm::mat3(r), previous[j]);
        previous[j] = degrees;
        float* v = row + 6 * j;
        v[0] = static_cast<float>(t.x);
        v[1] = static_cast<float>(t.y);
        v[2] = static_cast<float>(t.z);
        v[3] = degrees.z;
        v[4] = degrees.x;
        v[5] = degrees.y;
    }
    return true;
}

void Reader::summarise(GltfSummary& summary) const {
    for (const tinygltf::Skin& skin : m_model.skins) {
        summary.skins.push_back(cleanName(skin.name));
    }
    for (const tinygltf::Animation& anim : m_model.animations) {
        double first = 0.0;
        double last = 0.0;
        bool any = false;
        bool readable = true;
        for (const tinygltf::AnimationSampler& s : anim.samplers) {
            std::vector<float> times;
            std::string why;
            if (!gltf::readAccessor(m_model, s.input, 1, false, times, why)) {
                readable = false;
                break;
            }
            first = any ? std::min(first, static_cast<double>(times.front())) : times.front();
            last = any ? std::max(last, static_cast<double>(times.back())) : times.back();
            any = true;
        }
        summary.animations.push_back(
            {cleanName(anim.name), readable ? last - first : std::nan("")});
    }
    summary.skin = m_skin;
    summary.animation = m_animation;
    summary.keyRate = m_keyRate;
}

bool Reader::read(const GltfOptions& options, SkelData& out, Clip& clip, GltfSummary* summary) {
    if (!readNodes() || !chooseAnimation(options.animation) || !chooseSkin(options.skin) ||
        !collectJoints() || !readTracks() || !makeGrid(options)) {
        return false;
    }
    const std::size_t joints = m_jointNode.size();
    m_world.assign(m_parent.size(), glm::dmat4(1.0));
    SkelData data;
    Clip motion;
    motion.channelCount = static_cast<int>(6 * joints);
    motion.frameCount = m_frames;
    motion.frameTime = m_frameTime;
    motion.values.reserve(static_cast<std::size_t>(m_frames) * 6 * joints);
    m_cursors.assign(m_tracks.size(), gltf::Cursor{});
    std::vector<glm::vec3> previous(joints, glm::vec3(0.0f));
    std::vector<float> restRow(6 * joints);
    std::vector<float> row(6 * joints);
    if (!sampleFrame(0.0, 0.0, true, restRow.data(), previous)) {
        return false;
    }
    for (int f = 0; f < m_frames; ++f) {
        // A frame that float key times miss by their rounding is on the key
        // (a STEP takes its value): within a millionth of a frame, and a
        // float's relative precision.
        const double t = m_start + f * m_frameTime;
        if (!sampleFrame(t, 1e-6 * m_frameTime + 2e-7 * std::abs(t), false, row.data(), previous)) {
            return false;
        }
        motion.values.insert(motion.values.end(), row.begin(), row.end());
    }
    data.parents = m_jointParent;
    data.root = 0;
    data.lines.assign(joints, 0);
    data.depths.assign(joints, 0);
    data.channels.assign(joints, gltfChannels());
    data.endSites.assign(joints, 0);
    for (std::size_t j = 0; j < joints; ++j) {
        const int node = m_jointNode[j];
        data.offsets.push_back(glm::make_vec3(&restRow[6 * j]));
        const int p = m_jointParent[j];
        data.depths[j] = p < 0 ? 0 : data.depths[static_cast<std::size_t>(p)] + 1;
        data.maxDepth = std::max(data.maxDepth, data.depths[j]);
        std::string name = node < 0 ? std::string()
                                    : cleanName(m_model.nodes[static_cast<std::size_t>(node)].name);
        data.names.push_back(!name.empty() ? name
                             : node < 0    ? "root"
                                           : "node" + std::to_string(node));
    }
    if (summary) {
        summarise(*summary);
    }
    out = std::move(data);
    clip = std::move(motion);
    return true;
}

}  // namespace

bool isGltfText(std::string_view text) {
    return gltf::isGlb(text) || gltf::skipBlanks(text).substr(0, 1) == "{";
}

bool isGltfTextKnown(std::string_view head) {
    const std::string_view magic = "glTF";
    const bool magicKnown = head.size() >= magic.size() || magic.substr(0, head.size()) != head;
    const std::string_view rest = gltf::skipBlanks(head);
    // A byte order mark cut short is not yet a first character.
    const bool firstKnown = !rest.empty() && (rest[0] != '\xEF' || rest.size() >= 3);
    return magicKnown && firstKnown;
}

std::string gltfBaseDir(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

bool parseGltf(std::string_view bytes, std::string_view fileName, const std::string& baseDir,
               const GltfOptions& options, SkelData& out, Clip& clip, Diagnostic& diag,
               GltfSummary* summary) {
    if (bytes.size() > kMaxFileBytes) {
        return fail(&diag, std::string(fileName), 0,
                    "the file is larger than the limit of " + counted(kMaxFileBytes, "byte"));
    }
    tinygltf::Model model;
    std::string why;
    if (!gltf::loadModel(bytes, baseDir, model, why)) {
        return fail(&diag, std::string(fileName), 0, why);
    }
    Reader reader(model, fileName, diag);
    return reader.read(options, out, clip, summary);
}

}  // namespace skel

namespace skel {

bool readGltfSummary(const std::string& path, const GltfOptions& options, GltfSummary& summary,
                     Diagnostic& diag) {
    std::string bytes;
    if (!readFile(path, kMaxFileBytes, bytes, diag)) {
        return false;
    }
    if (!isGltfText(bytes)) {
        diag = Diagnostic{};
        return false;
    }
    SkelData data;
    Clip clip;
    return parseGltf(bytes, inputName(path), gltfBaseDir(path), options, data, clip, diag,
                     &summary);
}

}  // namespace skel
