#include "Textbook.h"

#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "skeleton/model/SkeletalModel.h"

namespace skelbench {

void textbookJoints(TextbookJoint* joint, VectorStack stack, std::vector<glm::mat4>& out) {
    stack.push(joint->transform);
    out.push_back(stack.top());
    for (TextbookJoint* child : joint->children) {
        textbookJoints(child, stack, out);
    }
    stack.pop();
}

void textbookBones(TextbookJoint* joint, VectorStack stack, std::vector<glm::mat4>& out) {
    stack.push(joint->transform);
    for (TextbookJoint* child : joint->children) {
        const glm::vec3 offset(child->transform[3]);
        const float d = glm::length(offset);
        glm::mat4 rotate(1.0f);
        if (d > 0.0f) {
            const glm::vec3 z = glm::normalize(offset);
            glm::vec3 r(0.0f, 0.0f, 1.0f);
            if (glm::length(glm::cross(z, r)) < 1e-4f) {
                r = glm::vec3(0.0f, 1.0f, 0.0f);
            }
            const glm::vec3 y = glm::normalize(glm::cross(z, r));
            const glm::vec3 x = glm::normalize(glm::cross(y, z));
            rotate = glm::mat4(glm::vec4(x, 0.0f), glm::vec4(y, 0.0f), glm::vec4(z, 0.0f),
                               glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
        }
        stack.push(rotate);
        stack.push(glm::scale(glm::mat4(1.0f), glm::vec3(0.01f, 0.01f, d)));
        stack.push(glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 0.5f)));
        out.push_back(stack.top());
        stack.pop();
        stack.pop();
        stack.pop();
        textbookBones(child, stack, out);
    }
    stack.pop();
}

TextbookModel::~TextbookModel() {
    for (TextbookJoint* j : m_joints) {
        delete j;
    }
}

void TextbookModel::loadSkeleton(const char* filename) {
    std::ifstream in(filename);
    float tx, ty, tz;
    int parent;
    while (in >> tx >> ty >> tz >> parent) {
        TextbookJoint* joint = new TextbookJoint;
        joint->transform = glm::translate(glm::mat4(1.0f), glm::vec3(tx, ty, tz));
        m_joints.push_back(joint);
        if (parent == -1) {
            m_rootJoint = joint;
        } else {
            m_joints[static_cast<std::size_t>(parent)]->children.push_back(joint);
        }
    }
}

void TextbookModel::copyFrom(const SkeletalModel& model) {
    for (std::size_t i = 0; i < model.jointCount(); ++i) {
        TextbookJoint* joint = new TextbookJoint;
        joint->transform = model.joint(i).transform;
        m_joints.push_back(joint);
    }
    for (std::size_t i = 0; i < model.jointCount(); ++i) {
        const int p = model.parent(static_cast<int>(i));
        if (p < 0) {
            m_rootJoint = m_joints[i];
        } else {
            m_joints[static_cast<std::size_t>(p)]->children.push_back(m_joints[i]);
        }
    }
}

void TextbookModel::computeTransforms() {
    jointMatList.clear();
    boneMatList.clear();
    if (m_rootJoint) {
        textbookJoints(m_rootJoint, VectorStack(), jointMatList);
        textbookBones(m_rootJoint, VectorStack(), boneMatList);
    }
}

}  // namespace skelbench
