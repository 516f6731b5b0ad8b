// SkeletalModel: a joint tree loaded from a .skel file, its pose, and the
// world matrices of its joints and bones (the assignment's central class).
//
// Data flow: .skel text -> parseSkel (SkelFile.h) -> a tree of Joint owned by
// the model -> computeTransforms() -> jointMatList / boneMatList, which the
// renderer draws as spheres and cylinders.
//
// Every operation that takes outside input validates it completely first and
// changes nothing when it fails: a failed load keeps the previous skeleton, a
// bad joint index or angle keeps the previous pose.
#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "skeleton/Diagnostic.h"
#include "skeleton/Joint.h"
#include "skeleton/Mat4Product.h"
#include "skeleton/MatrixStack.h"
#include "skeleton/Pose.h"
#include "skeleton/SkelFile.h"

namespace skel {

namespace detail {
struct WalkLists;  // src/core/TransformWalk.h
}

// Radius of the cylinder drawn for each bone, in model units.
inline constexpr float kBoneRadius = 0.01f;

// The bone's local matrix in its parent joint's frame, for a child at `offset`:
// maps the unit cylinder (radius 1, height 1, centred at the origin, axis z) to
// a cylinder of radius kBoneRadius from the origin to `offset`. As section 3.2
// builds it: translate z by 0.5, scale (r, r, d), then rotate z onto the
// offset direction with y = (z x r).normalized(), x = (y x z).normalized(),
// r = (0,0,1) - or (0,1,0) when the offset is (anti)parallel to that. A
// zero-length offset gives the zero scale: finite, and it draws nothing.
glm::mat4 boneLocalMatrix(const glm::vec3& offset);

}  // namespace skel

class SkeletalModel {
  public:
    SkeletalModel() = default;
    ~SkeletalModel();
    SkeletalModel(const SkeletalModel&) = delete;
    SkeletalModel& operator=(const SkeletalModel&) = delete;
    SkeletalModel(SkeletalModel&& other) noexcept;
    SkeletalModel& operator=(SkeletalModel&& other) noexcept;

    // Loads a .skel file, replacing the current skeleton and resetting the pose
    // to rest. On failure returns false, fills *diag and leaves the model
    // exactly as it was. A load does not compute transforms: it leaves
    // jointMatList and boneMatList empty until computeTransforms() (or a pose
    // change, which computes them) fills them. So does the assignment, where
    // loadSkeleton builds the tree and draw() computes the matrices; reading
    // the file and checking it (skeleton-cli check) needs no matrices.
    bool loadSkeleton(const char* filename, skel::Diagnostic* diag = nullptr);

    // The same for .skel text already in memory; `name` is used in messages.
    bool loadSkeletonFromText(std::string_view text, std::string_view name,
                              skel::Diagnostic* diag = nullptr);

    // Fills jointMatList and boneMatList from the current tree and pose:
    // jointCount() and boneCount() entries. An empty model yields empty lists.
    void computeTransforms();

    // The assignment's recursive steps. Each pushes `joint`'s transform on
    // its own copy of the stack (copies are O(1), see MatrixStack.h) and
    // recurses into the children (a child whose subtree is at most five
    // joints tall, as Joint::height says, an only child, and the last child,
    // without a call of their own: src/core/TransformWalk.cpp says how),
    // writing into lists that must already have their sizes
    // (computeTransforms() sets them):
    //   jointMatList[i]  world matrix of joint i (file order, whatever order the
    //                    traversal visits); world = parent's world * local.
    //   boneMatList[k]   the bone from joint parent(c) to joint c, where c is
    //                    the k-th non-root joint in file order (boneChild(k)).
    // computeTransforms() does both in one walk of the same recursion (one
    // push per joint instead of two); called from the root with an empty
    // stack, each gives exactly the entries that walk gives.
    void computeJointTransforms(Joint* joint, MatrixStack matrixStack);
    void computeBoneTransforms(Joint* joint, MatrixStack matrixStack);

    // SETS joint i's rotation to R = Rz(angleZ) * Ry(angleY) * Rx(angleX)
    // (degrees) and keeps its translation; it never accumulates. Then
    // recomputes transforms. A bad index or non-finite angle changes nothing.
    bool setJointTransform(int jointIndex, float angleX, float angleY, float angleZ,
                           skel::Diagnostic* diag = nullptr);

    // The current angles of every joint, and applying a whole pose at once
    // (its size must equal jointCount()).
    skel::Pose pose() const;
    bool applyPose(const skel::Pose& pose, skel::Diagnostic* diag = nullptr);

    // .pose files: validated whole before any joint changes; saving is atomic.
    bool loadPose(const char* filename, skel::Diagnostic* diag = nullptr);
    bool loadPoseFromText(std::string_view text, std::string_view name,
                          skel::Diagnostic* diag = nullptr);
    bool savePose(const char* filename, skel::Diagnostic* diag = nullptr) const;

    std::size_t jointCount() const { return m_joints.size(); }
    std::size_t boneCount() const { return m_joints.empty() ? 0 : m_joints.size() - 1; }
    bool empty() const { return m_joints.empty(); }
    int parent(int joint) const { return m_data.parents[joint]; }
    int depth(int joint) const { return m_data.depths[joint]; }
    int maxDepth() const { return m_data.maxDepth; }
    int rootIndex() const { return m_data.root; }
    int sourceLine(int joint) const { return m_data.lines[joint]; }
    glm::vec3 offset(int joint) const { return m_data.offsets[joint]; }
    glm::vec3 jointAngles(int joint) const {
        return m_angles.empty() ? glm::vec3(0.0f) : m_angles[joint];
    }
    // Joint index of the child end of bone k.
    int boneChild(std::size_t bone) const;
    // The name the skeleton was loaded under (a path, or the given name).
    const std::string& sourceName() const { return m_source; }

    // For reading. Change joints only through setJointTransform and
    // applyPose: the model keeps their angles, and its bones' axes (made from
    // the offsets at load), in step with them.
    const std::vector<Joint*>& joints() const { return m_joints; }
    const Joint* rootJoint() const { return m_rootJoint; }

    std::vector<glm::mat4> jointMatList;
    std::vector<glm::mat4> boneMatList;

  private:
    void destroyJoints();
    // The lists a walk of the recursion writes (src/core/TransformWalk.h).
    skel::detail::WalkLists walkLists(bool joints, bool bones);
    void setRotation(int joint, const glm::vec3& degrees);
    void swap(SkeletalModel& other) noexcept;

    std::vector<Joint*> m_joints;  // Owned; index i = joint i.
    Joint* m_rootJoint = nullptr;
    MatrixStack m_matrixStack;
    skel::SkelData m_data;
    // Degrees, per joint; empty (all zero) until a joint is first turned, so
    // that a load does not write them.
    std::vector<glm::vec3> m_angles;
    // Per joint, columns 0 and 1 (the radius-scaled x and y axes) of the
    // boneLocalMatrix of the bone that ends at it; unused for the root.
    std::vector<skel::BoneAxes> m_boneAxes;
    std::string m_source;
};
