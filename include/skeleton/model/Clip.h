// Clip: a motion, as a BVH file's MOTION section holds it.
//
// Plain data: a SkeletalModel checks a clip against its joints when it loads
// one (every value finite, frameCount * channelCount values, at most
// kMaxFrames frames), and the BVH reader refuses a clip past kMaxClipValues.
#pragma once

#include <cstddef>
#include <vector>

namespace skel {

// Longest clip accepted, in frames, and most channel values in one.
inline constexpr int kMaxFrames = 1'000'000;
inline constexpr std::size_t kMaxClipValues = std::size_t{64} << 20;  // 256 MiB of floats

struct Clip {
    // Seconds from one frame to the next (> 0).
    double frameTime = 1.0 / 30.0;
    // Number of frames; 0 for a model without motion.
    int frameCount = 0;
    // Channel values in one frame: the sum of every joint's channel count.
    int channelCount = 0;
    // Every frame's channel values as read, frame after frame; within a
    // frame, joint after joint in file order, each joint's in its listed
    // order (Joint::firstChannel says where a joint's start).
    std::vector<float> values;

    bool empty() const { return frameCount == 0; }
    const float* frame(int f) const {
        return values.data() + static_cast<std::size_t>(f) * static_cast<std::size_t>(channelCount);
    }
    float* frame(int f) {
        return values.data() + static_cast<std::size_t>(f) * static_cast<std::size_t>(channelCount);
    }
    // Seconds from the first frame to the last.
    double duration() const { return frameCount > 1 ? (frameCount - 1) * frameTime : 0.0; }
};

}  // namespace skel
