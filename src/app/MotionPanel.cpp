#include "app/MotionPanel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace skel::app {

namespace {

// The timeline's x for frame f, and the frame under x, in the item's rect.
float frameX(const ImVec2& lo, const ImVec2& hi, int f, int last) {
    return lo.x +
           (hi.x - lo.x) * (last > 0 ? static_cast<float>(f) / static_cast<float>(last) : 0.0f);
}

int frameAt(const ImVec2& lo, const ImVec2& hi, float x, int last) {
    const float u = std::clamp((x - lo.x) / std::max(1.0f, hi.x - lo.x), 0.0f, 1.0f);
    return static_cast<int>(std::lround(u * static_cast<float>(last)));
}

void rangeControls(Session& session, const std::function<void(const char*)>& trace) {
    const MotionEdits& e = session.motionEdits();
    const int last = session.player().frames() - 1;
    bool on = e.range.has_value();
    if (ImGui::Checkbox("Edit over frames", &on)) {
        const int f = session.player().frame();
        on ? session.setRange(f, f) : session.clearRange();
    }
    trace("edit-over-frames");
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip(
            "Every pose change inside the range goes into all of it, eased in and "
            "out (Shift-drag on the timeline marks one)");
    }
    if (e.range) {
        int r[2] = {e.range->first, e.range->last};
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::DragInt2("##range", r, 0.5f, 0, last, "frame %d")) {
            session.setRange(r[0], r[1]);
        }
    }
    int ease[2] = {e.easeIn, e.easeOut};
    ImGui::SetNextItemWidth(120.0f);
    if (ImGui::DragInt2("ease in, out", ease, 0.2f, 0, std::max(1, last))) {
        session.setEases(ease[0], ease[1]);
    }
}

void keyControls(Session& session, const std::function<void(const char*)>& trace) {
    if (ImGui::Button("Key pose (K)")) {
        session.keyPose();
    }
    trace("key-pose");
    const std::vector<Key> keys = session.motionEdits().keys.keys();
    for (const Key& k : keys) {
        ImGui::PushID(k.frame);
        ImGui::Text("key %d", k.frame);
        ImGui::SameLine(80.0f);
        if (ImGui::SmallButton("go")) {
            session.player().seek(k.frame);
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("move here")) {
            session.moveKey(k.frame, session.player().frame());
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("delete")) {
            session.deleteKey(k.frame);
        }
        ImGui::PopID();
    }
}

void clipControls(Session& session, MotionPanelState& state,
                  const std::function<void(const char*)>& trace) {
    if (ImGui::Button("Trim to range")) {
        session.trimToRange();
    }
    trace("trim");
    ImGui::SameLine();
    if (ImGui::Button("Reverse")) {
        session.reverseMotion();
    }
    trace("reverse");
    ImGui::SetNextItemWidth(70.0f);
    ImGui::InputFloat("##fps", &state.fps, 0.0f, 0.0f, "%.1f");
    ImGui::SameLine();
    if (ImGui::Button("Resample (fps)")) {
        session.resampleMotion(state.fps);
    }
    trace("resample");
}

}  // namespace

void timelineMarks(Session& session, MotionPanelState& state) {
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    const int last = session.player().frames() - 1;
    const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
    const ImGuiIO& io = ImGui::GetIO();
    if (io.KeyShift && hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        state.dragStart = frameAt(lo, hi, io.MousePos.x, last);
    }
    if (state.dragStart >= 0 && active && io.KeyShift) {
        const int now = frameAt(lo, hi, io.MousePos.x, last);
        const auto& r = session.motionEdits().range;
        if (!r || r->first != std::min(now, state.dragStart) ||
            r->last != std::max(now, state.dragStart)) {
            session.setRange(state.dragStart, now);
        }
    }
    if (!active) {
        state.dragStart = -1;
    }
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const MotionEdits& e = session.motionEdits();
    if (e.range) {
        const float a = frameX(lo, hi, std::max(0, e.range->first - e.range->easeIn), last);
        const float b = frameX(lo, hi, e.range->first, last);
        const float c = frameX(lo, hi, e.range->last, last);
        const float d = frameX(lo, hi, std::min(last, e.range->last + e.range->easeOut), last);
        draw->AddRectFilled(ImVec2(a, hi.y - 5.0f), ImVec2(b, hi.y), IM_COL32(240, 150, 40, 110));
        draw->AddRectFilled(ImVec2(b, hi.y - 5.0f), ImVec2(std::max(c, b + 2.0f), hi.y),
                            IM_COL32(240, 150, 40, 230));
        draw->AddRectFilled(ImVec2(c, hi.y - 5.0f), ImVec2(d, hi.y), IM_COL32(240, 150, 40, 110));
    }
    for (const Key& k : e.keys.keys()) {
        const float x = frameX(lo, hi, k.frame, last);
        draw->AddTriangleFilled(ImVec2(x - 4.0f, lo.y), ImVec2(x + 4.0f, lo.y),
                                ImVec2(x, lo.y + 6.0f), IM_COL32(250, 220, 60, 255));
    }
}

void motionEditSection(Session& session, MotionPanelState& state,
                       const std::function<void(const char*)>& trace) {
    if (session.player().hasClip()) {
        rangeControls(session, trace);
    }
    keyControls(session, trace);
    if (session.player().hasClip()) {
        clipControls(session, state, trace);
    }
}

}  // namespace skel::app
