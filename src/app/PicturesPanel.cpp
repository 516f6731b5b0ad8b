#include <imgui.h>

#include "app/MotionPictures.h"

namespace skel::app {

void motionPicturesSection(MotionPictures& p, bool hasClip,
                           void (*trace)(void* panel, const char* name), void* panel) {
    if (!hasClip) {
        return;
    }
    ImGui::Checkbox("Onion skin", &p.onionSkin);
    trace(panel, "onion-skin");
    if (p.onionSkin) {
        ImGui::SliderInt("before", &p.ghostsBefore, 0, 10);
        trace(panel, "onion-before");
        ImGui::SliderInt("after", &p.ghostsAfter, 0, 10);
        trace(panel, "onion-after");
        ImGui::SliderInt("every", &p.ghostStep, 1, 120, "%d frames");
        trace(panel, "onion-step");
        ImGui::SliderFloat("fade", &p.fade, 0.0f, 1.0f, "%.2f");
        trace(panel, "onion-fade");
    }
    int trail = static_cast<int>(p.trail);
    ImGui::TextUnformatted("Trail:");
    ImGui::SameLine();
    ImGui::RadioButton("off", &trail, 0);
    ImGui::SameLine();
    ImGui::RadioButton("selected", &trail, 1);
    trace(panel, "trail-selected");
    ImGui::SameLine();
    ImGui::RadioButton("End Sites", &trail, 2);
    trace(panel, "trail-end-sites");
    p.trail = static_cast<MotionPictures::Trail>(trail);
    if (p.trail != MotionPictures::Trail::kOff) {
        ImGui::SliderFloat("window", &p.trailSeconds, 0.1f, 10.0f, "%.1f s");
        trace(panel, "trail-seconds");
    }
    ImGui::Checkbox("Footprints", &p.footprints);
    trace(panel, "footprints");
}

}  // namespace skel::app
