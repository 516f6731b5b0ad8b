// PoseHistory: undo and redo of pose changes, whatever made them.
//
// Discrete changes (the 'c' prompt, a pose file, a reset) call record() with
// the pose from before the change. Continuous ones (a slider drag, a Ctrl
// drag) call begin() when the gesture starts and end() when it stops, so a
// whole drag is one step however many frames it took. A new change clears
// the redo steps. The history is bounded in bytes; the oldest steps go first.
// Each step remembers the clip frame it changed (-1: the model has no clip),
// so that undoing it goes back to that frame first.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>

#include "skeleton/formats/Pose.h"

namespace skel::app {

class PoseHistory {
  public:
    static constexpr std::size_t kMaxBytes = std::size_t{256} << 20;

    // The pose before a discrete change. Ignored when equal to `after`.
    void record(const Pose& before, const Pose& after, int frame = -1);

    // A continuous change: `current` at its start, then at its end.
    void begin(const Pose& current, int frame = -1);
    void end(const Pose& current);

    // Steps back (or forward) from `current`; false when there is none.
    bool undo(Pose& current);
    bool redo(Pose& current);
    // The frame the next undo (redo) step changed; -1 for none.
    int undoFrame() const { return m_undo.empty() ? -1 : m_undo.back().frame; }
    int redoFrame() const { return m_redo.empty() ? -1 : m_redo.back().frame; }

    std::size_t undoSteps() const { return m_undo.size(); }
    std::size_t redoSteps() const { return m_redo.size(); }
    void clear();
    // Drops the redo steps (a change kept elsewhere, a clip's, was made).
    void clearRedo();

  private:
    struct Step {
        Pose pose;
        int frame;
    };
    void push(const Pose& before, int frame);
    static std::size_t bytes(const Pose& p) { return p.angles.size() * sizeof(glm::vec3); }
    static bool move(std::deque<Step>& from, std::deque<Step>& to, Pose& current,
                     std::size_t& bytes);

    std::deque<Step> m_undo, m_redo;
    std::optional<Step> m_pending;
    std::size_t m_bytes = 0;
};

}  // namespace skel::app
