// KeyFocus: whether the 3-D view has the keys (KeyContext::viewFocused). It
// has them at start and after a left press in the view or on a panel widget;
// a press on the panel's background (beside a text box, say) takes them
// away. What is under a press over the panel is known only once Dear ImGui
// has built a pass with the pointer where the press was: the window may not
// have drawn a frame since the pointer moved there, so the hover state of
// the last pass can be stale (a fast click on a checkbox would then take the
// keys). So such a press is decided by the first UI pass that saw it; until
// then the keys stay where they were. No window, GL or Dear ImGui in here.
#pragma once

namespace skel::app {

class KeyFocus {
  public:
    bool viewFocused() const { return m_viewFocused; }
    // A left press: in the view it gives the view the keys at once; over the
    // panel (or a window in the view) it waits for passBuilt.
    void press(bool overUi);
    // After each UI pass: `sawPress` when the pass saw a left press (Dear
    // ImGui's IsMouseClicked), `onWidget` when that press landed on a widget
    // (one is active, or hovered where the press is). Decides a waiting press.
    void passBuilt(bool sawPress, bool onWidget);
    bool deciding() const { return m_deciding; }

  private:
    bool m_viewFocused = true;
    bool m_deciding = false;  // A press over the panel waits for a pass.
};

}  // namespace skel::app
