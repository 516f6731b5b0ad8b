// MotionPanel: the panel's parts for editing motion beyond one frame - the
// range and the keys drawn on the timeline (Shift-drag on it marks a range),
// and the "Edit over frames" section: the range and its eases, keys (K, go
// to, move to the current frame, delete) and the clip operations (trim to
// the range, reverse, resample). It only calls the Session.
#pragma once

#include <functional>

#include "app/Session.h"

namespace skel::app {

// What the panel keeps between frames for these parts.
struct MotionPanelState {
    int dragStart = -1;  // The frame a Shift-drag on the timeline began at.
    float fps = 30.0f;   // The resample rate typed.
};

// Call right after the timeline's slider: draws the range (a band, the eases
// lighter) and the keys (marks) over it and turns a Shift-drag on it into
// the range from where the drag began to where it is.
void timelineMarks(Session& session, MotionPanelState& state);

// The section itself. `trace` names the widget just built (for the tests).
void motionEditSection(Session& session, MotionPanelState& state,
                       const std::function<void(const char*)>& trace);

}  // namespace skel::app
