#include "app/Session.h"

#include <cmath>

namespace skel::app {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Pose restPose(std::size_t joints) {
    return Pose{std::vector<glm::vec3>(joints, glm::vec3(0.0f))};
}

}  // namespace

void Session::tell(std::string text, bool error) {
    m_message = std::move(text);
    m_error = error;
}

bool Session::openSkeletonText(std::string_view text, std::string_view name) {
    Diagnostic d;
    return m_model.loadSkeletonFromText(text, name, &d) ? adoptSkeleton() : failWith(d);
}

bool Session::openSkeleton(const std::string& path) {
    Diagnostic d;
    return m_model.loadSkeleton(path.c_str(), &d) ? adoptSkeleton() : failWith(d);
}

// After a new skeleton is in (with its matrices): a new history, nothing
// selected.
bool Session::adoptSkeleton() {
    m_history.clear();
    m_selected = -1;
    ++m_version;
    tell("Loaded " + m_model.sourceName() + " (" + std::to_string(m_model.jointCount()) +
             " joints).",
         false);
    return true;
}

bool Session::failWith(const Diagnostic& d) {
    tell(d.str(), true);
    return false;
}

bool Session::openPose(const std::string& path) {
    const Pose before = m_model.pose();
    Diagnostic d;
    if (!m_model.loadPose(path.c_str(), &d)) {
        return failWith(d);
    }
    m_history.record(before, m_model.pose());
    ++m_version;
    tell("Applied pose " + path + ".", false);
    return true;
}

bool Session::openFile(const std::string& path) {
    if (endsWith(path, ".skel") || endsWith(path, ".bvh") || endsWith(path, ".BVH")) {
        return openSkeleton(path);
    }
    if (endsWith(path, ".pose")) {
        return openPose(path);
    }
    tell(path + ": error: not a .skel, .bvh or .pose file; nothing was loaded", true);
    return false;
}

bool Session::savePose(const std::string& path) {
    Diagnostic d;
    if (!m_model.savePose(path.c_str(), &d)) {
        return failWith(d);
    }
    tell("Saved the pose to " + path + ".", false);
    return true;
}

bool Session::applyPose(const Pose& pose) {
    Diagnostic d;
    if (!m_model.applyPose(pose, &d)) {
        return failWith(d);
    }
    ++m_version;
    return true;
}

bool Session::setJoint(int joint, const glm::vec3& degrees) {
    const Pose before = m_model.pose();
    Diagnostic d;
    if (!m_model.setJointTransform(joint, degrees.x, degrees.y, degrees.z, &d)) {
        tell(d.message, true);
        return false;
    }
    m_history.record(before, m_model.pose());
    ++m_version;
    return true;
}

void Session::resetJoint(int joint) {
    if (setJoint(joint, glm::vec3(0.0f))) {
        tell("Joint " + std::to_string(joint) + " reset.", false);
    }
}

void Session::resetAll() {
    const Pose before = m_model.pose();
    if (applyPose(restPose(m_model.jointCount()))) {
        m_history.record(before, m_model.pose());
        tell("Every joint at rest.", false);
    }
}

void Session::beginEdit() {
    m_history.begin(m_model.pose());
}

void Session::editJoint(int joint, const glm::vec3& degrees) {
    if (m_model.setJointTransform(joint, degrees.x, degrees.y, degrees.z)) {
        ++m_version;
    }
}

void Session::endEdit() {
    m_history.end(m_model.pose());
}

bool Session::undo() {
    Pose pose = m_model.pose();
    if (!m_history.undo(pose)) {
        tell("Nothing to undo.", false);
        return false;
    }
    applyPose(pose);
    tell("Undone.", false);
    return true;
}

bool Session::redo() {
    Pose pose = m_model.pose();
    if (!m_history.redo(pose)) {
        tell("Nothing to redo.", false);
        return false;
    }
    applyPose(pose);
    tell("Redone.", false);
    return true;
}

void Session::select(int joint) {
    if (joint >= -1 && joint < static_cast<int>(m_model.jointCount())) {
        m_selected = joint;
    }
}

}  // namespace skel::app
