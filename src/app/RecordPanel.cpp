#include "app/RecordPanel.h"

#include <imgui.h>

#include <string>

namespace skel::app {

RecordRequest recordControls(const RecordProgress& progress) {
    RecordRequest request;
    if (!progress.active) {
        request.start = ImGui::Button("Record video (v)");
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip(
                "An MP4 of the view while the clip plays from its first to its "
                "last frame, in the screenshot folder");
        }
        return request;
    }
    const float done = progress.total > 0
                           ? static_cast<float>(progress.taken) / static_cast<float>(progress.total)
                           : 1.0f;
    const std::string label = progress.finishing ? std::string("finishing")
                                                 : "frame " + std::to_string(progress.taken) +
                                                       " / " + std::to_string(progress.total);
    ImGui::ProgressBar(done, ImVec2(-80.0f, 0.0f), label.c_str());
    ImGui::SameLine();
    ImGui::BeginDisabled(progress.finishing);
    request.cancel = ImGui::Button("Cancel");
    ImGui::EndDisabled();
    return request;
}

}  // namespace skel::app
