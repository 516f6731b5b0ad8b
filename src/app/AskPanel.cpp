// Panel: the question Ask.h holds, asked in a window in the middle of the view.
#include <imgui.h>

#include <filesystem>

#include "app/Ask.h"
#include "app/Panel.h"

namespace skel::app {

namespace {

const ImVec4 kErrorColor(0.85f, 0.15f, 0.1f, 1.0f);

}  // namespace

void Panel::question(Ask& ask, Session& session, const Rect& area) {
    if (!ask.pending()) {
        return;
    }
    follow(session);  // The motion path is the open model's, the panel hidden or not.
    const ImVec2 middle(area.origin.x + 0.5f * area.size.x, area.origin.y + 0.5f * area.size.y);
    ImGui::SetNextWindowPos(middle, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::Begin("Unsaved changes", nullptr,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove);
    ImGui::TextUnformatted(ask.headline().c_str());
    trace("question");
    noteWindow();
    if (session.messageIsError()) {  // Saving failed: why, and it still asks.
        ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
        ImGui::TextUnformatted(session.message().c_str());
        ImGui::PopStyleColor();
    }
    const bool discard = ImGui::Button((ask.discardLabel() + " (Enter)").c_str());
    trace("discard");
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel (Esc)");
    trace("cancel");
    // The motion path of the File section, as "Save motion as" writes it.
    bool save = false;
    if (!m_motionPath.empty()) {
        save = ImGui::Button(
            ("Save motion as " + std::filesystem::path(m_motionPath).filename().string() + " first")
                .c_str());
        trace("save-first");
    }
    ImGui::End();
    if (save && session.saveMotion(m_motionPath)) {
        const std::string saved = session.message();
        ask.discard();
        // Both are said: the save, then what followed (if it said anything).
        if (!session.messageIsError() && session.message() != saved) {
            session.note(saved + "\n" + session.message());
        }
    } else if (discard) {
        ask.discard();
    } else if (cancel) {
        ask.cancel();
        session.note("Cancelled: nothing changed.");
    }
}

}  // namespace skel::app
