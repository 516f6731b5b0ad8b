// LabelLayout: where the view's joint labels go so that none covers another,
// and a number shown without a minus sign on zero. Pure math, no ImGui.
#pragma once

#include <glm/vec2.hpp>
#include <vector>

namespace skel::app {

struct LabelBox {
    glm::vec2 anchor{0.0f};  // The joint on screen (pixels, y down).
    glm::vec2 size{0.0f};    // The text's extent.
};

// The top-left corner of each label, or none (hidden) when crowded. Labels
// are placed in order: each takes the first of four spots beside its anchor
// (right above, right below, left above, left below, `gap` pixels off) that
// overlaps no label placed before; with none free it is hidden. So the
// shown labels never overlap, and a label with room beside it is shown.
struct PlacedLabel {
    bool shown = false;
    glm::vec2 corner{0.0f};
};
std::vector<PlacedLabel> placeLabels(const std::vector<LabelBox>& labels, float gap = 4.0f);

// `value` as a display with `step` resolution shows it: 0 (never -0) when
// it rounds to zero.
inline float shownValue(float value, float step) {
    return value < 0.5f * step && value > -0.5f * step ? 0.0f : value;
}

}  // namespace skel::app
