// MotionEdits: what the window adds to a clip beyond one frame's pose - the
// timeline's range and ease lengths, the keys, and the undo steps of changes
// that touch more than one frame - with no window and no GL in it. The
// Session owns one and applies it (SessionMotion.cpp); the maths is the
// core's (posing/Layer.h, posing/Keys.h, model/ClipOps.h, docs/editing.md).
#pragma once

#include <cstddef>
#include <deque>
#include <map>
#include <optional>

#include "skeleton/model/Clip.h"
#include "skeleton/posing/Keys.h"
#include "skeleton/posing/Layer.h"

namespace skel::app {

// The length of the clip a figure without motion gets when its first pose is
// keyed: two seconds at 30 fps.
inline constexpr int kNewClipFrames = 61;

// A change of the whole clip, undone by putting back what it was. `poseSteps`
// is the count of the pose history's steps (of the same direction) when the
// step was made: a clip step is the next to undo (redo) when that count is
// the pose history's again, which keeps the two histories in one order.
struct ClipStep {
    Clip clip;
    KeySet keys;
    Clip keyBase;
    int frame = 0;
    std::size_t poseSteps = 0;
};

struct MotionEdits {
    // The timeline's range; none: every edit changes the current frame only.
    std::optional<EditRange> range;
    // Ease lengths the panel offers for a range (frames).
    int easeIn = 10;
    int easeOut = 10;

    // The keys, and the clip they are applied over (the layer's base). While
    // there are keys, the clip is the keys over keyBase: a pose change at a
    // frame shows until the next key change, which keys it when it is at the
    // key's frame and otherwise replaces it (K keys it). A change over a
    // range, or a clip operation, bakes the keys into the clip.
    KeySet keys;
    Clip keyBase;
    // The rows of frames changed since the last key change, as they were.
    std::map<int, std::vector<float>> previews;

    // During a change over a range: the clip before it.
    bool rangeEdit = false;
    Clip before;

    static constexpr std::size_t kMaxSteps = 64;
    std::deque<ClipStep> undo, redo;

    void clear() { *this = MotionEdits{}; }
    // A step made now: pushed on `undo` (the oldest dropped past kMaxSteps).
    void push(ClipStep step) {
        undo.push_back(std::move(step));
        if (undo.size() > kMaxSteps) {
            undo.pop_front();
        }
        redo.clear();
    }
};

}  // namespace skel::app
