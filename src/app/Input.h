// Input: what the mouse and the keys do in the viewer's window, as one state
// machine with no window, GL or Dear ImGui in it. The GLFW callbacks
// translate their codes into these enums, say what the window knows at that
// moment (a Context), and carry out the Command that comes back; the machine
// keeps what lasts between events: the cursor, which drag is on, and whether
// a press may still become a click. Whether a question waits in the window
// (Ask.h: unsaved changes would be lost) the window says in the Context.
//
// Keys, in the order they are decided:
//   - only presses count, and repeats of Left / Right (held: keep stepping);
//     none while Dear ImGui wants the keyboard (a text field is focused),
//     nor while the view has no focus (KeyContext::viewFocused);
//   - while a question waits (Ask.h): Enter discards the changes and does
//     what was asked for, Esc cancels it, nothing else;
//   - with Ctrl: Z undo, Shift+Z or Y redo, M swap sides, nothing else;
//   - with a clip: Space play / pause, Left / Right one frame (Shift: ten),
//     Home / End the first / last frame;
//   - Esc closes the help when it is shown, else quits (asking first when
//     there are unsaved changes); 'c' starts the terminal's prompt (or says
//     that the terminal is closed); 'p' prints the pose (beside a waiting
//     prompt, on a line of its own); s r g f m 0 h Shift+H as Help.h lists;
//     1, 3, 7 the front, side and top views, 5 the orthographic lens.
//   A key does the same whether or not a drag is on.
// The left button (other buttons do nothing):
//   - a press over the panel, or while a question waits, is ignored;
//   - Alt, or the panel's IK drag without Ctrl or Shift, on a joint that has
//     a chain above it: an IK drag; Alt anywhere else: nothing;
//   - Ctrl with a joint selected: a twist of that joint;
//   - else Shift: pan; else rotate, which is a click (select what is under
//     the cursor) when it is released within kClickSlop of where it began.
// Motion moves the drag that is on, or else hovers (off the panel). Scroll
// lengthens or shortens an IK drag's chain (with Shift: turns the side its
// elbow or knee bends to), or else zooms (off the panel).
#pragma once

#include <glm/vec2.hpp>

namespace skel::app {

enum class Key {
    kOther,
    kEscape,
    kEnter,
    kSpace,
    kLeft,
    kRight,
    kHome,
    kEnd,
    k0,
    k1,
    k3,
    k5,
    k7,
    kC,
    kF,
    kG,
    kH,
    kK,
    kM,
    kP,
    kR,
    kS,
    kV,
    kY,
    kZ,
};
enum class KeyEvent { kPress, kRepeat, kRelease };
struct Mods {
    bool shift = false;
    bool ctrl = false;
    bool alt = false;
};

// The drag the left button is making.
enum class Gesture { kNone, kRotate, kPan, kTwist, kIk };

// What the window is to do about an event.
enum class Action {
    kNone,
    // The window.
    kQuit,     // Close it now.
    kAskQuit,  // Unsaved changes: ask in the window first (Ask.h).
    kDiscard,  // The question was answered with Enter: do what it asked about.
    kCancel,   // ... or with Esc: change nothing.
    kToggleHelp,
    kCloseHelp,
    kTogglePanel,
    kScreenshot,
    kToggleRecord,  // 'v': start a video of the clip, or cancel the one recording.
    kResetView,
    kFrame,
    kViewFront,  // Camera presets (keys 1, 3, 7) and the orthographic lens (5).
    kViewSide,
    kViewTop,
    kToggleOrtho,
    kToggleGround,
    kStartPrompt,
    kPromptUnavailable,  // 'c' with standard input closed.
    kPrintPose,
    kPrintPoseBesidePrompt,  // 'p' while the prompt waits on its line.
    // The pose.
    kUndo,
    kRedo,
    kMirrorLeftToRight,
    kMirrorRightToLeft,
    kMirrorFlip,
    kResetPose,
    kKeyPose,  // K: key the pose at the current frame.
    // The clip.
    kTogglePlay,
    kStep,  // By `amount` frames.
    kFirstFrame,
    kLastFrame,
    // The mouse.
    kStartIk,
    kStartTwist,
    kStartRotate,
    kStartPan,
    kEndIk,
    kEndTwist,
    kEndView,
    kClick,  // Select what is under the cursor, and end the rotate drag.
    kMoveIk,
    kMoveTwist,
    kMoveView,
    kHover,          // The cursor moved over the view with no drag on.
    kLeaveView,      // ... or over the panel.
    kZoom,           // By `amount` scroll steps.
    kResizeIkChain,  // One bone more (`amount` 1), fewer (-1) or as many (0).
    kTurnIkPole,     // Shift+scroll in an IK drag: turn the elbow's side by `amount` steps.
};

struct Command {
    Action action = Action::kNone;
    double amount = 0.0;
};

// Whether the action is a new change to the pose or the clip's frame (an
// undo, a mirror, a reset, playing or stepping, the start of a drag, a
// click that selects, the 'c' prompt), after which what the status line said
// of the last one is stale: the window clears it before doing the action,
// which may say something new. Not: what only changes the view or the
// window (the ground, presets, zoom, screenshots), motion, hovering, the end
// of a drag.
bool isNewAction(Action action);

// What the window knows when a key comes.
struct KeyContext {
    bool uiWantsKeyboard = false;
    // The 3-D view has the keys: at start, after a press in the view or on a
    // panel widget; not after a press on the panel's background.
    bool viewFocused = true;
    bool unsaved = false;
    bool asking = false;  // A question waits in the window (Ask.h).
    bool helpShown = false;
    bool hasClip = false;
    bool promptWaiting = false;
    bool terminalEnded = false;
};

// What the window knows when the left button goes down.
struct PressContext {
    bool overUi = false;        // The cursor is over the panel or a window in the view.
    bool ikDragOption = false;  // The panel's IK drag is on.
    bool ikJointUnder = false;  // A joint with a chain above it is under the cursor.
    bool hasSelection = false;
    bool asking = false;  // A question waits in the window (Ask.h).
};

class Input {
  public:
    // A press and release closer than this (window pixels) is a click.
    static constexpr float kClickSlop = 4.0f;

    Command key(Key key, KeyEvent event, Mods mods, const KeyContext& context);
    // The window's close button: quit, or ask first when `unsaved`; pressed
    // again while the window asks to quit (`askingToQuit`), quit.
    Command closeRequested(bool unsaved, bool askingToQuit);

    Command press(Mods mods, const PressContext& context);
    Command release();
    // `overUi` is for the new position.
    Command move(glm::vec2 position, bool overUi);
    Command scroll(double steps, bool overUi, Mods mods = {});
    // Where the cursor is at the start, before any motion.
    void setCursor(glm::vec2 position) { m_cursor = m_previous = position; }

    Gesture gesture() const { return m_gesture; }
    // From motion events, in event order (window pixels); the one before it.
    glm::vec2 cursor() const { return m_cursor; }
    glm::vec2 previousCursor() const { return m_previous; }

  private:
    static Command quit(bool unsaved);
    Command commonKey(Key key, Mods mods, const KeyContext& context);

    Gesture m_gesture = Gesture::kNone;
    glm::vec2 m_cursor{0.0f};
    glm::vec2 m_previous{0.0f};
    glm::vec2 m_pressedAt{0.0f};
    bool m_clickCandidate = false;  // Pressed and not yet moved more than kClickSlop.
};

}  // namespace skel::app
