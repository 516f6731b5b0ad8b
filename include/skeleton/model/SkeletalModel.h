// SkeletalModel: a joint tree loaded from a .skel or BVH file, its pose and
// motion, and the world matrices of its joints and bones (the assignment's
// central class).
//
// Data flow: file text -> parseSkel / parseBvh -> SkelData (+ Clip) -> a tree
// of Joint owned by the model -> computeTransforms() -> jointMatList /
// boneMatList, which the renderer draws as spheres and cylinders.
//
// Every operation that takes outside input validates it completely first and
// changes nothing when it fails: a failed load keeps the previous skeleton, a
// bad joint index, angle or frame keeps the previous pose.
#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "skeleton/formats/Diagnostic.h"
#include "skeleton/formats/GltfFile.h"
#include "skeleton/formats/Pose.h"
#include "skeleton/formats/SkelData.h"
#include "skeleton/model/Clip.h"
#include "skeleton/model/Joint.h"
#include "skeleton/model/MatrixStack.h"

namespace skel {

// Radius of the cylinder drawn for each bone, in model units.
inline constexpr float kBoneRadius = 0.01f;

// The bone's local matrix in its parent joint's frame, for a child at `offset`:
// maps the unit cylinder (radius 1, height 1, centred at the origin, axis z) to
// a cylinder of radius kBoneRadius from the origin to `offset`. As section 3.2
// builds it: translate z by 0.5, scale (r, r, d), then rotate z onto the
// offset direction with y = (z x r).normalized(), x = (y x z).normalized(),
// r = (0,0,1) - or (0,1,0) when the offset is (anti)parallel to that. A
// zero-length offset, or one shorter than kShortestBone (whose normalisation
// would overflow a float), gives the zero scale: finite, and it draws nothing.
inline constexpr float kShortestBone = 1e-15f;
glm::mat4 boneLocalMatrix(const glm::vec3& offset);

}  // namespace skel

class SkeletalModel {
  public:
    SkeletalModel() = default;
    SkeletalModel(const SkeletalModel&) = delete;
    SkeletalModel& operator=(const SkeletalModel&) = delete;
    SkeletalModel(SkeletalModel&& other) noexcept;
    SkeletalModel& operator=(SkeletalModel&& other) noexcept;
    ~SkeletalModel() = default;

    // Loads a skeleton file, replacing the current skeleton: BVH when the text
    // starts with HIERARCHY (after an optional BOM and blank lines), glTF when
    // it is a GLB or a JSON object (skel::isGltfText; read with default
    // skel::GltfOptions), .skel otherwise. The pose is the rest pose, or the clip's frame 0, and
    // the matrices are computed. On failure returns false, fills *diag and leaves the model exactly
    // as it was. The file is read as Files.h reads inputs
    // ("-" is standard input, named <stdin>); a .skel file no further than
    // its first bad line.
    bool loadSkeleton(const char* filename, skel::Diagnostic* diag = nullptr);
    // The same, with the choices skel::GltfOptions makes for a glTF file
    // (which skin, which animation, which rate); other formats ignore them. With a .bvh, .gltf or
    // .glb name and content that fits no format, the message names that format
    // (skel::contentFitsNoFormat).
    bool loadSkeleton(const char* filename, const skel::GltfOptions& gltf,
                      skel::Diagnostic* diag = nullptr);

    // The same for text already in memory; `name` is used in messages.
    bool loadSkeletonFromText(std::string_view text, std::string_view name,
                              skel::Diagnostic* diag = nullptr);

    // The same for records already parsed, which both loaders end with. A
    // SkelData without names and channels is a .skel one (joint0, joint1, ...;
    // skelChannels()). `clip` is empty or has every channel's value in every
    // frame.
    bool loadSkeletonData(skel::SkelData data, skel::Clip clip, std::string_view name,
                          skel::Diagnostic* diag = nullptr);

    // Fills jointMatList and boneMatList from the current tree and pose:
    // jointCount() and boneCount() entries. An empty model yields empty lists.
    void computeTransforms();

    // The assignment's recursive steps, from `joint` (rootJoint(), or any
    // joint(i)) down, each pushing the joint's transform on its own copy of
    // the stack (copies are O(1), see MatrixStack.h). They read the joints and
    // write only into lists that must already have their sizes
    // (computeTransforms() sets them):
    //   jointMatList[i]  world matrix of joint i (file order); world =
    //                    parent's world * local.
    //   boneMatList[k]   the bone from joint parent(c) to joint c, where c is
    //                    the k-th non-root joint in file order (boneChild(k)):
    //                    parent's world * boneLocalMatrix(c's translation).
    void computeJointTransforms(const Joint* joint, MatrixStack matrixStack);
    void computeBoneTransforms(const Joint* joint, MatrixStack matrixStack);

    // SETS joint i's rotation from its X, Y and Z rotation channel values
    // (degrees) composed in the joint's own order (skel::rotationDegrees): for
    // a .skel joint R = Rz(angleZ) * Ry(angleY) * Rx(angleX). Keeps the
    // joint's translation; never accumulates. Then recomputes transforms. A
    // bad index, a non-finite angle, a joint without rotation channels (an
    // End Site), or a nonzero angle for an axis the joint has no channel of
    // changes nothing.
    bool setJointTransform(int jointIndex, float angleX, float angleY, float angleZ,
                           skel::Diagnostic* diag = nullptr);

    // The rotation channel values of every joint (x, y, z degrees; zero for a
    // joint without rotations), and setting them all at once (the pose's size
    // must equal jointCount(); a joint without rotations must get zeros).
    skel::Pose pose() const;
    bool applyPose(const skel::Pose& pose, skel::Diagnostic* diag = nullptr);

    // .pose files, whose lines name a joint by index or by name: validated
    // whole before any joint changes; saving is atomic and starts the file
    // with the header "# pose for NAME (N joints)" (skel::poseHeader of
    // sourceName()). A pose whose header names another skeleton, or another
    // joint count, still loads when it fits, and *warnings (replaced) gets
    // one "FILE:LINE: warning: ..." line for it; when it does not fit, the
    // error names the skeleton the header records.
    bool loadPose(const char* filename, skel::Diagnostic* diag = nullptr,
                  std::vector<std::string>* warnings = nullptr);
    bool loadPoseFromText(std::string_view text, std::string_view name,
                          skel::Diagnostic* diag = nullptr,
                          std::vector<std::string>* warnings = nullptr);
    bool savePose(const char* filename, skel::Diagnostic* diag = nullptr) const;
    // The .pose text savePose writes: the header, then one line per joint,
    // a named (BVH) joint's name after it as a comment.
    std::string poseText() const;

    // The motion loaded with the skeleton; empty for a .skel model.
    const skel::Clip& clip() const { return m_clip; }

    // Samples frame `frame` (0-based) of the clip exactly: every joint's
    // transform from that frame's channel values, which pose() then holds.
    // Out of range (any frame of a model without a clip) changes nothing.
    bool setFrame(int frame, skel::Diagnostic* diag = nullptr);

    // Samples the clip `seconds` after its first frame, clamped to its ends:
    // between two frames, translations are interpolated linearly and
    // rotations by quaternion slerp along the shorter arc; on a frame this is
    // setFrame. pose() then holds the nearest frame's values. Does nothing
    // without a clip or for a non-finite time.
    void setTime(double seconds);

    // Writes the current rotation values (pose()) into frame `frame` of the
    // clip, so that sampling the frame again gives this pose: each joint's
    // rotation channels get its angles, position channels keep their values.
    // An edit made on a frame becomes part of the motion that playback shows
    // and export writes. Out of range changes nothing.
    bool storePose(int frame, skel::Diagnostic* diag = nullptr);

    // Replaces a BVH model's clip with another of at least one frame, checked
    // as a load checks one (the same channels, every value finite, a positive
    // frame time): what edits over a range and clip operations make. The pose
    // is left as it is (setFrame then shows the new clip). On failure, or for
    // a .skel model, returns false and changes nothing.
    bool replaceClip(skel::Clip clip, skel::Diagnostic* diag = nullptr);

    std::size_t jointCount() const { return m_joints.size(); }
    std::size_t boneCount() const { return m_joints.empty() ? 0 : m_joints.size() - 1; }
    bool empty() const { return m_joints.empty(); }
    int parent(int joint) const { return m_data.parents[joint]; }
    int depth(int joint) const { return m_data.depths[joint]; }
    int maxDepth() const { return m_data.maxDepth; }
    int rootIndex() const { return m_data.root; }
    glm::vec3 offset(int joint) const { return m_joints[joint]->offset; }
    const std::string& jointName(int joint) const { return m_joints[joint]->name; }
    glm::vec3 jointAngles(int joint) const { return m_angles[joint]; }
    // The joint called `name`: its index, -1 when none is, -2 when several are.
    // O(n log n) a call; for many names keep a skel::JointNames of the names.
    int findJoint(std::string_view name) const;
    // The joint at the child end of bone k, and the bone ending at a
    // non-root joint (boneOf(boneChild(k)) == k).
    int boneChild(std::size_t bone) const;
    std::size_t boneOf(int joint) const;
    // The name the skeleton was loaded under (a path, or the given name).
    const std::string& sourceName() const { return m_source; }
    // The format it came in: a .skel model keeps the assignment's view and
    // sizes, a BVH figure is framed to fit (render::fitView).
    enum class Format { kSkel, kBvh };
    Format format() const { return m_format; }
    // What the last successful load warned of, one "FILE:LINE: warning: ..."
    // line each (a BVH frame time of 0, rows past the frame count).
    const std::vector<std::string>& loadWarnings() const { return m_warnings; }

    // Joint `index` (0 <= index < jointCount(), file order) and the root, for
    // reading: the model hands out no mutable joint, and changes them only
    // through the calls above, which keep their angles in step. The
    // references stay valid until the next load or move.
    const Joint& joint(std::size_t index) const { return *m_joints[index]; }
    const Joint* rootJoint() const { return m_rootJoint; }

    std::vector<glm::mat4> jointMatList;
    std::vector<glm::mat4> boneMatList;

  private:
    bool buildFrom(skel::SkelData& data, skel::Clip& clip, std::string_view name,
                   skel::Diagnostic& diag);
    void setRotation(Joint& joint, const glm::vec3& degrees);
    std::vector<skel::PoseJoint> poseJoints() const;
    bool applyLoadedPose(bool parsed, const skel::Pose& pose, const skel::PoseOrigin& origin,
                         std::string_view name, skel::Diagnostic& d,
                         std::vector<std::string>* warnings);
    void updateBoneLocal(const Joint& joint);
    void swap(SkeletalModel& other) noexcept;

    // The joints, stored parents first in the order the recursion visits
    // them; m_joints[i] points at joint i of the file.
    std::vector<Joint> m_storage;
    std::vector<Joint*> m_joints;
    Joint* m_rootJoint = nullptr;
    MatrixStack m_matrixStack;
    skel::SkelData m_data;            // Parents, lines and depths; the rest is in the joints.
    std::vector<glm::vec3> m_angles;  // Rotation channel values (x, y, z) per joint.
    // boneLocalMatrix of each bone's child's translation, by bone.
    std::vector<glm::mat4> m_boneLocals;
    skel::Clip m_clip;
    std::string m_source;
    Format m_format = Format::kSkel;
    std::vector<std::string> m_warnings;
};
