#include "app/Panel.h"
#include "app/LabelLayout.h"
#include "app/SaveName.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>

#include "app/Help.h"
#include "skeleton/formats/Diagnostic.h"

namespace skel::app {

namespace {

// Children listed under one tree node; the rest are summarised.
constexpr std::size_t kMaxListedChildren = 500;
// Longest joint name shown in full in a row; longer ones end in "...".
constexpr std::size_t kMaxRowName = 32;

const ImVec4 kErrorColor(0.85f, 0.15f, 0.1f, 1.0f);
const ImVec4 kWaitingColor(0.1f, 0.35f, 0.8f, 1.0f);

// "joint 3" for a .skel joint, "3 LeftArm" for a named (BVH) one.
std::string jointLabel(const SkeletalModel& m, int joint) {
    return m.format() == SkeletalModel::Format::kBvh
               ? std::to_string(joint) + " " + m.jointName(joint)
               : "joint " + std::to_string(joint);
}

std::string shortened(std::string s, std::size_t max) {
    if (s.size() > max) {
        s.resize(max - 3);
        s += "...";
    }
    return s;
}

// A button, greyed out and inert unless `enabled`; true when pressed.
bool buttonIf(bool enabled, const char* label) {
    ImGui::BeginDisabled(!enabled);
    const bool pressed = ImGui::Button(label);
    ImGui::EndDisabled();
    return pressed;
}

}  // namespace

void Panel::trace(const char* name) {
    if (!m_trace) {
        return;
    }
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    char line[160];
    std::snprintf(line, sizeof line, "ui: %s %d %d %d %d\n", name, int(a.x), int(a.y),
                  int(b.x - a.x), int(b.y - a.y));
    std::string& last = m_traced[name];
    if (last != line) {
        last = line;
        m_traceOut += line;
    }
}

void Panel::endPass() {
    if (!m_traceOut.empty()) {
        std::fwrite(m_traceOut.data(), 1, m_traceOut.size(), stdout);
        std::fflush(stdout);
        m_traceOut.clear();
    }
}

// The current window's rectangle, for windowAt.
void Panel::noteWindow() {
    const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    Rect r;
    r.origin = glm::vec2(at.x, at.y);
    r.size = glm::vec2(size.x, size.y);
    m_windows.push_back(r);
}

bool Panel::windowAt(glm::vec2 point) const {
    for (const Rect& r : m_windows) {
        if (r.contains(point)) {
            return true;
        }
    }
    return false;
}

void Panel::fileSection(Session& session, Ask& ask) {
    ImGui::SetNextItemWidth(-100.0f);
    const bool enter = ImGui::InputTextWithHint("##open-path", ".skel, .bvh or .gltf/.glb file",
                                                &m_openPath, ImGuiInputTextFlags_EnterReturnsTrue);
    trace("open-path");
    ImGui::SameLine();
    if (ImGui::Button("Open") || enter) {
        openAsking(ask, session, {m_openPath});
    }
    trace("open");
    ImGui::SameLine();
    if (ImGui::Button("Add")) {
        m_addPath = m_openPath;  // Another character (App::addCharacter).
    }
    trace("add");
    ImGui::BeginDisabled(session.recentFiles().empty());
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##recent", "Recent files")) {
        for (const std::string& path : session.recentFiles()) {
            if (ImGui::Selectable(path.c_str())) {
                m_openPath = path;
                openSkeletonAsking(ask, session, path);
            }
        }
        ImGui::EndCombo();
    }
    ImGui::EndDisabled();

    ImGui::SetNextItemWidth(-120.0f);
    ImGui::InputText("##motion-path", &m_motionPath);
    trace("motion-path");
    ImGui::SameLine();
    if (ImGui::Button("Save motion as")) {
        session.saveMotion(m_motionPath);
    }
    trace("save-motion");
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Writes the skeleton and its motion, edits included, as BVH");
    }
}

void Panel::motionSection(Session& session, ViewOptions& options) {
    Player& player = m_clock ? *m_clock : session.player();
    const int last = player.frames() - 1;
    if (ImGui::Button("|<")) {
        player.seek(0);
    }
    trace("first-frame");
    ImGui::SameLine();
    if (ImGui::Button("<")) {
        player.step(-1);
    }
    trace("previous-frame");
    ImGui::SameLine();
    if (ImGui::Button(player.playing() ? "Pause" : "Play", ImVec2(60.0f, 0.0f))) {
        player.toggle();
    }
    trace("play");
    ImGui::SameLine();
    if (ImGui::Button(">")) {
        player.step(1);
    }
    trace("next-frame");
    ImGui::SameLine();
    if (ImGui::Button(">|")) {
        player.seek(last);
    }
    trace("last-frame");
    ImGui::SameLine();
    bool loop = player.loop();
    if (ImGui::Checkbox("Loop", &loop)) {
        player.setLoop(loop);
    }
    int frame = player.frame();
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::SliderInt("##frame", &frame, 0, last, "frame %d")) {
        player.seek(frame);
    }
    trace("frame-slider");
    if (!m_clock) {
        timelineMarks(session, m_motionPanel);  // The session's frames, not a scene's.
    }
    ImGui::Text("frame %d / %d   %.2f / %.2f s", player.frame(), last, player.time(),
                last * player.frameTime());
    trace("frame-counter");
    if (m_trace && m_tracedFrame != player.frame()) {
        m_tracedFrame = player.frame();
        m_traceOut += "state: frame " + std::to_string(m_tracedFrame) + "\n";
    }
    float speed = player.speed();
    ImGui::SetNextItemWidth(120.0f);
    if (ImGui::SliderFloat("speed", &speed, Player::kMinSpeed, Player::kMaxSpeed, "%.2fx",
                           ImGuiSliderFlags_Logarithmic)) {
        player.setSpeed(speed);
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("1x")) {
        player.setSpeed(1.0f);
    }
    bool exact = session.exactFrames();
    if (ImGui::Checkbox("Exact frames", &exact)) {
        session.setExactFrames(exact);
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Off: poses between frames are interpolated (slerp)");
    }
    ImGui::SameLine();
    ImGui::Checkbox("Follow root", &options.follow);
    trace("follow");
    motionPicturesSection(
        options.pictures, true,
        [](void* panel, const char* name) { static_cast<Panel*>(panel)->trace(name); }, this);
    session.showFrame();
}

void Panel::jointEditor(Session& session) {
    const int joint = session.selected();
    if (joint < 0) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("Click a joint (in the view or the tree) to pose it.");
        ImGui::PopStyleColor();
        return;
    }
    const SkeletalModel& m = session.model();
    const Joint& j = m.joint(joint);
    std::string title = jointLabel(m, joint);
    title[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(title[0])));
    ImGui::TextWrapped("%s", title.c_str());
    if (!j.channels.hasRotation()) {
        ImGui::TextDisabled(j.endSite ? "An End Site: it ends a bone and cannot turn."
                                      : "It has no rotation channels.");
        return;
    }
    if (session.player().hasClip()) {
        ImGui::SameLine();
        ImGui::TextDisabled("(frame %d)", session.editFrame());
    }
    // Shown in (-180, 180]: a value typed or read from a file outside it is
    // the same rotation, and a slider cannot show it.
    glm::vec3 angles = m.jointAngles(joint);
    if (m_trace && (m_tracedJoint != joint || m_tracedAngles != angles)) {
        m_tracedJoint = joint;
        m_tracedAngles = angles;
        char line[160];
        std::snprintf(line, sizeof line, "state: joint %d angles %g %g %g\n", joint, angles.x,
                      angles.y, angles.z);
        m_traceOut += line;
    }
    glm::vec3 shown = angles;
    for (int k = 0; k < 3; ++k) {
        shown[k] = std::remainder(angles[k], 360.0f);
        if (shown[k] == -180.0f) {
            shown[k] = 180.0f;
        }
    }
    static const char* const kAxes[] = {"X", "Y", "Z"};
    static const char* const kTraceNames[] = {"slider-x", "slider-y", "slider-z"};
    static const Channel kRotations[] = {Channel::kXrotation, Channel::kYrotation,
                                         Channel::kZrotation};
    for (int k = 0; k < 3; ++k) {
        // An axis the joint has no channel for stays at 0.
        ImGui::BeginDisabled(!j.channels.has(kRotations[k]));
        shown[k] = shownValue(shown[k], 0.1f);  // Never "-0.0 deg".
        const bool changed = ImGui::SliderFloat(kAxes[k], &shown[k], -180.0f, 180.0f, "%.1f deg");
        ImGui::EndDisabled();
        trace(kTraceNames[k]);
        if (ImGui::IsItemActivated()) {
            session.beginEdit();
        }
        if (changed) {
            angles[k] = shown[k];
            session.editJoint(joint, angles);
        }
        if (ImGui::IsItemDeactivated()) {
            session.endEdit();
        }
    }
    ImGui::TextDisabled("Ctrl+click a slider to type a value.");
    if (ImGui::Button("Reset joint")) {
        session.resetJoint(joint);
    }
    trace("reset-joint");
}

// Posing by hand: IK drags and mirroring.
void Panel::handSection(Session& session, ViewOptions& options) {
    ImGui::Checkbox("IK drag", &options.ikDrag);
    trace("ik-drag");
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip(
            "A plain left drag on a joint moves it and its limb follows\n"
            "(Alt + left drag always does)");
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(80.0f);
    if (ImGui::InputInt("bones", &options.ikBones)) {
        options.ikBones = std::clamp(options.ikBones, 0, 64);
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip(
            "How many bones an IK drag turns; 0: the limb, up to a branch or a\n"
            "collarbone (hand -> upper arm). Scroll while dragging to change it.");
    }
    const bool symmetric = session.symmetry().found;
    ImGui::BeginDisabled(!symmetric);
    if (ImGui::Button("Mirror L->R")) {
        session.mirror(MirrorMode::kLeftToRight);
    }
    trace("mirror-left-to-right");
    ImGui::SameLine();
    if (ImGui::Button("R->L")) {
        session.mirror(MirrorMode::kRightToLeft);
    }
    trace("mirror-right-to-left");
    ImGui::SameLine();
    if (ImGui::Button("Flip")) {
        session.mirror(MirrorMode::kFlip);
    }
    trace("mirror-flip");
    ImGui::EndDisabled();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", symmetric ? session.symmetry().describe().c_str()
                                       : "No mirror symmetry found in the rest pose.");
    ImGui::PopStyleColor();
}

void Panel::viewSection(ViewOptions& options, PanelActions& actions, bool hasClip) {
    ImGui::Checkbox("Joints", &options.joints);
    ImGui::SameLine();
    ImGui::Checkbox("Bones", &options.bones);
    ImGui::SameLine();
    ImGui::Checkbox("Labels", &options.labels);
    trace("labels");
    ImGui::Checkbox("Ground", &options.ground);
    trace("ground");
    ImGui::SameLine();
    ImGui::Checkbox("World axes", &options.worldAxes);
    ImGui::SameLine();
    ImGui::Checkbox("Local axes", &options.localAxes);
    ImGui::TextUnformatted("Up:");
    ImGui::SameLine();
    int up = options.zUp ? 1 : 0;
    actions.refit |= ImGui::RadioButton("Y", &up, 0);
    ImGui::SameLine();
    actions.refit |= ImGui::RadioButton("Z", &up, 1);
    options.zUp = up == 1;
    ImGui::SameLine();
    actions.frame |= ImGui::Button("Frame (f)");
    trace("frame");
    if (hasClip) {
        ImGui::SameLine();
        ImGui::Checkbox("whole path", &options.fitPath);
    }
    ImGui::Checkbox("Labels in screenshots ('s')", &options.labelsInScreenshots);
    trace("labels-in-screenshots");
    ImGui::Checkbox("Character names", &options.names);  // With several characters.
    viewButtons(options, actions);
}

// The camera presets and the lens, as keys 1, 3, 7 and 5.
void Panel::viewButtons(ViewOptions& options, PanelActions& actions) {
    ImGui::TextUnformatted("View:");
    const char* const names[] = {"Front (1)", "Side (3)", "Top (7)"};
    const char* const traced[] = {"view-front", "view-side", "view-top"};
    for (int p = 0; p < 3; ++p) {
        ImGui::SameLine();
        if (ImGui::Button(names[p])) {
            actions.preset = p;
        }
        trace(traced[p]);
    }
    ImGui::SameLine();
    ImGui::Checkbox("Ortho (5)", &options.orthographic);
    trace("ortho");
}

void Panel::jointTree(Session& session, const Joint* joint, int depth) {
    const SkeletalModel& m = session.model();
    const int index = joint->index;
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow |
                               ImGuiTreeNodeFlags_OpenOnDoubleClick |
                               ImGuiTreeNodeFlags_SpanAvailWidth;
    if (joint->children.empty()) {
        flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
    }
    const bool selected = session.selected() == index;
    if (selected) {
        flags |= ImGuiTreeNodeFlags_Selected;
    }
    if (depth < 3) {
        ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    }
    if (std::binary_search(m_reveal.begin(), m_reveal.end(), index)) {
        ImGui::SetNextItemOpen(true);
    }
    std::string label = shortened(jointLabel(m, index), kMaxRowName);
    if (joint->endSite) {
        label += "  (end)";
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(joint->channels.hasRotation()
                                                                      ? ImGuiCol_Text
                                                                      : ImGuiCol_TextDisabled));
    const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<std::intptr_t>(index)),
                                        flags, "%s", label.c_str());
    ImGui::PopStyleColor();
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen() && joint->channels.hasRotation()) {
        session.select(index);
        m_revealed = index;  // Chosen here: already in sight.
    }
    if (ImGui::IsItemHovered()) {
        const std::size_t n = joint->children.size();
        ImGui::SetTooltip("%s\ndepth %d, %s%s", jointLabel(m, index).c_str(), depth,
                          counted(n, "child", "children").c_str(),
                          joint->endSite ? "\nEnd Site: cannot turn" : "");
    }
    if (selected && m_revealed != index) {
        ImGui::SetScrollHereY(0.5f);
        ImGui::SetScrollHereX(0.0f);
        m_revealed = index;
    }
    if (index < 16) {
        const std::string name = "tree-joint-" + std::to_string(index);
        trace(name.c_str());
    }
    if (open && !joint->children.empty()) {
        const std::size_t n = joint->children.size();
        for (std::size_t i = 0; i < n && i < kMaxListedChildren; ++i) {
            jointTree(session, joint->children[i], depth + 1);
        }
        if (n > kMaxListedChildren) {
            ImGui::TextDisabled("... and %zu more", n - kMaxListedChildren);
        }
        ImGui::TreePop();
    }
}

// Keeps the panel's own state in step with the session: a new model's
// motion path, and the selection's ancestors to open when it changed
// outside the tree.
void Panel::follow(const Session& session) {
    const SkeletalModel& m = session.model();
    if (&session != m_followed || session.loads() != m_loads) {
        m_followed = &session;  // With several characters: another one selected.
        m_loads = session.loads();
        m_motionPath = defaultMotionPath(m.sourceName());
        m_revealed = -1;
    }
    m_reveal.clear();
    if (session.selected() >= 0 && session.selected() != m_revealed) {
        for (int j = m.parent(session.selected()); j >= 0; j = m.parent(j)) {
            m_reveal.push_back(j);
        }
        std::sort(m_reveal.begin(), m_reveal.end());
    }
}

// The file's name and size, what the terminal waits for and the last message.
void Panel::header(const Session& session, const std::string& waiting) {
    const SkeletalModel& m = session.model();
    ImGui::TextWrapped("%s", m.sourceName().c_str());
    ImGui::TextDisabled("%zu joints, %zu bones, depth %d   h: help", m.jointCount(), m.boneCount(),
                        m.maxDepth());
    if (!waiting.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kWaitingColor);
        ImGui::TextWrapped("Terminal: %s", waiting.c_str());
        ImGui::PopStyleColor();
        trace("waiting");
    }
    // The status line keeps its place when it is cleared: the widgets below
    // do not jump up under the cursor.
    if (session.messageIsError()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    }
    ImGui::TextWrapped("%s", session.message().empty() ? " " : session.message().c_str());
    if (session.messageIsError()) {
        ImGui::PopStyleColor();
    }
    trace("message");
}

void Panel::poseSection(Session& session, ViewOptions& options) {
    if (!m_characterName.empty()) {
        ImGui::TextDisabled("Character: %s", m_characterName.c_str());
    }
    jointEditor(session);
    if (ImGui::Button("Reset all")) {
        session.resetAll();
    }
    trace("reset-all");
    ImGui::SameLine();
    if (buttonIf(session.history().undoSteps() > 0, "Undo")) {
        session.undo();
    }
    trace("undo");
    ImGui::SameLine();
    if (buttonIf(session.history().redoSteps() > 0, "Redo")) {
        session.redo();
    }
    trace("redo");
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::InputText("##pose-path", &m_posePath);
    trace("pose-path");
    if (ImGui::Button("Load pose")) {
        session.openPose(m_posePath);
    }
    trace("load-pose");
    ImGui::SameLine();
    if (ImGui::Button("Save pose")) {
        session.savePose(m_posePath);
    }
    trace("save-pose");
    handSection(session, options);
}

void Panel::treeSection(Session& session) {
    // At least a few rows, however full the panel above is; deep trees
    // scroll sideways instead of leaving the panel.
    const float rows = ImGui::GetTextLineHeightWithSpacing();
    const float height = std::max(ImGui::GetContentRegionAvail().y - rows * 0.5f, rows * 8.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_IndentSpacing, 12.0f);
    if (ImGui::BeginChild("tree", ImVec2(0, height), true, ImGuiWindowFlags_HorizontalScrollbar)) {
        if (session.model().rootJoint()) {
            jointTree(session, session.model().rootJoint(), 0);
        }
    }
    ImGui::EndChild();
    ImGui::PopStyleVar();
}

PanelActions Panel::build(Session& session, ViewOptions& options, const Rect& area,
                          const std::string& waiting, Ask& ask) {
    PanelActions actions;
    follow(session);
    ImGui::SetNextWindowPos(ImVec2(area.origin.x, area.origin.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(area.size.x, area.size.y), ImGuiCond_Always);
    ImGui::Begin("Skeleton", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoTitleBar |
                     ImGuiWindowFlags_NoBringToFrontOnFocus);
    header(session, waiting);
    if (m_characters) {
        m_characters([this](const char* name) { trace(name); });
    }
    if ((m_clock ? *m_clock : session.player()).hasClip() &&
        ImGui::CollapsingHeader("Motion", ImGuiTreeNodeFlags_DefaultOpen)) {
        motionSection(session, options);
        actions.record = recordControls(m_record);
    }
    if (ImGui::CollapsingHeader("Pose", ImGuiTreeNodeFlags_DefaultOpen)) {
        poseSection(session, options);
    }
    if (ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) {
        fileSection(session, ask);
    }
    const bool editMotion = ImGui::CollapsingHeader("Edit motion");
    trace("edit-motion");
    if (editMotion) {
        motionEditSection(session, m_motionPanel, [this](const char* name) { trace(name); });
    }
    const bool view = ImGui::CollapsingHeader("View");
    trace("view");
    if (view) {
        viewSection(options, actions, session.player().hasClip());
    }
    if (ImGui::CollapsingHeader("Joints", ImGuiTreeNodeFlags_DefaultOpen)) {
        treeSection(session);
    }
    ImGui::End();
    session.showFrame();  // The timeline or an undo may have moved the clip.
    actions.add = std::move(m_addPath);
    m_addPath.clear();
    return actions;
}

void Panel::drawOverlay(const Session& session, const PickInput& view, const Rect& area,
                        float scale, int hovered, ViewOptions& options,
                        const std::vector<int>& ikChain) {
    // The joints' labels are drawn into the view by the renderer (render/Labels.h).
    const ImVec2 lo(area.origin.x, area.origin.y);
    const ImVec2 hi(area.origin.x + area.size.x, area.origin.y + area.size.y);
    const SkeletalModel& m = session.model();
    // The chain an IK drag turns, over the figure (and still within the view).
    ImDrawList* front = ImGui::GetForegroundDrawList();
    front->PushClipRect(lo, hi, false);
    for (std::size_t k = 0; k + 1 < ikChain.size(); ++k) {
        const glm::vec3 a = projectToScreen(view, glm::vec3(m.jointMatList[ikChain[k]][3]));
        const glm::vec3 b = projectToScreen(view, glm::vec3(m.jointMatList[ikChain[k + 1]][3]));
        if (a.z > 0.0f && b.z > 0.0f) {
            front->AddLine(ImVec2(lo.x + a.x / scale, lo.y + a.y / scale),
                           ImVec2(lo.x + b.x / scale, lo.y + b.y / scale),
                           IM_COL32(235, 120, 20, 200), 4.0f);
        }
    }
    front->PopClipRect();
    if (hovered >= 0) {
        const glm::vec3 a = m.jointAngles(hovered);
        const Joint& j = m.joint(hovered);
        ImGui::SetTooltip("%s\nangles %.1f %.1f %.1f deg%s", jointLabel(m, hovered).c_str(),
                          shownValue(a.x, 0.1f), shownValue(a.y, 0.1f), shownValue(a.z, 0.1f),
                          j.channels.hasRotation() ? "" : "\ncannot turn");
    }
    const ImVec2 middle(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y));
    if (options.help) {
        ImGui::SetNextWindowPos(middle, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
        ImGui::SetNextWindowBgAlpha(0.95f);
        if (ImGui::Begin("Controls (h to close)", &options.help,
                         ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                             ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove)) {
            ImGui::TextUnformatted(kControlsHelp);
        }
        trace("help");
        noteWindow();
        ImGui::End();
    }
}

}  // namespace skel::app
