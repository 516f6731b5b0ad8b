#include "app/CharactersPanel.h"

#include <imgui.h>

#include <algorithm>
#include <string>

namespace skel::app {

namespace {

// One character's row: swatch, name, toggles, Remove; placement and offset.
void characterRow(Cast& cast, std::size_t i, int up, CastRequest& request,
                  const std::function<void(const char*)>& trace) {
    skel::Character& c = cast.character(i);
    ImGui::PushID(static_cast<int>(i));
    request.changed |= ImGui::ColorEdit3("##colour", &c.colour.x, ImGuiColorEditFlags_NoInputs);
    ImGui::SameLine();
    if (ImGui::Selectable(c.name.c_str(), i == cast.selected(), 0, ImVec2(90.0f, 0.0f))) {
        request.select = static_cast<int>(i);
    }
    trace(("character-" + std::to_string(i)).c_str());
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%s", cast.session(i).model().sourceName().c_str());
    }
    ImGui::SameLine();
    request.changed |= ImGui::Checkbox("shown", &c.visible);
    ImGui::SameLine();
    request.changed |= ImGui::Checkbox("solo", &c.solo);
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) {
        request.remove = static_cast<int>(i);
    }
    trace(("remove-" + std::to_string(i)).c_str());
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Remove this character");
    }
    const int depth = up == 2 ? 1 : 2;  // The ground's other axis.
    float ground[2] = {c.placement.x, c.placement[depth]};
    ImGui::SetNextItemWidth(130.0f);
    if (ImGui::DragFloat2("##place", ground, 0.01f * std::max(1.0f, c.clipBox.size().x))) {
        c.placement.x = ground[0];
        c.placement[depth] = ground[1];
        request.changed = true;
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Placement on the ground (scene units)");
    }
    ImGui::SameLine();
    float offset = static_cast<float>(c.timeOffset);
    ImGui::SetNextItemWidth(70.0f);
    if (ImGui::DragFloat("s##offset", &offset, 0.01f, -1e4f, 1e4f, "%+.2f")) {
        c.timeOffset = offset;
        request.retime = true;
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Time offset: the scene time its clip starts at, in seconds");
    }
    ImGui::PopID();
}

}  // namespace

CastRequest charactersSection(Cast& cast, int up, const std::function<void(const char*)>& trace) {
    CastRequest request;
    if (!ImGui::CollapsingHeader("Characters", ImGuiTreeNodeFlags_DefaultOpen)) {
        return request;
    }
    for (std::size_t i = 0; i < cast.size(); ++i) {
        characterRow(cast, i, up, request, trace);
    }
    ImGui::TextUnformatted("Layout");
    static const char* const kLayouts[] = {"Overlay", "Row", "Grid"};
    static const char* const kTraced[] = {"layout-overlay", "layout-row", "layout-grid"};
    for (int k = 0; k < 3; ++k) {
        ImGui::SameLine();
        if (ImGui::Button(kLayouts[k])) {
            request.layout = k;
        }
        trace(kTraced[k]);
    }
    return request;
}

}  // namespace skel::app
