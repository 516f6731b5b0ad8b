// Panel: the question Ask.h holds, asked in a window in the middle of the view.
#include <imgui.h>

#include <algorithm>
#include <filesystem>

#include "app/Ask.h"
#include "app/Panel.h"
#include "app/SaveName.h"

namespace skel::app {

namespace {

const ImVec4 kErrorColor(0.85f, 0.15f, 0.1f, 1.0f);

// Where "Save first" saves each session the question is about: the
// selected one to the File section's path (`motionPath`), as "Save motion
// as" would, the others to their own save names.
std::vector<std::string> savePaths(const std::vector<Session*>& targets, const Session& selected,
                                   const std::string& motionPath) {
    std::vector<std::string> paths;
    for (const Session* s : targets) {
        paths.push_back(s == &selected ? motionPath : defaultMotionPath(s->model().sourceName()));
    }
    return paths;
}

// Saves each target to its path: what the saves said, or "" with `error`
// the first failure's message (error "" when all were saved).
std::string saveAll(const std::vector<Session*>& targets, const std::vector<std::string>& paths,
                    std::string& error) {
    std::string saved;
    for (std::size_t i = 0; i < targets.size(); ++i) {
        if (!targets[i]->saveMotion(paths[i])) {
            error = targets[i]->message();
            return "";
        }
        saved += (saved.empty() ? "" : "\n") + targets[i]->message();
    }
    error.clear();
    return saved;
}

}  // namespace

std::string Panel::question(Ask& ask, Session& selected, const Rect& area) {
    if (!ask.pending()) {
        m_askError.clear();
        return "";
    }
    follow(selected);  // The motion path is the open model's, the panel hidden or not.
    const std::vector<Session*> targets = ask.question().sessions;
    const std::vector<std::string> paths = savePaths(targets, selected, m_motionPath);
    const bool canSave =
        !targets.empty() &&
        std::none_of(paths.begin(), paths.end(), [](const std::string& p) { return p.empty(); });
    const ImVec2 middle(area.origin.x + 0.5f * area.size.x, area.origin.y + 0.5f * area.size.y);
    ImGui::SetNextWindowPos(middle, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::Begin("Unsaved changes", nullptr,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove);
    ImGui::TextUnformatted(ask.headline().c_str());
    trace("question");
    noteWindow();
    if (!m_askError.empty()) {  // Saving failed: why, and it still asks.
        ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
        ImGui::TextUnformatted(m_askError.c_str());
        ImGui::PopStyleColor();
    }
    const bool discard = ImGui::Button((ask.discardLabel() + " (Enter)").c_str());
    trace("discard");
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel (Esc)");
    trace("cancel");
    bool save = false;
    if (canSave) {
        save = ImGui::Button(targets.size() == 1 ? "Save first" : "Save all first");
        trace("save-first");
        for (const std::string& path : paths) {  // Where, in full.
            ImGui::TextDisabled("  to %s", std::filesystem::absolute(path).string().c_str());
        }
    }
    ImGui::End();
    if (save) {
        const std::string saved = saveAll(targets, paths, m_askError);
        if (m_askError.empty()) {
            ask.discard();  // Which may remove the sessions saved: not touched after it.
        }
        return saved;
    }
    if (discard) {
        m_askError.clear();
        ask.discard();
    } else if (cancel) {
        m_askError.clear();
        ask.cancel();
        selected.note("Cancelled: nothing changed.");
    }
    return "";
}

}  // namespace skel::app
