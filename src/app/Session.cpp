#include "app/Session.h"

#include <algorithm>
#include <cmath>

#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/Diagnostic.h"
#include "skeleton/formats/Export.h"
#include "skeleton/formats/Files.h"

namespace skel::app {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Pose restPose(std::size_t joints) {
    return Pose{std::vector<glm::vec3>(joints, glm::vec3(0.0f))};
}

// What a mirror did, for the message.
const char* mirrorDone(MirrorMode mode) {
    switch (mode) {
        case MirrorMode::kLeftToRight:
            return "Mirrored the left side onto the right";
        case MirrorMode::kRightToLeft:
            return "Mirrored the right side onto the left";
        case MirrorMode::kFlip:
            return "Swapped the two sides";
    }
    return "Mirrored";
}

}  // namespace

void Session::tell(std::string text, bool error) {
    m_message = std::move(text);
    m_error = error;
}

bool Session::openSkeletonText(std::string_view text, std::string_view name) {
    Diagnostic d;
    return m_model.loadSkeletonFromText(text, name, &d) ? adoptSkeleton("") : failWith(d);
}

bool Session::openSkeleton(const std::string& path, const GltfOptions& gltf) {
    Diagnostic d;
    return m_model.loadSkeleton(path.c_str(), gltf, &d) ? adoptSkeleton(path) : failWith(d);
}

// After a new skeleton is in (with its matrices, on frame 0): a new history
// and player, nothing selected.
bool Session::adoptSkeleton(const std::string& path) {
    m_history.clear();
    m_edits.clear();
    m_selected = -1;
    m_player.setClip(m_model.clip().frameCount, m_model.clip().frameTime);
    m_shownTime = 0.0;
    m_symmetry = findSymmetry(m_model);
    m_limits = JointLimits{};
    m_unsaved = false;
    ++m_version;
    ++m_loads;
    ++m_clipVersion;
    if (!path.empty()) {
        m_recent.erase(std::remove(m_recent.begin(), m_recent.end(), path), m_recent.end());
        m_recent.insert(m_recent.begin(), path);
        m_recent.resize(std::min(m_recent.size(), kRecent));
    }
    std::string text =
        "Loaded " + m_model.sourceName() + " (" + skel::counted(m_model.jointCount(), "joint");
    if (m_player.hasClip()) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.2f", m_model.clip().duration());
        text += ", " + std::to_string(m_model.clip().frameCount) + " frames, " + seconds + " s";
    }
    tell(text + ").", false);
    return true;
}

bool Session::failWith(const Diagnostic& d) {
    tell(d.str(), true);
    return false;
}

void Session::showFrame() {
    if (!m_player.hasClip()) {
        return;
    }
    const bool between = m_player.playing() && !m_exactFrames;
    const double t = between ? m_player.time() : m_player.frame() * m_player.frameTime();
    if (t == m_shownTime) {
        return;
    }
    if (between) {
        m_model.setTime(t);
    } else {
        m_model.setFrame(m_player.frame());
    }
    m_shownTime = t;
    ++m_version;
}

void Session::showTime(double seconds) {
    if (!m_player.hasClip() || seconds == m_shownTime) {
        return;
    }
    m_model.setTime(seconds);
    m_shownTime = seconds;
    ++m_version;
}

void Session::sampleOther(const std::function<void(SkeletalModel&)>& sample) {
    sample(m_model);
    if (!m_player.hasClip()) {
        return;
    }
    if (m_player.playing() && !m_exactFrames) {
        m_model.setTime(m_shownTime);
    } else {
        m_model.setFrame(m_player.frame());
    }
}

void Session::tick(double wallSeconds) {
    m_player.advance(wallSeconds);
    showFrame();
}

void Session::prepareEdit() {
    if (m_player.playing()) {
        m_player.pause();
    }
    showFrame();
    beginRangeEdit();
}

void Session::changed() {
    if (m_player.hasClip()) {
        storeEdit();
    }
    m_unsaved = true;
    ++m_version;
}

bool Session::openPose(const std::string& path) {
    prepareEdit();
    const Pose before = m_model.pose();
    Diagnostic d;
    std::vector<std::string> warnings;
    if (!m_model.loadPose(path.c_str(), &d, &warnings)) {
        return failWith(d);
    }
    recordChange(before);
    changed();
    m_unsaved = m_player.hasClip();  // Without a clip the pose is the file's now.
    std::string text = "Applied pose " + path +
                       (m_player.hasClip() ? " to frame " + std::to_string(m_player.frame()) + "."
                                           : std::string("."));
    for (const std::string& w : warnings) {
        text += "\n" + w;
    }
    tell(text, false);
    return true;
}

bool Session::opensSkeleton(const std::string& path) {
    return endsWith(path, ".skel") || endsWith(path, ".bvh") || endsWith(path, ".BVH") ||
           endsWith(path, ".gltf") || endsWith(path, ".glb") || endsWith(path, ".GLTF") ||
           endsWith(path, ".GLB");
}

bool Session::openFile(const std::string& path) {
    if (opensSkeleton(path)) {
        return openSkeleton(path);
    }
    if (endsWith(path, ".pose")) {
        return openPose(path);
    }
    if (endsWith(path, ".limits")) {
        return openLimits(path);
    }
    tell(
        path + ": error: not a .skel, .bvh, .gltf, .glb, .pose or .limits file; nothing was loaded",
        true);
    return false;
}

bool Session::openLimits(const std::string& path) {
    Diagnostic d;
    JointLimits limits;
    if (!loadLimits(path, m_model, limits, d)) {
        return failWith(d);
    }
    m_limits = std::move(limits);
    tell("IK drags keep to the limits of " + path + ".", false);
    return true;
}

bool Session::savePose(const std::string& path) {
    Diagnostic d;
    if (!m_model.savePose(path.c_str(), &d)) {
        return failWith(d);
    }
    // A clip's edits are saved only by saveMotion.
    m_unsaved = m_unsaved && m_player.hasClip();
    tell("Saved the pose to " + path + ".", false);
    return true;
}

bool Session::saveMotion(const std::string& path) {
    SkelData data;
    Clip clip;
    exportRecords(m_model, ExportMotion::kAsLoaded, data, clip);
    Diagnostic d;
    if (!writeFileAtomically(path, formatBvh(data, clip), d)) {
        return failWith(d);
    }
    m_unsaved = false;
    tell("Saved the motion (" + counted(static_cast<std::size_t>(clip.frameCount), "frame") +
             ") to " + path + ".",
         false);
    return true;
}

bool Session::applyPose(const Pose& pose) {
    Diagnostic d;
    if (!m_model.applyPose(pose, &d)) {
        return failWith(d);
    }
    changed();
    return true;
}

bool Session::setJoint(int joint, const glm::vec3& degrees) {
    prepareEdit();
    const Pose before = m_model.pose();
    Diagnostic d;
    if (!m_model.setJointTransform(joint, degrees.x, degrees.y, degrees.z, &d)) {
        tell(d.message, true);
        return false;
    }
    recordChange(before);
    changed();
    return true;
}

void Session::resetJoint(int joint) {
    if (setJoint(joint, glm::vec3(0.0f))) {
        tell("Joint " + std::to_string(joint) + " reset.", false);
    }
}

void Session::resetAll() {
    prepareEdit();
    const Pose before = m_model.pose();
    if (applyPose(restPose(m_model.jointCount()))) {
        recordChange(before);
        tell(m_player.hasClip()
                 ? "Every joint at rest in frame " + std::to_string(m_player.frame()) + "."
                 : std::string("Every joint at rest."),
             false);
    }
}

void Session::beginEdit() {
    m_editing = true;
    prepareEdit();
    tell("", false);  // A new change: what was said of the last one is stale.
    if (!m_edits.rangeEdit) {
        m_history.begin(m_model.pose(), editFrame());
    }
}

void Session::editJoint(int joint, const glm::vec3& degrees) {
    if (m_model.setJointTransform(joint, degrees.x, degrees.y, degrees.z)) {
        changed();
    }
}

void Session::editPose(const Pose& pose) {
    if (m_model.applyPose(pose)) {
        changed();
    }
}

bool Session::mirror(MirrorMode mode) {
    prepareEdit();
    Pose mirrored;
    Diagnostic d;
    if (!mirrorPose(m_model, m_symmetry, mode, mirrored, &d)) {
        tell(d.message + "; nothing changed.", true);
        return false;
    }
    const Pose before = m_model.pose();
    if (!applyPose(mirrored)) {
        return false;
    }
    recordChange(before);
    tell(std::string(mirrorDone(mode)) + " (" + m_symmetry.describe() + ").", false);
    return true;
}

void Session::endEdit() {
    endChange();
    m_editing = false;
    ++m_version;  // What waited for the end of the change (the window's trails) is drawn.
}

// Undo and redo go back to the frame the step changed, then swap poses.
bool Session::step(bool undo) {
    if (stepClip(undo)) {
        return true;
    }
    const int frame = undo ? m_history.undoFrame() : m_history.redoFrame();
    const bool any = undo ? m_history.undoSteps() > 0 : m_history.redoSteps() > 0;
    if (!any) {
        tell(undo ? "Nothing to undo." : "Nothing to redo.", false);
        return false;
    }
    if (frame >= 0 && m_player.hasClip()) {
        m_player.seek(frame);
    }
    prepareEdit();
    m_edits.rangeEdit = false;  // A pose step goes back into its own frame.
    Pose pose = m_model.pose();
    undo ? m_history.undo(pose) : m_history.redo(pose);
    applyPose(pose);
    const std::string where = frame >= 0 ? " (frame " + std::to_string(frame) + ")" : "";
    tell((undo ? "Undone" : "Redone") + where + ".", false);
    return true;
}

bool Session::undo() {
    return step(true);
}

bool Session::redo() {
    return step(false);
}

void Session::select(int joint) {
    if (joint >= -1 && joint < static_cast<int>(m_model.jointCount())) {
        m_selected = joint;
    }
}

}  // namespace skel::app
