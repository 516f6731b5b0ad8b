#include "app/Panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cctype>
#include <cstdio>
#include <string>

namespace skel::app {

namespace {

// Children listed under one tree node; the rest are summarised.
constexpr std::size_t kMaxListedChildren = 500;
// Labels drawn at most (a label per joint of a huge model helps nobody).
constexpr std::size_t kMaxLabels = 2000;

const ImVec4 kErrorColor(0.85f, 0.15f, 0.1f, 1.0f);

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
        std::fputs(line, stdout);
        std::fflush(stdout);
    }
}

namespace {

// "joint 3" for a .skel joint, "3 LeftArm" for a named (BVH) one.
std::string jointLabel(const SkeletalModel& m, int joint) {
    return m.format() == SkeletalModel::Format::kBvh
               ? std::to_string(joint) + " " + m.jointName(joint)
               : "joint " + std::to_string(joint);
}

}  // namespace

void Panel::jointTree(Session& session, const Joint* joint, int depth) {
    const int index = joint->index;
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow |
                               ImGuiTreeNodeFlags_OpenOnDoubleClick |
                               ImGuiTreeNodeFlags_SpanAvailWidth;
    if (joint->children.empty()) {
        flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
    }
    if (session.selected() == index) {
        flags |= ImGuiTreeNodeFlags_Selected;
    }
    if (depth < 3) {
        ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    }
    const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<std::intptr_t>(index)),
                                        flags, "%s", jointLabel(session.model(), index).c_str());
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) {
        session.select(index);
    }
    if (index < 16) {
        const std::string name = "tree-joint-" + std::to_string(index);
        trace(name.c_str());
    }
    ImGui::SameLine();
    ImGui::TextDisabled("depth %d, %zu children", depth, joint->children.size());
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

void Panel::jointEditor(Session& session) {
    const int joint = session.selected();
    if (joint < 0) {
        ImGui::TextDisabled("Click a joint (in the view or the tree) to pose it.");
        return;
    }
    const SkeletalModel& m = session.model();
    const Joint& j = *m.joints()[static_cast<std::size_t>(joint)];
    std::string title = jointLabel(m, joint);
    title[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(title[0])));
    ImGui::Text("%s", title.c_str());
    if (!j.channels.hasRotation()) {
        ImGui::TextDisabled(j.endSite ? "An End Site: it ends a bone and cannot turn."
                                      : "It has no rotation channels.");
        return;
    }
    glm::vec3 angles = m.jointAngles(joint);
    static const char* const kAxes[] = {"X", "Y", "Z"};
    static const char* const kTraceNames[] = {"slider-x", "slider-y", "slider-z"};
    static const Channel kRotations[] = {Channel::kXrotation, Channel::kYrotation,
                                         Channel::kZrotation};
    for (int k = 0; k < 3; ++k) {
        // An axis the joint has no channel for stays at 0.
        ImGui::BeginDisabled(!j.channels.has(kRotations[k]));
        const bool changed = ImGui::SliderFloat(kAxes[k], &angles[k], -180.0f, 180.0f, "%.1f deg");
        ImGui::EndDisabled();
        trace(kTraceNames[k]);
        if (ImGui::IsItemActivated()) {
            session.beginEdit();
        }
        if (changed) {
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

void Panel::build(Session& session, ViewOptions& options) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(vp->WorkPos, ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(kWidth, vp->WorkSize.y), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.92f);
    ImGui::Begin("Skeleton", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoSavedSettings);

    const SkeletalModel& m = session.model();
    ImGui::TextWrapped("%s", m.sourceName().c_str());
    ImGui::TextDisabled("%zu joints, %zu bones, depth %d", m.jointCount(), m.boneCount(),
                        m.maxDepth());
    ImGui::Separator();

    jointEditor(session);
    if (ImGui::Button("Reset all (rest pose)")) {
        session.resetAll();
    }
    trace("reset-all");
    ImGui::BeginDisabled(session.history().undoSteps() == 0);
    if (ImGui::Button("Undo")) {
        session.undo();
    }
    trace("undo");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(session.history().redoSteps() == 0);
    if (ImGui::Button("Redo")) {
        session.redo();
    }
    trace("redo");
    ImGui::EndDisabled();
    ImGui::Separator();

    ImGui::Text("Pose file");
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
    if (!session.message().empty()) {
        if (session.messageIsError()) {
            ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
        }
        ImGui::TextWrapped("%s", session.message().c_str());
        if (session.messageIsError()) {
            ImGui::PopStyleColor();
        }
    }
    ImGui::Separator();

    ImGui::Checkbox("Joints", &options.joints);
    ImGui::SameLine();
    ImGui::Checkbox("Bones", &options.bones);
    ImGui::SameLine();
    ImGui::Checkbox("Labels", &options.labels);
    trace("labels");
    ImGui::Checkbox("Grid", &options.grid);
    ImGui::SameLine();
    ImGui::Checkbox("World axes", &options.worldAxes);
    ImGui::SameLine();
    ImGui::Checkbox("Local axes", &options.localAxes);
    ImGui::Separator();

    ImGui::TextDisabled("Joints");
    if (ImGui::BeginChild("tree", ImVec2(0, -ImGui::GetTextLineHeightWithSpacing() * 3))) {
        if (m.rootJoint()) {
            jointTree(session, m.rootJoint(), 0);
        }
    }
    ImGui::EndChild();
    ImGui::TextDisabled(
        "Click: select   Ctrl+drag: turn joint\nCtrl+Z / Ctrl+Shift+Z: undo / redo"
        "\nShift+H: hide this panel");
    ImGui::End();
}

void Panel::drawOverlay(const Session& session, const PickInput& view, float scale, int hovered,
                        const ViewOptions& options) {
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    const SkeletalModel& m = session.model();
    if (options.labels) {
        for (std::size_t i = 0; i < m.jointCount() && i < kMaxLabels; ++i) {
            const glm::vec3 p = projectToScreen(view, glm::vec3(m.jointMatList[i][3]));
            if (p.z > 0.0f) {
                char text[16];
                std::snprintf(text, sizeof text, "%zu", i);
                draw->AddText(ImVec2(p.x / scale + 6.0f, p.y / scale - 14.0f),
                              IM_COL32(40, 40, 40, 255), text);
            }
        }
    }
    if (hovered >= 0) {
        const glm::vec3 a = m.jointAngles(hovered);
        ImGui::SetTooltip("%s\nangles %.1f %.1f %.1f deg", jointLabel(m, hovered).c_str(), a.x, a.y,
                          a.z);
    }
}

}  // namespace skel::app
