#include "app/Input.h"

#include <glm/geometric.hpp>

namespace skel::app {

namespace {

Command act(Action action, double amount = 0.0) {
    return Command{action, amount};
}

// Ctrl + a key: undo, redo and swapping sides.
Command ctrlKey(Key key, Mods mods) {
    if (key == Key::kZ && !mods.shift) {
        return act(Action::kUndo);
    }
    if ((key == Key::kZ && mods.shift) || key == Key::kY) {
        return act(Action::kRedo);
    }
    return act(key == Key::kM ? Action::kMirrorFlip : Action::kNone);
}

// The clip's timeline; kNone for any other key.
Command timelineKey(Key key, Mods mods) {
    switch (key) {
        case Key::kSpace:
            return act(Action::kTogglePlay);
        case Key::kLeft:
            return act(Action::kStep, mods.shift ? -10 : -1);
        case Key::kRight:
            return act(Action::kStep, mods.shift ? 10 : 1);
        case Key::kHome:
            return act(Action::kFirstFrame);
        case Key::kEnd:
            return act(Action::kLastFrame);
        default:
            return act(Action::kNone);
    }
}

}  // namespace

bool isNewAction(Action action) {
    switch (action) {
        case Action::kUndo:
        case Action::kRedo:
        case Action::kMirrorLeftToRight:
        case Action::kMirrorRightToLeft:
        case Action::kMirrorFlip:
        case Action::kResetPose:
        case Action::kTogglePlay:
        case Action::kStep:
        case Action::kFirstFrame:
        case Action::kLastFrame:
        case Action::kStartIk:
        case Action::kStartTwist:
        case Action::kClick:
        case Action::kStartPrompt:
            return true;
        default:
            return false;
    }
}

Command Input::quit(bool unsaved) {
    return act(unsaved ? Action::kAskQuit : Action::kQuit);
}

Command Input::closeRequested(bool unsaved, bool askingToQuit) {
    return quit(unsaved && !askingToQuit);
}

Command Input::commonKey(Key key, Mods mods, const KeyContext& context) {
    switch (key) {
        case Key::kEscape:
            return context.helpShown ? act(Action::kCloseHelp) : quit(context.unsaved);
        case Key::kC:
            return act(context.terminalEnded ? Action::kPromptUnavailable : Action::kStartPrompt);
        case Key::kP:
            return act(context.promptWaiting ? Action::kPrintPoseBesidePrompt : Action::kPrintPose);
        case Key::kS:
            return act(Action::kScreenshot);
        case Key::kV:
            return act(Action::kToggleRecord);
        case Key::kR:
            return act(Action::kResetView);
        case Key::kG:
            return act(Action::kToggleGround);
        case Key::kF:
            return act(Action::kFrame);
        case Key::kM:
            return act(mods.shift ? Action::kMirrorRightToLeft : Action::kMirrorLeftToRight);
        case Key::k0:
            return act(Action::kResetPose);
        case Key::kK:
            return act(Action::kKeyPose);
        case Key::k1:
            return act(Action::kViewFront);
        case Key::k3:
            return act(Action::kViewSide);
        case Key::k7:
            return act(Action::kViewTop);
        case Key::k5:
            return act(Action::kToggleOrtho);
        case Key::kH:
            return act(mods.shift ? Action::kTogglePanel : Action::kToggleHelp);
        default:
            return act(Action::kNone);
    }
}

Command Input::key(Key key, KeyEvent event, Mods mods, const KeyContext& context) {
    const bool held = event == KeyEvent::kRepeat && (key == Key::kLeft || key == Key::kRight);
    if ((event != KeyEvent::kPress && !held) || context.uiWantsKeyboard || !context.viewFocused) {
        return act(Action::kNone);
    }
    if (context.asking) {
        return act(key == Key::kEnter    ? Action::kDiscard
                   : key == Key::kEscape ? Action::kCancel
                                         : Action::kNone);
    }
    if (mods.ctrl) {
        return ctrlKey(key, mods);
    }
    if (context.hasClip) {
        if (const Command c = timelineKey(key, mods); c.action != Action::kNone) {
            return c;
        }
    }
    return commonKey(key, mods, context);
}

Command Input::press(Mods mods, const PressContext& context) {
    if (context.overUi || context.asking) {
        return act(Action::kNone);
    }
    m_pressedAt = m_cursor;
    m_clickCandidate = true;
    if ((mods.alt || (context.ikDragOption && !mods.ctrl && !mods.shift)) && context.ikJointUnder) {
        m_gesture = Gesture::kIk;
        return act(Action::kStartIk);
    }
    if (mods.alt) {
        return act(Action::kNone);  // Alt on empty space (or the root): nothing to drag.
    }
    if (mods.ctrl && context.hasSelection) {
        m_gesture = Gesture::kTwist;
        return act(Action::kStartTwist);
    }
    m_gesture = mods.shift ? Gesture::kPan : Gesture::kRotate;
    return act(mods.shift ? Action::kStartPan : Action::kStartRotate);
}

Command Input::release() {
    const Gesture ended = m_gesture;
    const bool click = m_clickCandidate;
    m_gesture = Gesture::kNone;
    m_clickCandidate = false;
    switch (ended) {
        case Gesture::kIk:
            return act(Action::kEndIk);
        case Gesture::kTwist:
            return act(Action::kEndTwist);
        case Gesture::kRotate:
            return act(click ? Action::kClick : Action::kEndView);
        case Gesture::kPan:
            return act(Action::kEndView);
        case Gesture::kNone:
            break;
    }
    return act(Action::kNone);
}

Command Input::move(glm::vec2 position, bool overUi) {
    m_previous = m_cursor;
    m_cursor = position;
    if (m_clickCandidate && glm::length(m_cursor - m_pressedAt) > kClickSlop) {
        m_clickCandidate = false;
    }
    switch (m_gesture) {
        case Gesture::kIk:
            return act(Action::kMoveIk);
        case Gesture::kTwist:
            return act(Action::kMoveTwist);
        case Gesture::kRotate:
        case Gesture::kPan:
            return act(Action::kMoveView);
        case Gesture::kNone:
            break;
    }
    return act(overUi ? Action::kLeaveView : Action::kHover);
}

Command Input::scroll(double steps, bool overUi, Mods mods) {
    if (m_gesture == Gesture::kIk && mods.shift) {
        return act(Action::kTurnIkPole, steps);
    }
    if (m_gesture == Gesture::kIk) {
        return act(Action::kResizeIkChain, steps > 0 ? 1 : steps < 0 ? -1 : 0);
    }
    return overUi ? act(Action::kNone) : act(Action::kZoom, steps);
}

}  // namespace skel::app
