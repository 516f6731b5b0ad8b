// The Session's motion beyond one frame: the range, the keys and the clip
// operations (Session.h), and their hooks into every change.
#include <algorithm>

#include "app/Session.h"
#include "skeleton/formats/Export.h"
#include "skeleton/model/ClipOps.h"

namespace skel::app {

void Session::setRange(int first, int last) {
    if (!m_player.hasClip()) {
        return;
    }
    const int end = m_player.frames() - 1;
    EditRange r;
    r.first = std::clamp(std::min(first, last), 0, end);
    r.last = std::clamp(std::max(first, last), 0, end);
    r.easeIn = m_edits.easeIn;
    r.easeOut = m_edits.easeOut;
    m_edits.range = r;
    tell("Edits go into frames " + std::to_string(r.first) + " to " + std::to_string(r.last) +
             " (eased over " + std::to_string(r.easeIn) + " and " + std::to_string(r.easeOut) +
             " frames).",
         false);
}

void Session::setEases(int easeIn, int easeOut) {
    m_edits.easeIn = std::max(0, easeIn);
    m_edits.easeOut = std::max(0, easeOut);
    if (m_edits.range) {
        m_edits.range->easeIn = m_edits.easeIn;
        m_edits.range->easeOut = m_edits.easeOut;
    }
}

void Session::clearRange() {
    m_edits.range.reset();
    tell("Edits go into the current frame only.", false);
}

// At the start of every change: a change over the range when there is one
// and the current frame is inside it.
void Session::beginRangeEdit() {
    const EditRange* r = m_edits.range ? &*m_edits.range : nullptr;
    const int f = editFrame();
    m_edits.rangeEdit = r && f >= r->first && f <= r->last;
    if (m_edits.rangeEdit) {
        m_edits.before = m_model.clip();
    }
}

// After every pose change of a clip: into the range, or into the frame.
void Session::storeEdit() {
    ++m_clipVersion;
    if (!m_edits.rangeEdit) {
        const int f = m_player.frame();
        if (!m_edits.keys.empty() && !m_edits.previews.count(f)) {
            const float* row = m_model.clip().frame(f);
            m_edits.previews[f].assign(row, row + m_model.clip().channelCount);
        }
        m_model.storePose(f);
        return;
    }
    const ClipLayout layout = clipLayout(m_model);
    const int f = m_player.frame();
    Clip clip = m_edits.before;
    const Pose pose = m_model.pose();
    const std::vector<float> edited = rowWithAngles(layout, clip.frame(f), pose.angles);
    if (!applyRangeEdit(layout, f, edited, *m_edits.range, clip).empty() ||
        !m_model.replaceClip(std::move(clip))) {
        m_model.storePose(f);  // Cannot happen: the range is the clip's; keep the frame's.
    }
}

// A discrete change: a pose step, or the range's clip as one clip step (made
// now; changed() may store it again, which gives the same clip).
void Session::recordChange(const Pose& before) {
    if (!m_edits.rangeEdit) {
        m_history.record(before, m_model.pose(), editFrame());
        m_edits.redo.clear();
        return;
    }
    storeEdit();
    pushRangeStep();
}

// The end of a continuous change (a drag).
void Session::endChange() {
    if (!m_edits.rangeEdit) {
        m_history.end(m_model.pose());
        m_edits.redo.clear();
        return;
    }
    pushRangeStep();
    m_edits.rangeEdit = false;
}

// A change over the range bakes the keys into the clip (docs/editing.md).
void Session::pushRangeStep() {
    if (m_edits.before.values == m_model.clip().values) {
        return;
    }
    m_edits.push(ClipStep{m_edits.before, m_edits.keys, m_edits.keyBase, m_player.frame(),
                          m_history.undoSteps()});
    m_edits.keys.clear();
    m_edits.previews.clear();
    m_history.clearRedo();
}

// The model shows the clip anew at the player's frame (after the clip changed).
void Session::showClip() {
    const Clip& c = m_model.clip();
    if (c.frameCount != m_player.frames() || c.frameTime != m_player.frameTime()) {
        const int frame = m_player.frame();
        m_player.setClip(c.frameCount, c.frameTime);
        m_player.seek(frame);
    }
    m_model.setFrame(m_player.frame());
    m_shownTime = m_player.frame() * m_player.frameTime();
    m_unsaved = true;
    ++m_version;
    ++m_clipVersion;
}

// A clip step is next when the pose history has as many steps as it had
// when the clip step was made.
bool Session::stepClip(bool undo) {
    std::deque<ClipStep>& from = undo ? m_edits.undo : m_edits.redo;
    std::deque<ClipStep>& to = undo ? m_edits.redo : m_edits.undo;
    const std::size_t poseSteps = undo ? m_history.undoSteps() : m_history.redoSteps();
    if (from.empty() || from.back().poseSteps != poseSteps) {
        return false;
    }
    if (m_player.playing()) {
        m_player.pause();
    }
    ClipStep step = std::move(from.back());
    from.pop_back();
    to.push_back(ClipStep{m_model.clip(), m_edits.keys, m_edits.keyBase, step.frame,
                          undo ? m_history.redoSteps() : m_history.undoSteps()});
    m_model.replaceClip(std::move(step.clip));
    m_edits.keys = std::move(step.keys);
    m_edits.keyBase = std::move(step.keyBase);
    m_edits.previews.clear();
    m_player.seek(step.frame);
    showClip();
    tell(std::string(undo ? "Undone" : "Redone") + " (frames, from frame " +
             std::to_string(step.frame) + ").",
         false);
    return true;
}

// Replaces the clip as one undo step (keys and their base as they are now).
bool Session::changeClip(Clip clip, const std::string& what) {
    ClipStep step{m_model.clip(), m_edits.keys, m_edits.keyBase, m_player.frame(),
                  m_history.undoSteps()};
    Diagnostic d;
    if (!m_model.replaceClip(std::move(clip), &d)) {
        tell(d.message + "; nothing changed.", true);
        return false;
    }
    m_edits.push(std::move(step));
    m_edits.keys.clear();  // Baked into the clip, whose frames they no longer fit.
    m_edits.previews.clear();
    m_history.clearRedo();
    showClip();
    tell(what, false);
    return true;
}

// A figure without motion becomes a BVH figure of kNewClipFrames rest
// frames, shaped as export shapes it, still in the pose it had.
bool Session::startMotionFromRest() {
    std::vector<std::string> names;
    for (std::size_t j = 0; j < m_model.jointCount(); ++j) {
        names.push_back(m_model.jointName(static_cast<int>(j)));
    }
    const Pose pose = m_model.pose();
    SkelData data;
    Clip clip;
    exportRecords(m_model, ExportMotion::kCurrentPose, data, clip);
    std::size_t k = 0;
    for (const ChannelList& channels : data.channels) {
        for (const Channel c : channels) {
            clip.values[k++] *= isRotation(c) ? 0.0f : 1.0f;  // At rest; positions kept.
        }
    }
    const std::vector<float> rest = clip.values;
    clip.frameCount = kNewClipFrames;
    for (int f = 1; f < kNewClipFrames; ++f) {
        clip.values.insert(clip.values.end(), rest.begin(), rest.end());
    }
    Diagnostic d;
    if (!m_model.loadSkeletonData(std::move(data), std::move(clip), m_model.sourceName(), &d)) {
        return failWith(d);
    }
    adoptSkeleton("");
    Pose moved = m_model.pose();  // The joints are in export order now: by name.
    for (std::size_t j = 0; j < names.size(); ++j) {
        const int at = m_model.findJoint(names[j]);
        if (at >= 0) {
            moved.angles[static_cast<std::size_t>(at)] = pose.angles[j];
        }
    }
    m_model.applyPose(moved);
    return true;
}

// The keys `keys` applied over the key base, as one undo step. The first key
// takes the clip as it is for the base, but for the pose change at a frame
// it keys (which the key holds).
bool Session::changeKeys(KeySet keys, const std::string& what) {
    Clip base = m_edits.keys.empty() ? m_model.clip() : m_edits.keyBase;
    if (m_edits.keys.empty()) {
        for (const auto& [frame, row] : m_edits.previews) {
            if (keys.at(frame)) {
                std::copy(row.begin(), row.end(), base.frame(frame));
            }
        }
    }
    Clip clip = base;
    const std::string why = applyKeys(clipLayout(m_model), keys, clip);
    if (!why.empty()) {
        tell(why + "; nothing changed.", true);
        return false;
    }
    ClipStep step{m_model.clip(), m_edits.keys, m_edits.keyBase, m_player.frame(),
                  m_history.undoSteps()};
    m_edits.keys = std::move(keys);
    m_edits.keyBase = std::move(base);
    m_edits.previews.clear();
    m_model.replaceClip(std::move(clip));
    m_edits.push(std::move(step));
    m_history.clearRedo();
    showClip();
    tell(what + " (" + counted(m_edits.keys.keys().size(), "key") + ").", false);
    return true;
}

bool Session::keyPose() {
    prepareEdit();
    m_edits.rangeEdit = false;
    if (!m_player.hasClip() && !startMotionFromRest()) {
        return false;
    }
    const int f = m_player.frame();
    KeySet keys = m_edits.keys;
    keys.set(f, rowWithAngles(clipLayout(m_model), m_model.clip().frame(f), m_model.pose().angles));
    return changeKeys(std::move(keys), "Keyed the pose at frame " + std::to_string(f));
}

bool Session::deleteKey(int frame) {
    KeySet keys = m_edits.keys;
    if (!keys.remove(frame)) {
        tell("No key at frame " + std::to_string(frame) + ".", true);
        return false;
    }
    return changeKeys(std::move(keys), "Deleted the key at frame " + std::to_string(frame));
}

bool Session::moveKey(int from, int to) {
    KeySet keys = m_edits.keys;
    to = std::clamp(to, 0, std::max(0, m_player.frames() - 1));
    if (from == to || !keys.move(from, to)) {
        return false;
    }
    return changeKeys(std::move(keys), "Moved the key at frame " + std::to_string(from) +
                                           " to frame " + std::to_string(to));
}

bool Session::trimToRange() {
    if (!m_edits.range) {
        tell("Mark a range on the timeline first (Shift-drag); nothing changed.", true);
        return false;
    }
    Clip clip = m_model.clip();
    const EditRange r = *m_edits.range;
    const std::string why = trimClip(clip, r.first, r.last);
    if (!why.empty()) {
        tell(why + "; nothing changed.", true);
        return false;
    }
    m_player.seek(std::max(0, m_player.frame() - r.first));
    if (!changeClip(std::move(clip), "Trimmed to frames " + std::to_string(r.first) + " to " +
                                         std::to_string(r.last) + ".")) {
        return false;
    }
    m_edits.range.reset();
    return true;
}

bool Session::reverseMotion() {
    Clip clip = m_model.clip();
    reverseClip(clip);
    return changeClip(std::move(clip), "Reversed the motion.");
}

bool Session::resampleMotion(double fps) {
    Clip clip = m_model.clip();
    const std::string why = resampleClip(clipLayout(m_model), fps, clip);
    if (!why.empty()) {
        tell("The " + why + "; nothing changed.", true);
        return false;
    }
    m_edits.range.reset();
    const std::string what = "Resampled to " + std::to_string(clip.frameCount) + " frames.";
    return changeClip(std::move(clip), what);
}

}  // namespace skel::app
