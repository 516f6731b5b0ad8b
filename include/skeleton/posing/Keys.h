// Keys: poses keyed at frames, and the motion between them (pose-to-pose
// animation, or a layer of keys over a loaded clip).
//
// A key holds a whole row of channel values (rotations and positions) at a
// frame. Over a clip the keys are a layer (Layer.h): each key's offset is
// taken against the clip's own frame at the key, the offsets are
// interpolated between keys (rotations by slerp along the shorter arc of the
// joints' local rotations, positions linearly, at t = (f - a) / (b - a)
// between keys at frames a < b), held constant before the first key and
// after the last, and applied to every frame; each key frame gets its key's
// values exactly. On a clip whose frames are all the rest pose (what
// animateFromKeys starts from), the offsets are the keyed rotations
// themselves, so the motion is the plain slerp of the keyed poses.
#pragma once

#include <string>
#include <vector>

#include "skeleton/model/Clip.h"
#include "skeleton/posing/Layer.h"

namespace skel {

struct Key {
    int frame = 0;
    std::vector<float> values;  // A row of the layout.
};

// A set of keys, at most one per frame, ordered by frame.
class KeySet {
  public:
    // Keys `values` at `frame`, replacing a key already there.
    void set(int frame, std::vector<float> values);
    // Removes the key at `frame`; false when there is none.
    bool remove(int frame);
    // Moves the key at `from` to `to` (replacing one there); false when no
    // key is at `from`.
    bool move(int from, int to);
    // The key at `frame`, or nullptr.
    const Key* at(int frame) const;
    const std::vector<Key>& keys() const { return m_keys; }
    bool empty() const { return m_keys.empty(); }
    void clear() { m_keys.clear(); }

  private:
    std::vector<Key> m_keys;
};

// Applies the keys to `clip` as a layer, as above. Every key must be a row
// of the layout at a frame of the clip, and the clip of the layout;
// otherwise returns the reason and changes nothing, else "". No keys change
// nothing.
std::string applyKeys(const ClipLayout& layout, const KeySet& keys, Clip& clip);

// A motion made from keys alone: frames 0 to the last key's, every one
// first `rest` (a row of the layout, e.g. the figure at rest), then the keys
// applied. The reason, or "" and `out` filled.
std::string animateFromKeys(const ClipLayout& layout, const std::vector<float>& rest,
                            const KeySet& keys, double frameTime, Clip& out);

}  // namespace skel
