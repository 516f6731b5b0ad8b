// LabelLayout: where the view's labels go so that none covers another (the
// renderer's rule, render/Labels.h, which both front ends draw labels by),
// and a number shown without a minus sign on zero. Pure math, no ImGui.
#pragma once

#include "render/Labels.h"

namespace skel::app {

using render::LabelBox;
using render::PlacedLabel;
using render::placeLabels;

// `value` as a display with `step` resolution shows it: 0 (never -0) when
// it rounds to zero.
inline float shownValue(float value, float step) {
    return value < 0.5f * step && value > -0.5f * step ? 0.0f : value;
}

}  // namespace skel::app
