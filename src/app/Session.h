// Session: what the viewer has open and what the user did to it - the model,
// the selected joint, undo/redo, and the last message - with no window and no
// GL in it. Every way the window changes the model goes through here (the
// panel, the 'c' prompt, drags, dropped files), so each one is undoable, and
// a failure anywhere leaves the model and pose exactly as they were.
//
// A model with a clip is played by the session's Player. Paused, the model
// shows the player's frame exactly and every pose change is stored into that
// frame (SkeletalModel::storePose), or into the timeline's range (below),
// so playback and "Save motion" show and write the edited clip; an edit
// while playing pauses first.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/MotionEdits.h"
#include "app/Player.h"
#include "app/PoseHistory.h"
#include "skeleton/formats/GltfFile.h"
#include "skeleton/model/SkeletalModel.h"
#include "skeleton/posing/Limits.h"
#include "skeleton/posing/Mirror.h"

namespace skel::app {

class Session {
  public:
    const SkeletalModel& model() const { return m_model; }

    // Replace the skeleton (pose at rest, history and selection cleared); a
    // glTF file by `gltf`'s choices (skin, animation, rate).
    bool openSkeleton(const std::string& path, const GltfOptions& gltf = {});
    bool openSkeletonText(std::string_view text, std::string_view name);
    // Apply a .pose file as one undo step.
    bool openPose(const std::string& path);
    // .skel, .bvh, .pose or .limits, by the file's extension (a dropped
    // file, say).
    bool openFile(const std::string& path);
    // Whether openFile(path) opens a skeleton (replacing the model): .skel,
    // .bvh, .gltf or .glb. A .pose or .limits file is applied to it instead.
    static bool opensSkeleton(const std::string& path);
    // IK limits (Limits.h) for the open skeleton, which IK drags keep to; a
    // bad file changes nothing. Opening another skeleton clears them.
    bool openLimits(const std::string& path);
    const JointLimits& limits() const { return m_limits; }
    // Write the current pose (atomically).
    bool savePose(const std::string& path);
    // Write the model and its motion, edits included, as BVH (atomically): a
    // model without a clip as one frame of its current pose.
    bool saveMotion(const std::string& path);
    // Skeleton and motion files opened, the latest first (at most kRecent).
    static constexpr std::size_t kRecent = 8;
    const std::vector<std::string>& recentFiles() const { return m_recent; }
    // Whether the pose or motion changed since it was loaded or last saved
    // (a clip's edits by saveMotion, a pose without a clip by either).
    bool unsaved() const { return m_unsaved; }

    // Playback. The player may be changed directly (play, seek, speed, loop);
    // showFrame() then makes the model show its time: interpolated while
    // playing (unless exactFrames), its frame when paused.
    Player& player() { return m_player; }
    const Player& player() const { return m_player; }
    void setExactFrames(bool exact) { m_exactFrames = exact; }
    bool exactFrames() const { return m_exactFrames; }
    // Moves playback on by `wallSeconds` of the wall clock and shows it.
    void tick(double wallSeconds);
    void showFrame();
    // Shows the clip at `seconds` (interpolated), the player left where it
    // is: a recording's frames. The next showFrame() shows the player's again.
    void showTime(double seconds);
    // Lets `sample` pose the model at other moments of its clip (the onion
    // skin's ghosts, the trails' positions), then shows the session's moment
    // again exactly as before (edits are stored in the clip); the version
    // does not change.
    void sampleOther(const std::function<void(SkeletalModel&)>& sample);
    // The clip frame that edits change: the player's; -1 without a clip.
    int editFrame() const { return m_player.hasClip() ? m_player.frame() : -1; }

    // One joint's angles as one undo step.
    bool setJoint(int joint, const glm::vec3& degrees);
    void resetJoint(int joint);
    void resetAll();

    // A continuous change (a slider or Ctrl drag): begin, any number of
    // edits, end - one undo step in all.
    void beginEdit();
    void editJoint(int joint, const glm::vec3& degrees);
    void editPose(const Pose& pose);  // The whole pose (an IK drag).
    void endEdit();

    // The figure's mirror symmetry, found from its rest pose when opened.
    const Symmetry& symmetry() const { return m_symmetry; }
    // Mirrors the pose (a clip: this frame) as one undo step; without a
    // symmetry says so and changes nothing.
    bool mirror(MirrorMode mode);

    // ---- Motion beyond one frame (SessionMotion.cpp; docs/editing.md).
    // The timeline's range (frames, both included, clamped to the clip and
    // put in order), eased by easeIn/easeOut frames. While the current frame
    // is inside it, every pose change (a slider, a drag, IK, c, mirror, a
    // reset, a pose file) goes into the range as one undo step; outside it,
    // or with no range, into the current frame only.
    void setRange(int first, int last);
    void setEases(int easeIn, int easeOut);
    void clearRange();
    const MotionEdits& motionEdits() const { return m_edits; }
    // Keys the pose at the current frame (posing/Keys.h: over the clip as a
    // layer). A figure without motion first gets a clip of kNewClipFrames
    // frames at rest, shaped as BVH export shapes it; its undo history then
    // starts anew. Moving and deleting a key re-applies the keys to the clip
    // they were made over (MotionEdits.h says what happens to other edits).
    bool keyPose();
    bool deleteKey(int frame);
    bool moveKey(int from, int to);
    // Clip operations, each one undo step: trim to the range (which is then
    // cleared), reverse, resample to `fps` (as the viewer samples).
    bool trimToRange();
    bool reverseMotion();
    bool resampleMotion(double fps);

    bool undo();
    bool redo();
    const PoseHistory& history() const { return m_history; }

    int selected() const { return m_selected; }
    void select(int joint);  // -1 deselects; out of range is ignored

    // The last thing worth telling the user, and whether it is an error.
    // note() sets it for what happened elsewhere (the terminal's prompt).
    const std::string& message() const { return m_message; }
    void note(std::string text) { tell(std::move(text), false); }
    void warn(std::string text) { tell(std::move(text), true); }  // The same, as an error.
    bool messageIsError() const { return m_error; }

    // Increases whenever the skeleton or its pose changes, and when a
    // continuous change ends (the window redraws).
    std::uint64_t version() const { return m_version; }
    // Increases with every skeleton opened (the window frames it anew).
    std::uint64_t loads() const { return m_loads; }
    // Increases with every skeleton opened and every change of its clip's
    // frames (a pose stored into a frame or a range, a key, a clip step,
    // undo and redo): what was sampled from the clip is stale.
    std::uint64_t clipVersion() const { return m_clipVersion; }
    // Whether a continuous change (beginEdit .. endEdit) is on.
    bool editing() const { return m_editing; }

  private:
    bool applyPose(const Pose& pose);
    bool adoptSkeleton(const std::string& path);
    bool failWith(const Diagnostic& d);
    void tell(std::string text, bool error);
    // Before a pose change: pause on a frame. After: keep it in that frame.
    void prepareEdit();
    void changed();
    bool step(bool undo);
    // The hooks of the range and keys into every change (SessionMotion.cpp).
    void beginRangeEdit();
    void storeEdit();
    void recordChange(const Pose& before);
    void endChange();
    void pushRangeStep();
    bool stepClip(bool undo);
    bool changeClip(Clip clip, const std::string& what);
    bool changeKeys(KeySet keys, const std::string& what);
    void showClip();
    bool startMotionFromRest();

    SkeletalModel m_model;
    JointLimits m_limits;
    PoseHistory m_history;
    Player m_player;
    bool m_exactFrames = false;
    double m_shownTime = 0.0;  // The clip time the model shows.
    bool m_unsaved = false;
    std::vector<std::string> m_recent;
    Symmetry m_symmetry;
    MotionEdits m_edits;
    int m_selected = -1;
    std::string m_message;
    bool m_error = false;
    std::uint64_t m_version = 0;
    std::uint64_t m_clipVersion = 0;
    bool m_editing = false;
    std::uint64_t m_loads = 0;
};

}  // namespace skel::app
