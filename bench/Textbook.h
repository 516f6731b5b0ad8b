// The textbook baseline: the assignment as a course solution writes it, to
// measure the project against in the same run. A stack that is a
// std::vector<glm::mat4> passed by value (copied at every call), matrices
// appended with push_back, each bone built by the recipe of section 3.2 with
// glm::cross and glm::normalize, and a loader that reads with ifstream >>.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

class SkeletalModel;

namespace skelbench {

// The assignment's Joint, as the student declares it.
struct TextbookJoint {
    glm::mat4 transform{1.0f};
    std::vector<TextbookJoint*> children;
};

// The stack of section 2.2, kept in a vector: top() is the product of every
// push, the identity when none.
struct VectorStack {
    std::vector<glm::mat4> m{glm::mat4(1.0f)};
    void push(const glm::mat4& x) { m.push_back(m.back() * x); }
    void pop() { m.pop_back(); }
    const glm::mat4& top() const { return m.back(); }
};

// World matrices of `joint` and its subtree, appended in pre-order.
void textbookJoints(TextbookJoint* joint, VectorStack stack, std::vector<glm::mat4>& out);

// The bones of `joint`'s subtree, appended by child in pre-order: for each
// child, the parent's world times rotate * scale(r, r, d) * translate(0, 0, 0.5),
// three pushes as the recipe lists them.
void textbookBones(TextbookJoint* joint, VectorStack stack, std::vector<glm::mat4>& out);

// The textbook SkeletalModel: joints by `new`, lists by push_back.
struct TextbookModel {
    std::vector<TextbookJoint*> m_joints;
    TextbookJoint* m_rootJoint = nullptr;
    std::vector<glm::mat4> jointMatList;
    std::vector<glm::mat4> boneMatList;

    TextbookModel() = default;
    TextbookModel(const TextbookModel&) = delete;
    TextbookModel& operator=(const TextbookModel&) = delete;
    ~TextbookModel();

    // ifstream >> tx >> ty >> tz >> parent, a new Joint translated by the
    // offset, pushed onto its parent's children; no validation.
    void loadSkeleton(const char* filename);

    // The same tree and local transforms as `model`'s (file order).
    void copyFrom(const SkeletalModel& model);

    // Clears both lists and fills them by the two recursions.
    void computeTransforms();
};

}  // namespace skelbench
