// The panel's Record control, in the Motion section: a Record button (the
// 'v' key does the same), or while a recording runs, its progress ("frame
// K / N", "finishing") and a Cancel button. Dear ImGui only: what to do is
// returned, the App does it.
#pragma once

#include "app/Recorder.h"

namespace skel::app {

struct RecordRequest {
    bool start = false;   // Record was pressed.
    bool cancel = false;  // Cancel was pressed.
};

// Builds the control inside the current ImGui window.
RecordRequest recordControls(const RecordProgress& progress);

}  // namespace skel::app
