// The window's input state machine: which drag a press starts, what a key
// does in which state, with no window.
#include "app/Input.h"

#include <gtest/gtest.h>

#include <random>

#include "app/KeyFocus.h"

#include <vector>

namespace {

using skel::app::Action;
using skel::app::Gesture;
using skel::app::Input;
using skel::app::Key;
using skel::app::KeyContext;
using skel::app::KeyEvent;
using skel::app::Mods;
using skel::app::PressContext;

const Mods kNoMods{};
const Mods kShift{true, false, false};
const Mods kCtrl{false, true, false};
const Mods kAlt{false, false, true};

const std::vector<Key> kEveryKey = {Key::kOther, Key::kEscape, Key::kEnter, Key::kSpace, Key::kLeft,
                                    Key::kRight, Key::kHome,   Key::kEnd,   Key::k0,     Key::kC,
                                    Key::kF,     Key::kG,      Key::kH,     Key::kK,     Key::kM,
                                    Key::kP,     Key::kR,      Key::kS,     Key::kY,     Key::kZ,
                                    Key::k1,     Key::k3,      Key::k5,     Key::k7};

Action pressKey(Input& in, Key key, Mods mods = kNoMods, const KeyContext& c = {}) {
    return in.key(key, KeyEvent::kPress, mods, c).action;
}

KeyContext withClip() {
    KeyContext c;
    c.hasClip = true;
    return c;
}

KeyContext unsaved() {
    KeyContext c;
    c.unsaved = true;
    return c;
}

TEST(InputKeys, NothingWhileDearImGuiWantsTheKeyboard) {
    KeyContext c = withClip();
    c.uiWantsKeyboard = true;
    for (const Key k : kEveryKey) {
        for (const Mods m : {kNoMods, kShift, kCtrl}) {
            Input in;
            EXPECT_EQ(pressKey(in, k, m, c), Action::kNone) << static_cast<int>(k);
        }
    }
}

// A press on the panel's background (a click that missed a text box) takes
// the keys from the view: no key does anything, however it is modified.
TEST(InputKeys, NothingWhileTheViewHasNoFocus) {
    KeyContext c = withClip();
    c.viewFocused = false;
    for (const Key k : kEveryKey) {
        for (const Mods m : {kNoMods, kShift, kCtrl}) {
            Input in;
            EXPECT_EQ(pressKey(in, k, m, c), Action::kNone) << static_cast<int>(k);
        }
    }
}

TEST(InputKeys, ReleasesDoNothingAndOnlyLeftAndRightRepeat) {
    for (const Key k : kEveryKey) {
        Input in;
        EXPECT_EQ(in.key(k, KeyEvent::kRelease, kNoMods, withClip()).action, Action::kNone);
        const Action repeated = in.key(k, KeyEvent::kRepeat, kNoMods, withClip()).action;
        EXPECT_EQ(repeated, k == Key::kLeft || k == Key::kRight ? Action::kStep : Action::kNone)
            << static_cast<int>(k);
    }
}

TEST(InputKeys, EachDocumentedKey) {
    Input in;
    EXPECT_EQ(pressKey(in, Key::kC), Action::kStartPrompt);
    EXPECT_EQ(pressKey(in, Key::kP), Action::kPrintPose);
    EXPECT_EQ(pressKey(in, Key::kS), Action::kScreenshot);
    EXPECT_EQ(pressKey(in, Key::kR), Action::kResetView);
    EXPECT_EQ(pressKey(in, Key::kG), Action::kToggleGround);
    EXPECT_EQ(pressKey(in, Key::kF), Action::kFrame);
    EXPECT_EQ(pressKey(in, Key::kM), Action::kMirrorLeftToRight);
    EXPECT_EQ(pressKey(in, Key::kM, kShift), Action::kMirrorRightToLeft);
    EXPECT_EQ(pressKey(in, Key::k0), Action::kResetPose);
    EXPECT_EQ(pressKey(in, Key::kK), Action::kKeyPose);
    EXPECT_EQ(pressKey(in, Key::k1), Action::kViewFront);
    EXPECT_EQ(pressKey(in, Key::k3), Action::kViewSide);
    EXPECT_EQ(pressKey(in, Key::k7), Action::kViewTop);
    EXPECT_EQ(pressKey(in, Key::k5), Action::kToggleOrtho);
    EXPECT_EQ(pressKey(in, Key::kH), Action::kToggleHelp);
    EXPECT_EQ(pressKey(in, Key::kH, kShift), Action::kTogglePanel);
    EXPECT_EQ(pressKey(in, Key::kOther), Action::kNone);
    EXPECT_EQ(pressKey(in, Key::kEnter), Action::kNone);
    EXPECT_EQ(pressKey(in, Key::kEscape), Action::kQuit) << "nothing unsaved: quit at once";
}

TEST(InputKeys, CtrlUndoesRedoesAndSwapsSidesAndNothingElse) {
    for (const Key k : kEveryKey) {
        Input in;
        const Action a = pressKey(in, k, kCtrl, withClip());
        const Action expected = k == Key::kZ   ? Action::kUndo
                                : k == Key::kY ? Action::kRedo
                                : k == Key::kM ? Action::kMirrorFlip
                                               : Action::kNone;
        EXPECT_EQ(a, expected) << static_cast<int>(k);
    }
    Input in;
    EXPECT_EQ(pressKey(in, Key::kZ, Mods{true, true, false}), Action::kRedo);
}

TEST(InputKeys, TheTimelineOnlyWithAClip) {
    for (const Key k : {Key::kSpace, Key::kLeft, Key::kRight, Key::kHome, Key::kEnd}) {
        Input in;
        EXPECT_EQ(pressKey(in, k), Action::kNone) << static_cast<int>(k);
        EXPECT_NE(pressKey(in, k, kNoMods, withClip()), Action::kNone) << static_cast<int>(k);
    }
    Input in;
    EXPECT_EQ(pressKey(in, Key::kSpace, kNoMods, withClip()), Action::kTogglePlay);
    EXPECT_EQ(pressKey(in, Key::kHome, kNoMods, withClip()), Action::kFirstFrame);
    EXPECT_EQ(pressKey(in, Key::kEnd, kNoMods, withClip()), Action::kLastFrame);
    EXPECT_EQ(in.key(Key::kLeft, KeyEvent::kPress, kNoMods, withClip()).amount, -1.0);
    EXPECT_EQ(in.key(Key::kLeft, KeyEvent::kPress, kShift, withClip()).amount, -10.0);
    EXPECT_EQ(in.key(Key::kRight, KeyEvent::kRepeat, kNoMods, withClip()).amount, 1.0);
    EXPECT_EQ(in.key(Key::kRight, KeyEvent::kPress, kShift, withClip()).amount, 10.0);
    EXPECT_EQ(pressKey(in, Key::kC, kNoMods, withClip()), Action::kStartPrompt)
        << "the other keys still work with a clip";
}

TEST(InputKeys, ThePromptAndTheTerminal) {
    KeyContext c;
    c.promptWaiting = true;
    Input in;
    EXPECT_EQ(pressKey(in, Key::kC, kNoMods, c), Action::kStartPrompt) << "the prompt reminds";
    EXPECT_EQ(pressKey(in, Key::kP, kNoMods, c), Action::kPrintPoseBesidePrompt);
    c.terminalEnded = true;
    EXPECT_EQ(pressKey(in, Key::kC, kNoMods, c), Action::kPromptUnavailable);
}

TEST(InputKeys, EscClosesTheHelpFirst) {
    KeyContext c = unsaved();
    c.helpShown = true;
    Input in;
    EXPECT_EQ(pressKey(in, Key::kEscape, kNoMods, c), Action::kCloseHelp);
}

KeyContext asking() {
    KeyContext c = unsaved();
    c.asking = true;
    return c;
}

// While a question waits (Ask.h) Enter and Esc answer it, whatever it asks
// about, and no other key does anything, with or without a clip or modifier.
TEST(InputKeys, UnsavedChangesAskBeforeQuitting) {
    Input in;
    EXPECT_EQ(pressKey(in, Key::kEscape, kNoMods, unsaved()), Action::kAskQuit);
    for (const bool clip : {false, true}) {
        KeyContext c = asking();
        c.hasClip = clip;
        for (const Key k : kEveryKey) {
            if (k != Key::kEnter && k != Key::kEscape) {
                EXPECT_EQ(pressKey(in, k, kNoMods, c), Action::kNone) << static_cast<int>(k);
                EXPECT_EQ(pressKey(in, k, kCtrl, c), Action::kNone) << static_cast<int>(k);
                EXPECT_EQ(pressKey(in, k, kShift, c), Action::kNone) << static_cast<int>(k);
            }
        }
        EXPECT_EQ(pressKey(in, Key::kEscape, kNoMods, c), Action::kCancel);
        EXPECT_EQ(pressKey(in, Key::kEnter, kNoMods, c), Action::kDiscard);
    }
    EXPECT_EQ(pressKey(in, Key::kZ, kCtrl, unsaved()), Action::kUndo) << "answered: keys work";
    EXPECT_EQ(pressKey(in, Key::kEnter, kNoMods, unsaved()), Action::kNone);
    KeyContext help = asking();
    help.helpShown = true;
    EXPECT_EQ(pressKey(in, Key::kEscape, kNoMods, help), Action::kCancel) << "the question first";
}

TEST(InputKeys, TheCloseButtonAsksOnceThenQuits) {
    Input in;
    EXPECT_EQ(in.closeRequested(false, false).action, Action::kQuit);
    EXPECT_EQ(in.closeRequested(true, false).action, Action::kAskQuit);
    EXPECT_EQ(in.closeRequested(true, true).action, Action::kQuit) << "pressed while it asks";
}

// --- The mouse ---------------------------------------------------------------

PressContext plain() {
    return PressContext{};
}

PressContext onJoint(bool ikDragOption = false, bool selection = false) {
    PressContext c;
    c.ikJointUnder = true;
    c.ikDragOption = ikDragOption;
    c.hasSelection = selection;
    return c;
}

TEST(InputMouse, LeftDragRotatesShiftPansAndScrollZooms) {
    Input in;
    EXPECT_EQ(in.press(kNoMods, onJoint()).action, Action::kStartRotate) << "no IK without Alt";
    EXPECT_EQ(in.gesture(), Gesture::kRotate);
    EXPECT_EQ(in.move({20, 0}, false).action, Action::kMoveView);
    EXPECT_EQ(in.release().action, Action::kEndView);
    EXPECT_EQ(in.gesture(), Gesture::kNone);
    EXPECT_EQ(in.press(kShift, plain()).action, Action::kStartPan);
    EXPECT_EQ(in.gesture(), Gesture::kPan);
    EXPECT_EQ(in.move({0, 0}, false).action, Action::kMoveView);
    EXPECT_EQ(in.release().action, Action::kEndView) << "a pan is never a click";
    const skel::app::Command zoom = in.scroll(-2.5, false);
    EXPECT_EQ(zoom.action, Action::kZoom);
    EXPECT_EQ(zoom.amount, -2.5);
    EXPECT_EQ(in.scroll(1.0, true).action, Action::kNone) << "the panel scrolls itself";
}

TEST(InputMouse, APressThatStaysWithinTheSlopIsAClick) {
    for (const float d : {0.0f, Input::kClickSlop, Input::kClickSlop + 0.5f}) {
        Input in;
        in.setCursor({100, 100});
        in.press(kNoMods, plain());
        in.move({100 + d, 100}, false);
        in.move({100, 100}, false);  // Back where it began: still a drag.
        EXPECT_EQ(in.release().action, d <= Input::kClickSlop ? Action::kClick : Action::kEndView)
            << d;
    }
}

TEST(InputMouse, PressesOverThePanelOrWhileAQuestionWaitsAreIgnored) {
    PressContext over = onJoint(true, true);
    over.overUi = true;
    for (const Mods m : {kNoMods, kShift, kCtrl, kAlt}) {
        Input in;
        EXPECT_EQ(in.press(m, over).action, Action::kNone);
        EXPECT_EQ(in.gesture(), Gesture::kNone);
        EXPECT_EQ(in.release().action, Action::kNone) << "no click either";
    }
    PressContext asked = onJoint(true, true);
    asked.asking = true;
    for (const Mods m : {kNoMods, kShift, kCtrl, kAlt}) {
        Input in;
        EXPECT_EQ(in.press(m, asked).action, Action::kNone);
        EXPECT_EQ(in.release().action, Action::kNone);
    }
}

TEST(InputMouse, CtrlTwistsTheSelectedJointOnly) {
    Input in;
    EXPECT_EQ(in.press(kCtrl, onJoint(false, true)).action, Action::kStartTwist);
    EXPECT_EQ(in.gesture(), Gesture::kTwist);
    EXPECT_EQ(in.move({30, 0}, true).action, Action::kMoveTwist) << "a drag goes on over the panel";
    EXPECT_EQ(in.release().action, Action::kEndTwist);
    EXPECT_EQ(in.press(kCtrl, plain()).action, Action::kStartRotate) << "nothing selected";
    EXPECT_EQ(in.release().action, Action::kClick);
}

TEST(InputMouse, AltDragsAJointByIkAndElsewhereNothing) {
    Input in;
    EXPECT_EQ(in.press(kAlt, onJoint()).action, Action::kStartIk);
    EXPECT_EQ(in.gesture(), Gesture::kIk);
    EXPECT_EQ(in.move({1, 1}, false).action, Action::kMoveIk);
    EXPECT_EQ(in.scroll(3.0, false).amount, 1.0);
    EXPECT_EQ(in.scroll(-0.5, true).amount, -1.0) << "even over the panel";
    EXPECT_EQ(in.scroll(0.0, false).action, Action::kResizeIkChain);
    const skel::app::Command turn = in.scroll(-2.0, false, kShift);
    EXPECT_EQ(turn.action, Action::kTurnIkPole) << "Shift turns the elbow's side";
    EXPECT_EQ(turn.amount, -2.0);
    EXPECT_EQ(in.release().action, Action::kEndIk);
    EXPECT_EQ(in.scroll(1.0, false, kShift).action, Action::kZoom) << "no drag: Shift zooms";
    EXPECT_EQ(in.press(kAlt, plain()).action, Action::kNone);
    EXPECT_EQ(in.gesture(), Gesture::kNone);
    EXPECT_EQ(in.move({2, 2}, false).action, Action::kHover);
    EXPECT_EQ(in.release().action, Action::kNone) << "not a click";
    Mods altCtrl = kAlt;
    altCtrl.ctrl = true;
    EXPECT_EQ(in.press(altCtrl, onJoint(false, true)).action, Action::kStartIk) << "Alt wins";
}

TEST(InputMouse, ThePanelsIkDragMakesAPlainDragAnIkDrag) {
    Input in;
    EXPECT_EQ(in.press(kNoMods, onJoint(true)).action, Action::kStartIk);
    in.release();
    PressContext empty = plain();
    empty.ikDragOption = true;
    EXPECT_EQ(in.press(kNoMods, empty).action, Action::kStartRotate) << "off a joint: rotate";
    in.release();
    EXPECT_EQ(in.press(kShift, onJoint(true)).action, Action::kStartPan);
    in.release();
    EXPECT_EQ(in.press(kCtrl, onJoint(true, true)).action, Action::kStartTwist);
    in.release();
}

TEST(InputMouse, MotionWithoutADragHoversOrLeavesTheView) {
    Input in;
    EXPECT_EQ(in.move({5, 5}, false).action, Action::kHover);
    EXPECT_EQ(in.move({6, 5}, true).action, Action::kLeaveView);
    EXPECT_EQ(in.cursor(), glm::vec2(6, 5));
    EXPECT_EQ(in.previousCursor(), glm::vec2(5, 5));
}

TEST(InputMouse, KeysDoTheSameDuringADragAndLeaveItOn) {
    for (const Mods start : {kNoMods, kShift, kCtrl, kAlt}) {
        Input in;
        in.press(start, onJoint(false, true));
        const Gesture on = in.gesture();
        ASSERT_NE(on, Gesture::kNone);
        Input idle;
        for (const Key k : kEveryKey) {
            EXPECT_EQ(pressKey(in, k, kNoMods, withClip()), pressKey(idle, k, kNoMods, withClip()));
        }
        EXPECT_EQ(in.gesture(), on);
    }
}

}  // namespace

// The status line is cleared by what the user does, not by the mouse's
// motion or the end of a drag.
TEST(InputActions, NewActionsAreWhatTheUserDoes) {
    for (const Action a : {Action::kUndo, Action::kStartIk, Action::kStartTwist, Action::kClick,
                           Action::kResetPose, Action::kMirrorFlip, Action::kStep}) {
        EXPECT_TRUE(skel::app::isNewAction(a)) << static_cast<int>(a);
    }
    for (const Action a :
         {Action::kNone, Action::kMoveIk, Action::kHover, Action::kEndIk, Action::kEndView,
          Action::kLeaveView, Action::kMoveView, Action::kToggleGround, Action::kViewSide,
          Action::kZoom, Action::kScreenshot}) {
        EXPECT_FALSE(skel::app::isNewAction(a)) << static_cast<int>(a);
    }
}

// --- Key focus -----------------------------------------------------------------

using skel::app::KeyFocus;

TEST(KeyFocus, APressInTheViewGivesItTheKeysAtOnce) {
    KeyFocus f;
    EXPECT_TRUE(f.viewFocused()) << "at start";
    f.press(true);
    f.passBuilt(true, false);  // On the panel's background.
    EXPECT_FALSE(f.viewFocused());
    f.press(false);
    EXPECT_TRUE(f.viewFocused());
    EXPECT_FALSE(f.deciding());
    f.passBuilt(true, false);  // A pass's stale state cannot take them back.
    EXPECT_TRUE(f.viewFocused());
}

// The flake of the window tests: the pointer moved onto a checkbox and
// clicked before any pass saw it there. What the last pass hovered plays no
// part; the pass that sees the press decides, and keys in between still go
// where they went.
TEST(KeyFocus, APressOverThePanelIsDecidedByThePassThatSawIt) {
    for (const bool onWidget : {false, true}) {
        for (const bool focusedBefore : {false, true}) {
            KeyFocus f;
            if (!focusedBefore) {
                f.press(true);
                f.passBuilt(true, false);
            }
            ASSERT_EQ(f.viewFocused(), focusedBefore);
            f.press(true);
            EXPECT_TRUE(f.deciding());
            EXPECT_EQ(f.viewFocused(), focusedBefore) << "undecided: as before";
            f.passBuilt(false, !onWidget);  // A pass that did not see the press.
            EXPECT_EQ(f.viewFocused(), focusedBefore);
            f.passBuilt(true, onWidget);
            EXPECT_EQ(f.viewFocused(), onWidget);
            EXPECT_FALSE(f.deciding());
            f.passBuilt(true, !onWidget);  // Decided once: later passes change nothing.
            EXPECT_EQ(f.viewFocused(), onWidget);
        }
    }
}

// Whatever the order of presses and passes, the view has the keys exactly
// when the last decided press was in the view or on a widget (none: at
// start).
TEST(KeyFocus, TheLastDecidedPressDecides) {
    std::mt19937 random(37);
    for (int run = 0; run < 200; ++run) {
        KeyFocus f;
        bool expected = true;
        bool waiting = false;
        for (int event = 0; event < 30; ++event) {
            const unsigned r = random() % 4;
            if (r == 0) {
                f.press(false);
                expected = true;
                waiting = false;
            } else if (r == 1) {
                f.press(true);
                waiting = true;
            } else {
                const bool saw = random() % 2 == 0, widget = random() % 2 == 0;
                f.passBuilt(saw, widget);
                if (waiting && saw) {
                    expected = widget;
                    waiting = false;
                }
            }
            ASSERT_EQ(f.viewFocused(), expected) << run << " " << event;
            ASSERT_EQ(f.deciding(), waiting);
        }
    }
}
