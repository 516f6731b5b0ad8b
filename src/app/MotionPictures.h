// MotionPictures: the window's pictures of a motion - the onion skin, the
// trails and the footprints - as the View section's toggles set them, and
// the panel that sets them (PicturesPanel.cpp). Drawn by the App through
// render::composePicture, the picture `skeleton-cli render` draws, so a
// screenshot of an onion skin with no ghosts after the frame equals
// `render --strobe` of the same frames.
#pragma once

namespace skel::app {

struct MotionPictures {
    enum class Trail { kOff, kSelected, kEndSites };

    bool onionSkin = false;
    int ghostsBefore = 3;  // Ghosts before the frame,
    int ghostsAfter = 3;   // and after it,
    int ghostStep = 10;    // every this many frames,
    float fade = 0.7f;     // the farthest blended this far towards the background.
    Trail trail = Trail::kOff;
    float trailSeconds = 1.0f;  // Before and after the frame.
    bool footprints = false;
};

// The Motion section's part for them: checkboxes, sliders and the trail's
// choice, shown for a clip only. `trace` names each widget for the window
// tests (Panel::trace).
void motionPicturesSection(MotionPictures& pictures, bool hasClip,
                           void (*trace)(void* panel, const char* name), void* panel);

}  // namespace skel::app
