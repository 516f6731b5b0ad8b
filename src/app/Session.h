// Session: what the viewer has open and what the user did to it - the model,
// the selected joint, undo/redo, and the last message - with no window and no
// GL in it. Every way the window changes the model goes through here (the
// panel, the 'c' prompt, drags, dropped files), so each one is undoable, and
// a failure anywhere leaves the model and pose exactly as they were.
#pragma once

#include <cstdint>
#include <string>

#include "app/PoseHistory.h"
#include "skeleton/SkeletalModel.h"

namespace skel::app {

class Session {
  public:
    const SkeletalModel& model() const { return m_model; }

    // Replace the skeleton (pose at rest, history and selection cleared).
    bool openSkeleton(const std::string& path);
    bool openSkeletonText(std::string_view text, std::string_view name);
    // Apply a .pose file as one undo step.
    bool openPose(const std::string& path);
    // .skel, .bvh or .pose, by the file's extension (a dropped file, say).
    bool openFile(const std::string& path);
    // Write the current pose (atomically).
    bool savePose(const std::string& path);

    // One joint's angles as one undo step.
    bool setJoint(int joint, const glm::vec3& degrees);
    void resetJoint(int joint);
    void resetAll();

    // A continuous change (a slider or Ctrl drag): begin, any number of
    // edits, end - one undo step in all.
    void beginEdit();
    void editJoint(int joint, const glm::vec3& degrees);
    void endEdit();

    bool undo();
    bool redo();
    const PoseHistory& history() const { return m_history; }

    int selected() const { return m_selected; }
    void select(int joint);  // -1 deselects; out of range is ignored

    // The last thing worth telling the user, and whether it is an error.
    const std::string& message() const { return m_message; }
    bool messageIsError() const { return m_error; }

    // Increases whenever the skeleton or its pose changes (the window redraws).
    std::uint64_t version() const { return m_version; }

  private:
    bool applyPose(const Pose& pose);
    bool adoptSkeleton();
    bool failWith(const Diagnostic& d);
    void tell(std::string text, bool error);

    SkeletalModel m_model;
    PoseHistory m_history;
    int m_selected = -1;
    std::string m_message;
    bool m_error = false;
    std::uint64_t m_version = 0;
};

}  // namespace skel::app
