#include "skeleton/posing/Keys.h"

#include <algorithm>

namespace skel {

namespace {

bool byFrame(const Key& k, int frame) {
    return k.frame < frame;
}

}  // namespace

void KeySet::set(int frame, std::vector<float> values) {
    const auto it = std::lower_bound(m_keys.begin(), m_keys.end(), frame, byFrame);
    if (it != m_keys.end() && it->frame == frame) {
        it->values = std::move(values);
    } else {
        m_keys.insert(it, Key{frame, std::move(values)});
    }
}

bool KeySet::remove(int frame) {
    const auto it = std::lower_bound(m_keys.begin(), m_keys.end(), frame, byFrame);
    if (it == m_keys.end() || it->frame != frame) {
        return false;
    }
    m_keys.erase(it);
    return true;
}

bool KeySet::move(int from, int to) {
    const Key* key = at(from);
    if (!key) {
        return false;
    }
    std::vector<float> values = key->values;
    remove(from);
    set(to, std::move(values));
    return true;
}

const Key* KeySet::at(int frame) const {
    const auto it = std::lower_bound(m_keys.begin(), m_keys.end(), frame, byFrame);
    return it != m_keys.end() && it->frame == frame ? &*it : nullptr;
}

std::string applyKeys(const ClipLayout& layout, const KeySet& keys, Clip& clip) {
    const int n = channelCount(layout);
    if (clip.channelCount != n) {
        return "the clip has " + std::to_string(clip.channelCount) +
               " channel values a frame and the skeleton " + std::to_string(n);
    }
    for (const Key& k : keys.keys()) {
        if (k.frame < 0 || k.frame >= clip.frameCount) {
            return "a key at frame " + std::to_string(k.frame) + " is outside the clip (" +
                   std::to_string(clip.frameCount) + " frames)";
        }
        if (static_cast<int>(k.values.size()) != n) {
            return "the key at frame " + std::to_string(k.frame) + " has " +
                   std::to_string(k.values.size()) + " channel values, the skeleton " +
                   std::to_string(n);
        }
    }
    const std::vector<Key>& list = keys.keys();
    std::vector<PoseOffset> offsets;
    offsets.reserve(list.size());
    for (const Key& k : list) {
        offsets.push_back(poseOffset(layout, clip.frame(k.frame), k.values.data()));
    }
    std::size_t next = 0;  // The first key after frame f.
    for (int f = 0; f < clip.frameCount && !list.empty(); ++f) {
        while (next < list.size() && list[next].frame <= f) {
            ++next;
        }
        if (next > 0 && list[next - 1].frame == f) {
            std::copy(list[next - 1].values.begin(), list[next - 1].values.end(), clip.frame(f));
        } else if (next == 0 || next == list.size()) {
            applyOffset(layout, offsets[next == 0 ? 0 : next - 1], clip.frame(f), clip.frame(f));
        } else {
            const int a = list[next - 1].frame;
            const int b = list[next].frame;
            const double t = static_cast<double>(f - a) / (b - a);
            applyOffset(layout, blendOffsets(offsets[next - 1], offsets[next], t), clip.frame(f),
                        clip.frame(f));
        }
    }
    return "";
}

std::string animateFromKeys(const ClipLayout& layout, const std::vector<float>& rest,
                            const KeySet& keys, double frameTime, Clip& out) {
    const int n = channelCount(layout);
    if (static_cast<int>(rest.size()) != n) {
        return "the rest row has " + std::to_string(rest.size()) +
               " channel values, the skeleton " + std::to_string(n);
    }
    if (keys.empty()) {
        return "there are no keys to animate from";
    }
    if (!(frameTime > 0.0)) {
        return "the frame time must be above 0";
    }
    Clip clip;
    clip.frameTime = frameTime;
    clip.channelCount = n;
    clip.frameCount = std::max(1, keys.keys().back().frame + 1);
    for (int f = 0; f < clip.frameCount; ++f) {
        clip.values.insert(clip.values.end(), rest.begin(), rest.end());
    }
    const std::string why = applyKeys(layout, keys, clip);
    if (why.empty()) {
        out = std::move(clip);
    }
    return why;
}

}  // namespace skel
