#include "skeleton/model/SkeletalModel.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <utility>

#include "formats/InputReader.h"
#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/Files.h"
#include "skeleton/formats/Formats.h"
#include "skeleton/formats/GltfFile.h"
#include "skeleton/formats/SkelFile.h"
#include "skeleton/model/JointNames.h"

namespace skel {

// The recipe of section 3.2 with its cross products and normalisations
// multiplied out for a child at offset o = (a, b, c), s = |(a, b)|, d = |o|:
//   z = o / d
//   y = (z x r).normalized()  = (b, -a, 0) / s             for r = (0,0,1)
//   x = (y x z).normalized()  = (-a c, -b c, s^2) / (s d)  (already unit)
glm::mat4 boneLocalMatrix(const glm::vec3& offset) {
    const float a = offset.x;
    const float b = offset.y;
    const float c = offset.z;
    const float s2 = a * a + b * b;
    const float d2 = s2 + c * c;
    if (!(d2 > kShortestBone * kShortestBone)) {
        // The zero scale; the last two columns are the general case's, of a
        // zero offset. (Shorter offsets too: 1 / (s d) would overflow.)
        return glm::mat4(glm::vec4(0.0f), glm::vec4(0.0f), glm::vec4(offset, 0.0f),
                         glm::vec4(offset * 0.5f, 1.0f));
    }
    const float invD = 1.0f / std::sqrt(d2);
    glm::vec3 x;
    glm::vec3 y;
    if (s2 >= 1e-8f * d2) {
        const float invS = 1.0f / std::sqrt(s2);
        const float invSD = invS * invD;
        y = glm::vec3(b * invS, -a * invS, 0.0f);
        x = glm::vec3(-a * c * invSD, -b * c * invSD, s2 * invSD);
    } else {
        // |z x (0,0,1)| < 1e-4: z is (anti)parallel to r, so r = (0,1,0):
        //   y = (-c, 0, a) / t,  x = (-a b, t^2, -b c) / (t d),  t = |(a, c)|.
        const float t2 = a * a + c * c;
        const float invT = 1.0f / std::sqrt(t2);
        const float invTD = invT * invD;
        y = glm::vec3(-c * invT, 0.0f, a * invT);
        x = glm::vec3(-a * b * invTD, t2 * invTD, -b * c * invTD);
    }
    // rotate * scale(r, r, d) * translate(0, 0, 0.5) = [x r, y r, z d, z d / 2],
    // and z d is the offset itself.
    return glm::mat4(glm::vec4(x * kBoneRadius, 0.0f), glm::vec4(y * kBoneRadius, 0.0f),
                     glm::vec4(offset, 0.0f), glm::vec4(offset * 0.5f, 1.0f));
}

}  // namespace skel

namespace {

using skel::Channel;
using skel::ChannelList;
using skel::Diagnostic;

// Parses a file's text by its format (see loadSkeleton).
bool parseText(std::string_view text, std::string_view name, skel::SkelData& data, skel::Clip& clip,
               std::vector<std::string>& warnings, Diagnostic& diag) {
    if (skel::isBvhText(text)) {
        return skel::parseBvh(text, name, data, clip, diag, &warnings);
    }
    if (skel::isGltfText(text)) {
        return skel::parseGltf(text, name, "", skel::GltfOptions{}, data, clip, diag);
    }
    clip = skel::Clip{};
    return skel::parseSkel(text, name, data, diag);
}

// Reads and parses the input `path` by its format (see loadSkeleton), as it
// is read: a bad line stops the reading there.
bool readAndParse(const std::string& path, const std::string& name, const skel::GltfOptions& gltf,
                  skel::SkelData& data, skel::Clip& clip, std::vector<std::string>& warnings,
                  Diagnostic& diag) {
    skel::InputReader in;
    if (!in.open(path, skel::kMaxFileBytes, diag)) {
        return false;
    }
    // Enough of the start to tell the format.
    std::string head;
    std::string_view chunk;
    do {
        if (!in.read(chunk, diag)) {
            return false;
        }
        head.append(chunk);
    } while (!chunk.empty() && !(skel::isBvhTextKnown(head) && skel::isGltfTextKnown(head)));
    if (skel::isBvhText(head)) {
        skel::BvhParser parser(name, in.sizeHint());
        if (!parser.feed(head, diag)) {
            return false;
        }
        while (!chunk.empty()) {
            if (!in.read(chunk, diag) || !parser.feed(chunk, diag)) {
                return false;
            }
        }
        return parser.finish(data, clip, diag, &warnings);
    }
    if (skel::isGltfText(head)) {
        // tinygltf reads whole texts: the rest, within the same limit (in
        // one allocation when the size is known).
        head.reserve(std::max(head.size(), in.sizeHint()));
        while (!chunk.empty()) {
            if (!in.read(chunk, diag)) {
                return false;
            }
            head.append(chunk);
        }
        return skel::parseGltf(head, name, skel::gltfBaseDir(path), gltf, data, clip, diag);
    }
    if (skel::contentFitsNoFormat(path, head, name, diag)) {
        return false;
    }
    clip = skel::Clip{};
    skel::SkelParser parser(name);
    if (!parser.feed(head, diag)) {
        return false;
    }
    while (!chunk.empty()) {
        if (!in.read(chunk, diag) || !parser.feed(chunk, diag)) {
            return false;
        }
    }
    return parser.finish(data, diag);
}

// A joint's translation and rotation channel values in one frame's row.
void readChannels(const Joint& joint, const float* row, glm::vec3& translation,
                  glm::vec3& degrees) {
    translation = joint.offset;
    degrees = glm::vec3(0.0f);
    skel::readChannelValues(joint.channels, row + joint.firstChannel, translation, degrees);
}

bool failFrameRange(const skel::Clip& clip, int frame, const std::string& name, Diagnostic* diag) {
    return skel::fail(
        diag, name, 0,
        "frame " + std::to_string(frame) + " is out of range: " +
            (clip.empty() ? std::string("the model has no motion")
                          : "the clip has " + std::to_string(clip.frameCount) + " frames (0.." +
                                std::to_string(clip.frameCount - 1) + ")"));
}

std::string jointLabel(const Joint& joint) {
    return "joint " + std::to_string(joint.index) + " (" + joint.name + ")";
}

// Rotation channel values `degrees` may be set on `joint`: finite, and zero
// for an axis the joint has no channel for.
bool checkAngles(const Joint& joint, const glm::vec3& degrees, const std::string& name,
                 Diagnostic* diag) {
    if (!std::isfinite(degrees.x) || !std::isfinite(degrees.y) || !std::isfinite(degrees.z)) {
        return skel::fail(diag, name, 0, "joint angles must be finite numbers of degrees");
    }
    static const Channel kRotations[3] = {Channel::kXrotation, Channel::kYrotation,
                                          Channel::kZrotation};
    for (int k = 0; k < 3; ++k) {
        if (degrees[k] != 0.0f && !joint.channels.has(kRotations[k])) {
            return skel::fail(
                diag, name, 0,
                jointLabel(joint) + (joint.endSite
                                         ? " is an End Site, which cannot turn"
                                         : std::string(" has no ") +
                                               skel::channelName(kRotations[k]) + " channel"));
        }
    }
    return true;
}

// Checks that `data` is one tree within the limits, as the loaders promise
// (every later step trusts it), and counts its channels.
bool validateTree(const skel::SkelData& data, const std::string& name, std::size_t& channels,
                  Diagnostic& diag) {
    const std::size_t n = data.size();
    if (n == 0) {
        return skel::fail(&diag, name, 0, "the skeleton has no joints");
    }
    if (n > skel::kMaxJoints) {
        return skel::fail(&diag, name, 0,
                          "too many joints: the limit is " + std::to_string(skel::kMaxJoints));
    }
    const bool named = !data.names.empty();
    if (data.offsets.size() != n || data.lines.size() != n || data.depths.size() != n ||
        (named &&
         (data.names.size() != n || data.channels.size() != n || data.endSites.size() != n)) ||
        (!named && (!data.channels.empty() || !data.endSites.empty()))) {
        return skel::fail(&diag, name, 0, "the skeleton's records have different lengths");
    }
    if (data.root < 0 || static_cast<std::size_t>(data.root) >= n ||
        data.parents[data.root] != -1 || data.depths[data.root] != 0) {
        return skel::fail(&diag, name, 0, "the skeleton has no valid root");
    }
    // A depth one more than the parent's, everywhere, makes the parents a tree.
    int maxDepth = 0;
    channels = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const int p = data.parents[i];
        if (static_cast<int>(i) != data.root &&
            (p < 0 || static_cast<std::size_t>(p) >= n || data.depths[p] < 0 ||
             data.depths[p] >= skel::kMaxDepth || data.depths[i] != data.depths[p] + 1)) {
            return skel::fail(&diag, name, data.lines[i],
                              "joint " + std::to_string(i) + " is not in the root's tree");
        }
        maxDepth = std::max(maxDepth, data.depths[i]);
        if (data.depths[i] > skel::kMaxDepth) {
            return skel::fail(&diag, name, data.lines[i],
                              "joint " + std::to_string(i) + " is deeper than the limit of " +
                                  std::to_string(skel::kMaxDepth));
        }
        const glm::vec3& o = data.offsets[i];
        if (!(std::abs(o.x) <= skel::kMaxCoordinate && std::abs(o.y) <= skel::kMaxCoordinate &&
              std::abs(o.z) <= skel::kMaxCoordinate)) {
            return skel::fail(&diag, name, data.lines[i],
                              "joint " + std::to_string(i) + "'s offset is not within +-1e6");
        }
        if (named) {
            const skel::ChannelList& c = data.channels[i];
            bool repeated = false;
            for (int a = 0; a < c.count && c.count <= skel::kMaxChannels; ++a) {
                repeated = repeated || std::count(c.begin(), c.end(), c.list[a]) > 1;
            }
            if (c.count > skel::kMaxChannels || repeated) {
                return skel::fail(
                    &diag, name, data.lines[i],
                    "joint " + std::to_string(i) + " lists more than six channels, or one twice");
            }
            channels += c.count;
            if (data.endSites[i] && data.channels[i].count > 0) {
                return skel::fail(&diag, name, data.lines[i],
                                  "End Site " + std::to_string(i) + " has channels");
            }
            if (p >= 0 && data.endSites[static_cast<std::size_t>(p)]) {
                return skel::fail(&diag, name, data.lines[i],
                                  "joint " + std::to_string(i) + "'s parent is an End Site");
            }
        }
    }
    if (maxDepth != data.maxDepth || maxDepth > skel::kMaxDepth) {
        return skel::fail(&diag, name, 0, "the skeleton's depth is wrong or over the limit");
    }
    return true;
}

// Checks that `clip` (not empty) is a motion of `data`'s `channels`.
bool validateClip(const skel::SkelData& data, const skel::Clip& clip, std::size_t channels,
                  const std::string& name, Diagnostic& diag) {
    if (data.names.empty() || clip.frameCount < 0 ||
        static_cast<std::size_t>(clip.channelCount) != channels ||
        clip.frameCount > skel::kMaxFrames ||
        clip.values.size() != static_cast<std::size_t>(clip.frameCount) * channels) {
        return skel::fail(&diag, name, 0,
                          "the motion has " + std::to_string(clip.values.size()) + " values, but " +
                              std::to_string(clip.frameCount) + " frames of " +
                              std::to_string(channels) + " channels need " +
                              std::to_string(clip.frameCount * channels));
    }
    if (!(clip.frameTime > 0.0 && std::isfinite(clip.frameTime))) {
        return skel::fail(&diag, name, 0, "the motion's frame time must be positive");
    }
    // Every value finite, and positions within the offsets' bound, so that
    // every matrix is finite.
    const float* v = clip.values.data();
    for (int f = 0; f < clip.frameCount; ++f) {
        for (const skel::ChannelList& joint : data.channels) {
            for (const skel::Channel c : joint) {
                const float limit = skel::isRotation(c) ? FLT_MAX : skel::kMaxCoordinate;
                if (!(std::abs(*v++) <= limit)) {
                    return skel::fail(&diag, name, 0,
                                      "frame " + std::to_string(f) + " has a " +
                                          skel::channelName(c) +
                                          " value that is not a finite number" +
                                          (skel::isRotation(c) ? "" : " within +-1e6"));
                }
            }
        }
    }
    return true;
}

// Checks that `data` and `clip` describe one tree and its motion.
bool validate(const skel::SkelData& data, const skel::Clip& clip, const std::string& name,
              Diagnostic& diag) {
    std::size_t channels = 0;
    return validateTree(data, name, channels, diag) &&
           (clip.empty() || validateClip(data, clip, channels, name, diag));
}

}  // namespace

SkeletalModel::SkeletalModel(SkeletalModel&& other) noexcept {
    swap(other);
}

SkeletalModel& SkeletalModel::operator=(SkeletalModel&& other) noexcept {
    if (this != &other) {
        SkeletalModel old;
        old.swap(*this);
        swap(other);
    }
    return *this;
}

void SkeletalModel::swap(SkeletalModel& other) noexcept {
    std::swap(m_storage, other.m_storage);  // The joints stay where they are.
    std::swap(m_joints, other.m_joints);
    std::swap(m_rootJoint, other.m_rootJoint);
    std::swap(m_matrixStack, other.m_matrixStack);
    std::swap(m_data, other.m_data);
    std::swap(m_angles, other.m_angles);
    std::swap(m_boneLocals, other.m_boneLocals);
    std::swap(m_clip, other.m_clip);
    std::swap(m_source, other.m_source);
    std::swap(m_format, other.m_format);
    std::swap(m_warnings, other.m_warnings);
    jointMatList.swap(other.jointMatList);
    boneMatList.swap(other.boneMatList);
}

bool SkeletalModel::loadSkeleton(const char* filename, skel::Diagnostic* diag) {
    return loadSkeleton(filename, skel::GltfOptions{}, diag);
}

bool SkeletalModel::loadSkeleton(const char* filename, const skel::GltfOptions& gltf,
                                 skel::Diagnostic* diag) {
    skel::Diagnostic local;
    skel::Diagnostic& d = diag ? *diag : local;
    if (!filename) {
        return skel::fail(&d, "(null)", 0, "no file name given");
    }
    skel::SkelData data;
    skel::Clip clip;
    std::vector<std::string> warnings;
    const std::string name = skel::inputName(filename);
    if (!readAndParse(filename, name, gltf, data, clip, warnings, d) ||
        !loadSkeletonData(std::move(data), std::move(clip), name, &d)) {
        return false;
    }
    m_warnings = std::move(warnings);
    return true;
}

bool SkeletalModel::loadSkeletonFromText(std::string_view text, std::string_view name,
                                         skel::Diagnostic* diag) {
    skel::Diagnostic local;
    skel::Diagnostic& d = diag ? *diag : local;
    skel::SkelData data;
    skel::Clip clip;
    std::vector<std::string> warnings;
    if (!parseText(text, name, data, clip, warnings, d) ||
        !loadSkeletonData(std::move(data), std::move(clip), name, &d)) {
        return false;
    }
    m_warnings = std::move(warnings);
    return true;
}

bool SkeletalModel::loadSkeletonData(skel::SkelData data, skel::Clip clip, std::string_view name,
                                     skel::Diagnostic* diag) {
    skel::Diagnostic local;
    skel::Diagnostic& d = diag ? *diag : local;
    // Build the whole new model aside, then swap it in: a failure leaves
    // *this untouched.
    SkeletalModel next;
    if (!next.buildFrom(data, clip, name, d)) {
        return false;
    }
    swap(next);
    return true;
}

namespace {

// Where each joint is stored: depth-first pre-order from the root, the order
// the recursion visits them in.
std::vector<int> storageSlots(const skel::ChildTable& tree, int root) {
    std::vector<int> slot(tree.jointCount());
    std::vector<int> todo{root};
    int next = 0;
    while (!todo.empty()) {
        const int j = todo.back();
        todo.pop_back();
        slot[j] = next++;
        const skel::ChildTable::Row children = tree.children(j);
        for (std::size_t k = children.size(); k-- > 0;) {  // Pushed last first: popped in order.
            todo.push_back(children.begin()[k]);
        }
    }
    return slot;
}

}  // namespace

bool SkeletalModel::buildFrom(skel::SkelData& data, skel::Clip& clip, std::string_view name,
                              skel::Diagnostic& diag) {
    m_source = std::string(name);
    if (!validate(data, clip, m_source, diag)) {
        return false;
    }
    const std::size_t n = data.size();
    const bool named = !data.names.empty();

    const skel::ChildTable tree(data.parents);
    const std::vector<int> slot = storageSlots(tree, data.root);
    m_storage.resize(n);
    m_joints.resize(n);
    int channel = 0;
    for (std::size_t i = 0; i < n; ++i) {
        Joint& joint = m_storage[slot[i]];
        m_joints[i] = &joint;
        joint.index = static_cast<int>(i);
        joint.offset = data.offsets[i];
        joint.transform[3] = glm::vec4(joint.offset, 1.0f);
        joint.name = named ? std::move(data.names[i]) : "joint" + std::to_string(i);
        joint.channels = named ? data.channels[i] : skel::skelChannels();
        joint.endSite = named && data.endSites[i];
        joint.firstChannel = channel;
        channel += joint.channels.count;
        const skel::ChildTable::Row children = tree.children(static_cast<int>(i));
        joint.children.reserve(children.size());
        for (const int c : children) {
            joint.children.push_back(&m_storage[slot[c]]);
        }
    }
    m_rootJoint = m_joints[data.root];
    m_format = named ? Format::kBvh : Format::kSkel;

    m_data.parents = std::move(data.parents);
    m_data.lines = std::move(data.lines);
    m_data.depths = std::move(data.depths);
    m_data.root = data.root;
    m_data.maxDepth = data.maxDepth;
    m_angles.assign(n, glm::vec3(0.0f));
    m_boneLocals.resize(n - 1);
    for (const Joint* joint : m_joints) {
        updateBoneLocal(*joint);
    }
    m_clip = std::move(clip);
    if (!m_clip.empty()) {
        setFrame(0);
    } else {
        computeTransforms();
    }
    return true;
}

void SkeletalModel::computeTransforms() {
    jointMatList.resize(m_joints.size());
    boneMatList.resize(boneCount());
    if (!m_rootJoint) {
        return;
    }
    // One stack kept between calls, with room for the deepest joint: the
    // recursion's copies push into it without reallocating.
    m_matrixStack.clear();
    m_matrixStack.reserve(static_cast<std::size_t>(maxDepth()) + 1);
    computeJointTransforms(m_rootJoint, m_matrixStack);
    computeBoneTransforms(m_rootJoint, m_matrixStack);
}

void SkeletalModel::computeJointTransforms(const Joint* joint, MatrixStack matrixStack) {
    matrixStack.push(joint->transform);
    jointMatList[joint->index] = matrixStack.top();
    for (const Joint* child : joint->children) {
        computeJointTransforms(child, matrixStack);
    }
}

void SkeletalModel::computeBoneTransforms(const Joint* joint, MatrixStack matrixStack) {
    matrixStack.push(joint->transform);
    for (const Joint* child : joint->children) {
        // The bone's own transforms are pushed, recorded and popped before the
        // child's subtree: they are not part of the hierarchy.
        matrixStack.push(m_boneLocals[boneOf(child->index)]);
        boneMatList[boneOf(child->index)] = matrixStack.top();
        matrixStack.pop();
        computeBoneTransforms(child, matrixStack);
    }
}

int SkeletalModel::boneChild(std::size_t bone) const {
    const int k = static_cast<int>(bone);
    return k < m_data.root ? k : k + 1;
}

std::size_t SkeletalModel::boneOf(int joint) const {
    return static_cast<std::size_t>(joint < m_data.root ? joint : joint - 1);
}

int SkeletalModel::findJoint(std::string_view name) const {
    std::vector<std::string_view> names;
    names.reserve(m_joints.size());
    for (const Joint* joint : m_joints) {
        names.push_back(joint->name);
    }
    const skel::NameMatch match = skel::JointNames(std::move(names)).find(name);
    return match.found() && !match.unique() ? -2 : match.first;
}

bool SkeletalModel::setJointTransform(int jointIndex, float angleX, float angleY, float angleZ,
                                      skel::Diagnostic* diag) {
    if (jointIndex < 0 || static_cast<std::size_t>(jointIndex) >= m_joints.size()) {
        return skel::fail(diag, m_source, 0,
                          "joint index " + std::to_string(jointIndex) +
                              (m_joints.empty() ? std::string(" is invalid: no skeleton is loaded")
                                                : " is out of range: valid joints are 0.." +
                                                      std::to_string(m_joints.size() - 1)));
    }
    const glm::vec3 degrees(angleX, angleY, angleZ);
    Joint& joint = *m_joints[jointIndex];
    if (!joint.channels.hasRotation()) {
        return skel::fail(diag, m_source, 0,
                          jointLabel(joint) + (joint.endSite ? " is an End Site, which cannot turn"
                                                             : " has no rotation channels"));
    }
    if (!checkAngles(joint, degrees, m_source, diag)) {
        return false;
    }
    setRotation(joint, degrees);
    computeTransforms();
    return true;
}

// The bone to a joint depends on the joint's translation alone: remade when
// a frame may have moved it (its position channels), never otherwise.
void SkeletalModel::updateBoneLocal(const Joint& joint) {
    if (joint.index != m_data.root) {
        m_boneLocals[boneOf(joint.index)] = skel::boneLocalMatrix(glm::vec3(joint.transform[3]));
    }
}

// Replaces the rotation part of the joint's local transform; the translation
// column is never touched.
void SkeletalModel::setRotation(Joint& joint, const glm::vec3& degrees) {
    const glm::mat3 r = skel::rotationDegrees(joint.channels, degrees);
    joint.transform[0] = glm::vec4(r[0], 0.0f);
    joint.transform[1] = glm::vec4(r[1], 0.0f);
    joint.transform[2] = glm::vec4(r[2], 0.0f);
    m_angles[joint.index] = degrees;
}

skel::Pose SkeletalModel::pose() const {
    return skel::Pose{m_angles};
}

bool SkeletalModel::applyPose(const skel::Pose& pose, skel::Diagnostic* diag) {
    if (pose.angles.size() != m_joints.size()) {
        return skel::fail(diag, m_source, 0,
                          "the pose has " + std::to_string(pose.angles.size()) +
                              " joints but the skeleton has " + std::to_string(m_joints.size()));
    }
    for (std::size_t i = 0; i < m_joints.size(); ++i) {
        if (!checkAngles(*m_joints[i], pose.angles[i], m_source, diag)) {
            return false;
        }
    }
    for (Joint* joint : m_joints) {
        setRotation(*joint, pose.angles[joint->index]);
    }
    computeTransforms();
    return true;
}

bool SkeletalModel::loadPose(const char* filename, skel::Diagnostic* diag,
                             std::vector<std::string>* warnings) {
    skel::Diagnostic local;
    skel::Diagnostic& d = diag ? *diag : local;
    if (warnings) {
        warnings->clear();
    }
    if (!filename) {
        return skel::fail(&d, "(null)", 0, "no file name given");
    }
    // Parsed as it is read: a bad line stops the reading there.
    const std::string name = skel::inputName(filename);
    const std::vector<skel::PoseJoint> joints = poseJoints();
    skel::PoseParser parser(name, joints);
    skel::InputReader in;
    skel::PoseOrigin origin;
    bool ok = in.open(filename, skel::kMaxPoseFileBytes, d);
    for (bool first = true; ok; first = false) {
        std::string_view chunk;
        ok = in.read(chunk, d);
        if (ok && first) {
            origin = skel::findPoseOrigin(chunk);  // The header is among the first lines.
        }
        if (!ok || chunk.empty()) {
            break;
        }
        ok = parser.feed(chunk, d);
    }
    skel::Pose pose;
    ok = ok && parser.finish(pose, d);
    return applyLoadedPose(ok, pose, origin, name, d, warnings);
}

bool SkeletalModel::loadPoseFromText(std::string_view text, std::string_view name,
                                     skel::Diagnostic* diag, std::vector<std::string>* warnings) {
    skel::Diagnostic local;
    skel::Diagnostic& d = diag ? *diag : local;
    if (warnings) {
        warnings->clear();
    }
    skel::Pose pose;
    const bool ok = skel::parsePose(text, name, poseJoints(), pose, d);
    return applyLoadedPose(ok, pose, skel::findPoseOrigin(text), name, d, warnings);
}

std::vector<skel::PoseJoint> SkeletalModel::poseJoints() const {
    std::vector<skel::PoseJoint> joints;
    joints.reserve(m_joints.size());
    for (const Joint* j : m_joints) {
        joints.push_back({j->name, j->channels, j->endSite});
    }
    return joints;
}

// A pose file parsed (or not): applied, with what its header says of the
// skeleton it was saved for as a warning, or added to the error.
bool SkeletalModel::applyLoadedPose(bool parsed, const skel::Pose& pose,
                                    const skel::PoseOrigin& origin, std::string_view name,
                                    skel::Diagnostic& d, std::vector<std::string>* warnings) {
    const std::string ours = skel::poseSkeletonName(m_source);
    const std::string recorded = "the pose was saved for " + origin.skeleton + " (" +
                                 skel::counted(origin.jointCount, "joint") + ")";
    const bool other =
        origin.line > 0 && (origin.jointCount != m_joints.size() || origin.skeleton != ours);
    if (!parsed) {
        if (other) {
            d.message += "; " + recorded;
        }
        return false;
    }
    if (!applyPose(pose, &d)) {
        return false;
    }
    if (warnings && other) {
        warnings->push_back(std::string(name) + ":" + std::to_string(origin.line) +
                            ": warning: " + recorded + ", not for this skeleton, " + ours + " (" +
                            skel::counted(m_joints.size(), "joint") + ")");
    }
    return true;
}

bool SkeletalModel::savePose(const char* filename, skel::Diagnostic* diag) const {
    skel::Diagnostic local;
    return skel::writeFileAtomically(filename, poseText(), diag ? *diag : local);
}

std::string SkeletalModel::poseText() const {
    if (m_format == Format::kSkel) {
        return skel::formatPose(pose(), m_source);
    }
    std::vector<std::string> names;
    names.reserve(m_joints.size());
    for (const Joint* j : m_joints) {
        names.push_back(j->name);
    }
    return skel::formatPose(pose(), m_source, &names);
}

bool SkeletalModel::setFrame(int frame, skel::Diagnostic* diag) {
    if (frame < 0 || frame >= m_clip.frameCount) {
        return failFrameRange(m_clip, frame, m_source, diag);
    }
    const float* row = m_clip.frame(frame);
    for (Joint& joint : m_storage) {
        glm::vec3 translation;
        glm::vec3 degrees;
        readChannels(joint, row, translation, degrees);
        setRotation(joint, degrees);
        joint.transform[3] = glm::vec4(translation, 1.0f);
        if (joint.channels.hasPosition()) {
            updateBoneLocal(joint);
        }
    }
    computeTransforms();
    return true;
}

bool SkeletalModel::storePose(int frame, skel::Diagnostic* diag) {
    if (frame < 0 || frame >= m_clip.frameCount) {
        return failFrameRange(m_clip, frame, m_source, diag);
    }
    float* row = m_clip.frame(frame);
    for (const Joint& joint : m_storage) {
        float* values = row + joint.firstChannel;
        for (const Channel c : joint.channels) {
            if (skel::isRotation(c)) {
                *values = m_angles[joint.index][skel::channelAxis(c)];
            }
            ++values;
        }
    }
    return true;
}

bool SkeletalModel::replaceClip(skel::Clip clip, skel::Diagnostic* diag) {
    skel::Diagnostic local;
    skel::Diagnostic& d = diag ? *diag : local;
    if (m_format != Format::kBvh || m_joints.empty()) {
        return skel::fail(&d, m_source, 0, "only a BVH figure's motion can be replaced");
    }
    if (clip.frameCount < 1) {
        return skel::fail(&d, m_source, 0, "a motion must keep at least one frame");
    }
    skel::SkelData shape;  // What validateClip reads: the joints' channels.
    shape.names.resize(m_joints.size());
    std::size_t channels = 0;
    for (const Joint* j : m_joints) {
        shape.channels.push_back(j->channels);
        channels += j->channels.count;
    }
    if (!validateClip(shape, clip, channels, m_source, d)) {
        return false;
    }
    m_clip = std::move(clip);
    return true;
}

void SkeletalModel::setTime(double seconds) {
    if (m_clip.empty() || !std::isfinite(seconds)) {
        return;
    }
    const double last = m_clip.frameCount - 1;
    const double u = std::clamp(seconds / m_clip.frameTime, 0.0, last);
    const int frame = static_cast<int>(std::floor(u));
    const float t = static_cast<float>(u - frame);
    if (t == 0.0f || frame >= m_clip.frameCount - 1) {
        setFrame(frame);
        return;
    }
    const float* rowA = m_clip.frame(frame);
    const float* rowB = m_clip.frame(frame + 1);
    for (Joint& joint : m_storage) {
        glm::vec3 translationA, translationB, degreesA, degreesB;
        readChannels(joint, rowA, translationA, degreesA);
        readChannels(joint, rowB, translationB, degreesB);
        joint.transform =
            glm::mat4(skel::interpolateRotation(joint.channels, degreesA, degreesB, t));
        joint.transform[3] = glm::vec4(glm::mix(translationA, translationB, t), 1.0f);
        if (joint.channels.hasPosition()) {
            updateBoneLocal(joint);
        }
        m_angles[joint.index] = t < 0.5f ? degreesA : degreesB;
    }
    computeTransforms();
}
