// FrameSchedule: when the viewer draws a frame and how long its loop may
// sleep, with no window in it. Exactly one Dear ImGui pass is built per drawn
// frame; a pass that changed what the panel shows, or one built right after
// input (Dear ImGui shows some effects a frame late: a window that appears is
// measured first), asks for one more frame instead of being built again.
// Paused and idle, nothing is drawn and the loop wakes every
// kIdleWakeSeconds; playing, a frame is due every kPlaybackFrameSeconds.
#pragma once

namespace skel::app {

class FrameSchedule {
  public:
    static constexpr double kPlaybackFrameSeconds = 1.0 / 60.0;
    static constexpr double kIdleWakeSeconds = 0.5;

    // An event the window may show came (input, a terminal line, a new model).
    void touch() { m_touched = true; }
    bool due(bool playing) const { return m_touched || m_again || playing; }
    // How long the loop may wait for events at `now`: 0 when a frame is due now.
    double sleepSeconds(double now, bool playing) const;
    // A frame begins for the loop's turn at `now`: what touched it is taken.
    void begin(double now);
    // Its one pass was built; `changed`: the pass changed what the panel shows.
    void passBuilt(bool changed) { m_again = m_afterInput || changed; }
    // The last pass asked for no other.
    bool settled() const { return !m_again; }

  private:
    bool m_touched = true;  // The first frame is due at once.
    bool m_again = false;
    bool m_afterInput = false;
    double m_nextFrame = 0.0;
};

}  // namespace skel::app
