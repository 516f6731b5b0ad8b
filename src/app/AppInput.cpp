// App: what each input does, once the Input state machine has decided which
// action it is (see App.h and Input.h); and the lines typed on the terminal.
#include <imgui.h>

#include <algorithm>
#include <glm/gtc/quaternion.hpp>

#include "app/App.h"
#include "app/Help.h"
#include "app/JointDrag.h"
#include "app/Terminal.h"
#include "skeleton/model/Bounds.h"
#include "skeleton/model/SkeletalModel.h"
#include "skeleton/posing/Ik.h"

namespace skel::app {

namespace {

// The quit question's action (Ask.h).
const char* const kQuitAction = "Quit";

}  // namespace

void App::key(Key key, KeyEvent event, Mods mods) {
    m_frames.touch();  // Dear ImGui sees keys only in a frame built after them.
    KeyContext context;
    context.uiWantsKeyboard = ImGui::GetIO().WantCaptureKeyboard;
    context.viewFocused = m_keyFocus.viewFocused();
    context.unsaved = m_cast.anyUnsaved();
    context.asking = m_ask.pending();
    context.helpShown = m_options.help;
    context.hasClip = session().player().hasClip();
    context.promptWaiting = m_prompt.active();
    context.terminalEnded = m_terminal.ended();
    perform(m_input.key(key, event, mods, context));
}

void App::closeRequested() {
    const bool askingToQuit = m_ask.pending() && m_ask.question().action == kQuitAction;
    perform(m_input.closeRequested(m_cast.anyUnsaved(), askingToQuit));
}

void App::leftButton(bool pressed, Mods mods) {
    m_frames.touch();
    if (!pressed) {
        perform(m_input.release());
        return;
    }
    // The position of the last motion event, not the pointer's now: on X11
    // that asks the server, where the pointer may already have moved on.
    const glm::vec2 cursor = m_input.cursor();
    // The view keeps the keys for a press in it or on a panel widget; a press
    // that misses every widget takes them away (KeyFocus.h: decided by the
    // next pass, which sees what is under the press).
    m_keyFocus.press(overUi(cursor));
    selectCharacterAt(cursor);  // With several: the one whose joint is pressed.
    updateControlsWindow();
    IkDrag ik = ikDragAt(cursor);
    PressContext context;
    context.overUi = overUi(cursor);
    context.ikDragOption = m_options.ikDrag;
    context.ikJointUnder = ik.chain.size() >= 2;
    context.hasSelection = session().selected() >= 0;
    context.asking = m_ask.pending();
    const Command c = m_input.press(mods, context);
    if (c.action == Action::kStartIk) {
        ik.start = beginIkDrag(session().model(), ik.chain, &m_lastIk);
        if (!holdsFit()) {
            m_heldFit = HeldFit{baseFit(), session().editFrame(), m_cast.loads()};
        }
        m_ik = std::move(ik);
        session().select(m_ik.joint);
    }
    perform(c);
}

void App::cursorMoved(glm::vec2 position) {
    perform(m_input.move(position, overUi(position)));
}

void App::scrolled(double steps, Mods mods) {
    m_frames.touch();
    perform(m_input.scroll(steps, overUi(m_input.cursor()), mods));
}

void App::openFiles(const std::vector<std::string>& paths) {
    // Each file's outcome is shown in the panel and said on the terminal.
    // Several skeletons dropped at once are added as characters (nothing is
    // replaced); one replaces the selected character's model, asking first
    // when that has unsaved changes.
    if (paths.size() > 1) {
        std::vector<std::string> skeletons;
        for (const std::string& path : paths) {
            if (Session::opensSkeleton(path)) {
                skeletons.push_back(path);
            } else {
                session().openFile(path);  // A pose or limits: undoable, never asks.
            }
        }
        addCharacters(skeletons);
    } else {
        openAsking(m_ask, session(), paths);
    }
    m_frames.touch();
}

void App::perform(const Command& c) {
    if (isNewAction(c.action) && !session().message().empty()) {
        session().note("");  // "Undone (frame 0)." is not news after a later drag.
    }
    if (performPose(c) || performClip(c) || performView(c)) {
        return;
    }
    performWindow(c);
}

// Actions on the pose, from keys and the mouse; false for any other.
bool App::performPose(const Command& c) {
    switch (c.action) {
        case Action::kUndo:
            session().undo();
            break;
        case Action::kRedo:
            session().redo();
            break;
        case Action::kMirrorLeftToRight:
        case Action::kMirrorRightToLeft:
        case Action::kMirrorFlip:
            session().mirror(c.action == Action::kMirrorFlip          ? MirrorMode::kFlip
                             : c.action == Action::kMirrorRightToLeft ? MirrorMode::kRightToLeft
                                                                      : MirrorMode::kLeftToRight);
            break;
        case Action::kResetPose:
            session().resetAll();  // The loop says the session's message.
            break;
        case Action::kKeyPose:
            session().keyPose();
            break;
        case Action::kStartIk:
        case Action::kStartTwist:
            session().beginEdit();
            break;
        case Action::kEndIk:
        case Action::kEndTwist:
            if (c.action == Action::kEndIk) {
                m_lastIk = std::move(m_ik.start);
            }
            m_ik = IkDrag{};
            session().endEdit();  // The whole drag: one undo step.
            break;
        case Action::kMoveIk:
            solveIkDrag();
            m_frames.touch();
            break;
        case Action::kMoveTwist:
            twistSelectedJoint();
            m_frames.touch();
            break;
        case Action::kResizeIkChain:
            resizeIkChain(static_cast<int>(c.amount));
            break;
        case Action::kTurnIkPole:
            turnIkPole(c.amount);
            break;
        default:
            return false;
    }
    return true;
}

// The clip's timeline; false for any other action.
bool App::performClip(const Command& c) {
    Player& player = m_cast.clock();
    switch (c.action) {
        case Action::kTogglePlay:
            player.toggle();
            say((player.playing() ? "playing from frame " : "paused at frame ") +
                std::to_string(player.frame()) + "\n");
            break;
        case Action::kStep:
            player.step(static_cast<int>(c.amount));
            break;
        case Action::kFirstFrame:
            player.seek(0);
            break;
        case Action::kLastFrame:
            player.seek(player.frames() - 1);
            break;
        default:
            return false;
    }
    session().showFrame();
    m_cast.sync();
    return true;
}

// The mouse on the view: turning, moving and scaling it, clicks and
// hovering; false for any other action.
bool App::performView(const Command& c) {
    switch (c.action) {
        case Action::kStartRotate:
        case Action::kStartPan:
            m_controls.press(m_input.cursor(), c.action == Action::kStartPan
                                                   ? ViewControls::Drag::kPan
                                                   : ViewControls::Drag::kRotate);
            break;
        case Action::kMoveView:
            m_controls.move(m_input.cursor());
            m_frames.touch();
            break;
        case Action::kClick:
            selectAtCursor();
            m_controls.release();
            break;
        case Action::kEndView:
            m_controls.release();
            break;
        case Action::kZoom:
            m_controls.scroll(static_cast<float>(c.amount));
            break;
        case Action::kHover:
            hover();
            break;
        case Action::kLeaveView:
            m_hovered = -1;
            m_frames.touch();  // The panel shows hover states too.
            break;
        default:
            return false;
    }
    return true;
}

// The window, the view's keys and the terminal.
void App::performWindow(const Command& c) {
    switch (c.action) {
        case Action::kQuit:
            m_quit = true;
            break;
        case Action::kAskQuit:
            askToQuit();
            break;
        case Action::kDiscard:
            m_ask.discard();
            break;
        case Action::kCancel:
            m_ask.cancel();
            session().note("Cancelled: nothing changed.");
            break;
        case Action::kToggleHelp:
            m_options.help = !m_options.help;
            if (m_options.help) {
                say(kControlsHelp);
            }
            break;
        case Action::kCloseHelp:
            m_options.help = false;
            break;
        case Action::kTogglePanel:
            m_options.panel = !m_options.panel;
            break;
        case Action::kScreenshot:
            m_wantScreenshot = true;
            break;
        case Action::kToggleRecord:
            toggleRecording();
            break;
        case Action::kResetView:
            reframe(FitTo::kOnLoad);
            break;
        case Action::kViewFront:
        case Action::kViewSide:
        case Action::kViewTop:
            m_controls.showPreset(c.action == Action::kViewFront  ? render::ViewPreset::kFront
                                  : c.action == Action::kViewSide ? render::ViewPreset::kSide
                                                                  : render::ViewPreset::kTop);
            break;
        case Action::kToggleOrtho:
            m_options.orthographic = !m_options.orthographic;
            m_controls.setOrthographic(m_options.orthographic);
            break;
        case Action::kFrame:
            frameFigure();
            break;
        case Action::kToggleGround:
            m_options.ground = !m_options.ground;
            break;
        case Action::kStartPrompt:
            startPrompt();
            break;
        case Action::kPromptUnavailable:
            say("Standard input is closed: the 'c' prompt cannot read an answer.\n");
            break;
        case Action::kPrintPose:
            say(session().model().poseText());
            break;
        case Action::kPrintPoseBesidePrompt:
            // Not onto the line where the prompt waits; then it is reminded.
            say("\n" + session().model().poseText() +
                "(The terminal still waits: " + m_prompt.status() + ") ");
            break;
        default:
            break;
    }
}

// Esc or the close button with unsaved changes: asks in the window.
void App::askToQuit() {
    const std::vector<std::string> names = m_cast.unsavedNames();
    std::string subject;
    for (std::size_t i = 0; i < names.size(); ++i) {
        subject += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
    }
    std::vector<Session*> unsaved;
    for (std::size_t i = 0; i < m_cast.size(); ++i) {
        if (m_cast.session(i).unsaved()) {
            unsaved.push_back(&m_cast.session(i));
        }
    }
    m_ask.request(true, Question{subject, kQuitAction, names.size() > 1, unsaved},
                  [this] { m_quit = true; });
}

// 'c': the prompt asks its question (or, while it waits, reminds once).
void App::startPrompt() {
    if (const std::string text = m_prompt.start(promptJoints(session().model())); !text.empty()) {
        say("\n" + text);
    }
}

// A click: select the joint under the cursor, or deselect.
void App::selectAtCursor() {
    const int joint = jointUnder(m_input.cursor());
    session().select(joint);
    const SkeletalModel& m = session().model();
    say(joint < 0 ? std::string("selection cleared\n")
        : m.format() == SkeletalModel::Format::kBvh
            ? "selected joint " + std::to_string(joint) + " " + m.jointName(joint) + "\n"
            : "selected joint " + std::to_string(joint) + "\n");
}

void App::hover() {
    const int hovered = jointUnder(m_input.cursor());
    if (hovered != m_hovered) {
        m_hovered = hovered;
        m_frames.touch();
    }
}

// The chain an IK drag of `joint` turns: `bones` bones, or (0) the default
// chain (defaultIkChain: the limb, below a branch or a girdle).
std::vector<int> App::ikChainFor(int joint, int bones) const {
    const SkeletalModel& m = session().model();
    return bones > 0 ? ikChain(m, joint, bones) : defaultIkChain(m, joint);
}

// The IK drag a press at `cursor` would start; its chain has fewer than two
// joints when there is no joint there or it is the root.
App::IkDrag App::ikDragAt(glm::vec2 cursor) const {
    IkDrag ik;
    ik.joint = jointUnder(cursor);
    if (ik.joint < 0) {
        return ik;
    }
    ik.chain = ikChainFor(ik.joint, m_options.ikBones);
    const SkeletalModel& m = session().model();
    ik.anchor = glm::vec3(m.jointMatList[ik.joint][3]);
    const glm::vec3 size = currentBounds(m).size();
    ik.tolerance = 1e-4f * std::max({size.x, size.y, size.z, 1e-6f});
    return ik;
}

// Moves the IK drag's joint to the point under the cursor; the chain follows.
void App::solveIkDrag() {
    const glm::vec3 target = pointUnderCursor(pickInput(), inView(m_input.cursor()), m_ik.anchor);
    IkOptions options;
    options.tolerance = m_ik.tolerance;
    options.pole = m_ik.start.pole;
    options.limits = &session().limits();
    options.from = &m_ik.start.from;
    IkResult result;
    if (solveIk(session().model(), m_ik.chain, target, options, result)) {
        session().editPose(result.pose);
        m_ik.start.last = session().model().pose();
    }
}

// Shift+wheel in an IK drag: the elbow (knee) swings round the line from
// the shoulder (hip) to the hand (foot), 15 degrees a step.
void App::turnIkPole(double steps) {
    const SkeletalModel& m = session().model();
    glm::vec3& pole = m_ik.start.pole;
    if (glm::length(pole) <= 0.0f) {
        pole = ikBendDirection(m, m_ik.chain);  // Straight at the press: bent now, perhaps.
    }
    pole = skel::turnIkPole(m, m_ik.chain, pole, static_cast<float>(steps) * glm::radians(15.0f));
    solveIkDrag();
}

// A longer or shorter chain for this drag.
void App::resizeIkChain(int change) {
    const int bones = static_cast<int>(m_ik.chain.size()) - 1 + change;
    std::vector<int> chain = ikChainFor(m_ik.joint, std::max(bones, 1));
    if (chain.size() >= 2) {
        m_ik.chain = std::move(chain);
        m_ik.start = beginIkDrag(session().model(), m_ik.chain, nullptr);
        solveIkDrag();
    }
}

// Ctrl drag: turn the selected joint about the view axis by the angle the
// cursor sweeps around the joint's projected centre.
void App::twistSelectedJoint() {
    const SkeletalModel& m = session().model();
    const int joint = session().selected();
    const glm::vec3 centre = projectToScreen(pickInput(), glm::vec3(m.jointMatList[joint][3]));
    const glm::vec2 onWindow = glm::vec2(centre) / m_framebufferScale + m_layout.view.origin;
    const float angle = sweptAngle(onWindow, m_input.previousCursor(), m_input.cursor());
    const int parent = m.parent(joint);
    const glm::mat3 parentWorld = parent >= 0 ? glm::mat3(m.jointMatList[parent]) : glm::mat3(1.0f);
    // The view's rotation composed with the fit's (a Z-up figure is turned).
    const glm::mat3 fitRotation = glm::mat3(m_framing.fit.matrix) / m_framing.fit.scale;
    const glm::mat3 viewRotation = glm::mat3_cast(m_controls.view().rotation) * fitRotation;
    session().editJoint(joint,
                        twistJoint(parentWorld, m.joint(static_cast<std::size_t>(joint)).channels,
                                   m.jointAngles(joint), viewRotation, angle));
}

// Lines typed on the terminal, applied on this (the main) thread.
void App::applyTerminalInput() {
    while (std::optional<std::string> line = m_terminal.poll()) {
        const PosePrompt::Reply reply = m_prompt.answer(routePromptLine(*line));
        if (reply.command && !session().setJoint(reply.command->joint, reply.command->angles)) {
            say(session().message() + "; nothing changed.\n");
            continue;
        }
        say(reply.text);
        if (reply.command) {
            // The panel says it too; the terminal has just been told.
            std::string text = reply.text;
            text.erase(text.find_last_not_of('\n') + 1);
            session().note(text);
            m_toldMessage = text;
        }
        m_frames.touch();
    }
    if (m_prompt.active() && m_terminal.ended()) {
        m_prompt.cancel();
        say("\nStandard input closed: prompt cancelled, nothing changed.\n");
    }
}

}  // namespace skel::app
