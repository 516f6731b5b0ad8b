#include "skeleton/SkeletalModel.h"

#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <utility>
#include <vector>

#include "BoneAxes.h"
#include "FileBytes.h"
#include "HugePages.h"
#include "JointAllocator.h"
#include "TransformWalk.h"
#include "skeleton/Files.h"

namespace skel {

// The recipe of section 3.2 with its cross products and normalisations
// multiplied out for a child at offset o = (a, b, c), s = |(a, b)|, d = |o|:
//   z = o / d
//   y = (z x r).normalized()  = (b, -a, 0) / s             for r = (0,0,1)
//   x = (y x z).normalized()  = (-a c, -b c, s^2) / (s d)  (already unit)
// so the two square roots and divisions do not wait on one another. Written
// with glm::cross and glm::normalize the bone traversal cost three times as
// much (bench/bench_transforms.cpp). All of it is scalar: packed divisions
// over a glm::vec3 leave a fourth lane that may hold a denormal, and that
// costs a microcode assist per bone.
glm::mat4 boneLocalMatrix(const glm::vec3& offset) {
    const float a = offset.x;
    const float b = offset.y;
    const float c = offset.z;
    const float s2 = a * a + b * b;
    const float d2 = s2 + c * c;
    if (!(d2 > 0.0f)) {
        // The zero scale; the last two columns are the general case's, of a
        // zero offset.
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

// While a tree is built, each joint's entry in one array holds its number
// of children and, in the top four bits, its Joint::height: kMaxJoints leaves
// them free. The counts' array is already in the cache, where one of its own
// for the heights cost page faults.
constexpr int kHeightShift = 28;
constexpr std::uint32_t kCountMask = (std::uint32_t{1} << kHeightShift) - 1;
static_assert(skel::kMaxJoints <= kCountMask && Joint::kHeightCap < 16);

// For a file that lists every parent before its children: every joint's
// height, into `counts`, by one pass from the last joint back, which hands
// each joint's height to its parent before the parent is reached.
void heightsOfParentsFirst(const std::vector<int>& parents, std::vector<std::uint32_t>& counts) {
    for (std::size_t i = parents.size(); i-- > 0;) {
        const int p = parents[i];
        const std::uint32_t h = counts[i] >> kHeightShift;
        const std::uint32_t up = h < Joint::kHeightCap ? h + 1 : h;
        if (p >= 0 && (counts[p] >> kHeightShift) < up) {
            counts[p] = (counts[p] & kCountMask) | (up << kHeightShift);
        }
    }
}

// For any other file: raises the heights of joint i's ancestors, nearest
// first, to what i's own height makes them, as i is linked to its parent;
// until one is already as tall, since everything above that one was raised
// for it already. Every joint starts at 0 and is linked once, in any order,
// so each ends with its subtree's height, capped. Below the cap that is at
// most kHeightCap steps a joint, and a step that raises a joint to the cap
// happens once a joint: O(n * kHeightCap) in all.
void raiseAncestors(const std::vector<Joint*>& joints, const std::vector<int>& parents,
                    std::size_t i) {
    constexpr unsigned cap = Joint::kHeightCap;
    unsigned h = joints[i]->height < cap ? joints[i]->height + 1u : cap;
    for (int p = parents[i]; p >= 0 && joints[p]->height < h; p = parents[p]) {
        joints[p]->height = static_cast<std::uint8_t>(h);
        h = h < cap ? h + 1 : cap;
    }
}

}  // namespace

SkeletalModel::~SkeletalModel() {
    destroyJoints();
}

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
    std::swap(m_joints, other.m_joints);
    std::swap(m_rootJoint, other.m_rootJoint);
    std::swap(m_matrixStack, other.m_matrixStack);
    std::swap(m_data, other.m_data);
    std::swap(m_angles, other.m_angles);
    std::swap(m_boneAxes, other.m_boneAxes);
    std::swap(m_source, other.m_source);
    jointMatList.swap(other.jointMatList);
    boneMatList.swap(other.boneMatList);
}

void SkeletalModel::destroyJoints() {
    const skel::detail::JointAllocationScope pools;  // One lock, not one a joint.
    for (Joint* j : m_joints) {
        delete j;
    }
    m_joints.clear();
    m_rootJoint = nullptr;
}

bool SkeletalModel::loadSkeleton(const char* filename, skel::Diagnostic* diag) {
    skel::Diagnostic local;
    skel::Diagnostic& d = diag ? *diag : local;
    if (!filename) {
        return skel::fail(&d, "(null)", 0, "no file name given");
    }
    skel::detail::FileBytes text;
    if (!skel::detail::readFileBytes(filename, skel::kMaxFileBytes, text, d)) {
        return false;
    }
    return loadSkeletonFromText(text.view(), filename, &d);
}

bool SkeletalModel::loadSkeletonFromText(std::string_view text, std::string_view name,
                                         skel::Diagnostic* diag) {
    skel::Diagnostic local;
    skel::SkelData data;
    if (!skel::parseSkel(text, name, data, diag ? *diag : local)) {
        return false;
    }

    // Build the whole new model aside, then swap it in: a failure above (or an
    // allocation failure here) leaves *this untouched.
    SkeletalModel next;
    const std::size_t n = data.size();
    {
        const skel::detail::JointAllocationScope pools;  // One lock, not one a joint.
        // The joints, in file order, and their children lists: each list gets
        // its exact size up front, one allocation per parent instead of a
        // chain of regrowths. And each joint its height.
        std::vector<std::uint32_t> childCount;
        skel::detail::reserveLarge(childCount, n);
        childCount.assign(n, 0);
        bool parentsFirst = true;
        for (std::size_t i = 0; i < n; ++i) {
            const int p = data.parents[i];
            if (p >= 0) {
                ++childCount[p];
                parentsFirst = parentsFirst && static_cast<std::size_t>(p) < i;
            }
        }
        if (parentsFirst) {
            heightsOfParentsFirst(data.parents, childCount);
        }
        skel::detail::reserveLarge(next.m_joints, n);
        for (std::size_t i = 0; i < n; ++i) {
            Joint* joint = new Joint;
            next.m_joints.push_back(joint);
            joint->index = static_cast<int>(i);
            joint->height = static_cast<std::uint8_t>(childCount[i] >> kHeightShift);
            joint->transform[3] = glm::vec4(data.offsets[i], 1.0f);
            if (const std::uint32_t count = childCount[i] & kCountMask; count > 0) {
                joint->children.reserve(count);
            }
            // A file that names every parent first (nearly all do) links each
            // joint while both it and its parent are fresh in the cache; the
            // children still land in file order.
            if (parentsFirst && data.parents[i] >= 0) {
                next.m_joints[data.parents[i]]->children.push_back(joint);
            }
        }
        if (!parentsFirst) {
            for (std::size_t i = 0; i < n; ++i) {
                if (data.parents[i] >= 0) {
                    next.m_joints[data.parents[i]]->children.push_back(next.m_joints[i]);
                    raiseAncestors(next.m_joints, data.parents, i);
                }
            }
        }
    }
    next.m_rootJoint = next.m_joints[data.root];
    // Offsets never change after a load, so neither do the bones' local
    // matrices: their two rotated axes are kept, the rest is the offset.
    skel::detail::reserveLarge(next.m_boneAxes, n);
    next.m_boneAxes.resize(n);
    skel::detail::makeBoneAxes(data.offsets.data(), n, next.m_boneAxes.data());
    next.m_data = std::move(data);
    next.m_source = std::string(name);
    swap(next);  // The lists come over empty: computeTransforms() fills them.
    return true;
}

void SkeletalModel::computeTransforms() {
    // Every entry is written by the traversal: only the sizes need setting.
    skel::detail::reserveLarge(jointMatList, m_joints.size());
    skel::detail::reserveLarge(boneMatList, boneCount());
    jointMatList.resize(m_joints.size());
    boneMatList.resize(boneCount());
    if (!m_rootJoint) {
        return;
    }
    // One stack kept between calls, with room for the deepest joint: the
    // recursion's copies push into it without ever reallocating.
    m_matrixStack.clear();
    m_matrixStack.reserve(static_cast<std::size_t>(maxDepth()) + 1);
    // Joints and bones in one walk: a joint's world matrix is on top of the
    // stack for both.
    skel::detail::walkTransforms(walkLists(true, true), m_rootJoint, m_matrixStack);
}

skel::detail::WalkLists SkeletalModel::walkLists(bool joints, bool bones) {
    return {jointMatList.data(), boneMatList.data(), m_boneAxes.data(), m_data.root, joints, bones};
}

// The assignment's two recursions are the one walk, which writes the joints'
// matrices, the bones' or (computeTransforms) both.
void SkeletalModel::computeJointTransforms(Joint* joint, MatrixStack matrixStack) {
    skel::detail::walkTransforms(walkLists(true, false), joint, std::move(matrixStack));
}

void SkeletalModel::computeBoneTransforms(Joint* joint, MatrixStack matrixStack) {
    skel::detail::walkTransforms(walkLists(false, true), joint, std::move(matrixStack));
}

int SkeletalModel::boneChild(std::size_t bone) const {
    const int k = static_cast<int>(bone);
    return k < m_data.root ? k : k + 1;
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
    if (!std::isfinite(angleX) || !std::isfinite(angleY) || !std::isfinite(angleZ)) {
        return skel::fail(diag, m_source, 0, "joint angles must be finite numbers of degrees");
    }
    setRotation(jointIndex, glm::vec3(angleX, angleY, angleZ));
    computeTransforms();
    return true;
}

// Replaces the rotation part of the joint's local transform; the translation
// column (the .skel offset) is never touched.
void SkeletalModel::setRotation(int joint, const glm::vec3& degrees) {
    if (m_angles.empty()) {  // The first turn: every other joint's angles are zero.
        skel::detail::reserveLarge(m_angles, m_joints.size());
        m_angles.assign(m_joints.size(), glm::vec3(0.0f));
    }
    const glm::mat3 r = skel::eulerXYZDegrees(degrees);
    glm::mat4& t = m_joints[joint]->transform;
    t[0] = glm::vec4(r[0], 0.0f);
    t[1] = glm::vec4(r[1], 0.0f);
    t[2] = glm::vec4(r[2], 0.0f);
    m_angles[joint] = degrees;
}

skel::Pose SkeletalModel::pose() const {
    if (m_angles.empty()) {
        return skel::Pose{std::vector<glm::vec3>(m_joints.size(), glm::vec3(0.0f))};
    }
    return skel::Pose{m_angles};
}

bool SkeletalModel::applyPose(const skel::Pose& pose, skel::Diagnostic* diag) {
    if (pose.angles.size() != m_joints.size()) {
        return skel::fail(diag, m_source, 0,
                          "the pose has " + std::to_string(pose.angles.size()) +
                              " joints but the skeleton has " + std::to_string(m_joints.size()));
    }
    for (const glm::vec3& a : pose.angles) {
        if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.z)) {
            return skel::fail(diag, m_source, 0, "joint angles must be finite numbers of degrees");
        }
    }
    for (std::size_t i = 0; i < m_joints.size(); ++i) {
        setRotation(static_cast<int>(i), pose.angles[i]);
    }
    computeTransforms();
    return true;
}

bool SkeletalModel::loadPose(const char* filename, skel::Diagnostic* diag) {
    skel::Diagnostic local;
    skel::Diagnostic& d = diag ? *diag : local;
    if (!filename) {
        return skel::fail(&d, "(null)", 0, "no file name given");
    }
    std::string text;
    if (!skel::readTextFile(filename, skel::kMaxPoseFileBytes, text, d)) {
        return false;
    }
    return loadPoseFromText(text, filename, &d);
}

bool SkeletalModel::loadPoseFromText(std::string_view text, std::string_view name,
                                     skel::Diagnostic* diag) {
    skel::Diagnostic local;
    skel::Diagnostic& d = diag ? *diag : local;
    skel::Pose pose;
    if (!skel::parsePose(text, name, m_joints.size(), pose, d)) {
        return false;
    }
    return applyPose(pose, &d);
}

bool SkeletalModel::savePose(const char* filename, skel::Diagnostic* diag) const {
    skel::Diagnostic local;
    return skel::writeFileAtomically(filename, skel::formatPose(pose()), diag ? *diag : local);
}
