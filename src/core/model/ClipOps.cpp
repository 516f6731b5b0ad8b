#include "skeleton/model/ClipOps.h"

#include <algorithm>
#include <cmath>
#include <glm/mat3x3.hpp>

#include "skeleton/model/SkeletalModel.h"

namespace skel {

namespace {

// How near a moment must be to a frame to be that frame, in frames.
constexpr double kOnFrame = 1e-9;

std::string number(double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') {
        s.pop_back();
    }
    return s;
}

// Row `out` at t between rows a and b, as SkeletalModel::setTime samples.
void interpolateRow(const ClipLayout& layout, const float* a, const float* b, float t, float* out) {
    for (const ChannelList& channels : layout) {
        glm::vec3 translation(0.0f), degreesA(0.0f), degreesB(0.0f);
        readChannelValues(channels, a, translation, degreesA);
        readChannelValues(channels, b, translation, degreesB);
        const glm::vec3 degrees =
            nearestRotationDegrees(channels, interpolateRotation(channels, degreesA, degreesB, t),
                                   t < 0.5f ? degreesA : degreesB);
        for (const Channel c : channels) {
            *out = isRotation(c) ? degrees[channelAxis(c)] : *a * (1.0f - t) + *b * t;  // glm::mix
            ++a, ++b, ++out;
        }
    }
}

}  // namespace

ClipLayout clipLayout(const SkeletalModel& model) {
    ClipLayout layout;
    layout.reserve(model.jointCount());
    for (std::size_t i = 0; i < model.jointCount(); ++i) {
        layout.push_back(model.joint(i).channels);
    }
    return layout;
}

int channelCount(const ClipLayout& layout) {
    int n = 0;
    for (const ChannelList& c : layout) {
        n += c.count;
    }
    return n;
}

std::string trimClip(Clip& clip, int first, int last) {
    const std::string text = "range " + std::to_string(first) + ":" + std::to_string(last);
    if (first > last) {
        return text + " is reversed: the first frame must not be after the last";
    }
    if (first < 0) {
        return text + " starts before frame 0";
    }
    if (last >= clip.frameCount) {
        return text + " is past the clip's last frame, " +
               (clip.empty() ? std::string("none: the model has no motion")
                             : std::to_string(clip.frameCount - 1));
    }
    const std::size_t row = static_cast<std::size_t>(clip.channelCount);
    clip.values.erase(clip.values.begin() + static_cast<std::ptrdiff_t>((last + 1) * row),
                      clip.values.end());
    clip.values.erase(clip.values.begin(),
                      clip.values.begin() + static_cast<std::ptrdiff_t>(first * row));
    clip.frameCount = last - first + 1;
    return "";
}

void reverseClip(Clip& clip) {
    for (int a = 0, b = clip.frameCount - 1; a < b; ++a, --b) {
        std::swap_ranges(clip.frame(a), clip.frame(a) + clip.channelCount, clip.frame(b));
    }
}

std::string resampleClip(const ClipLayout& layout, double fps, Clip& clip) {
    if (!std::isfinite(fps) || fps <= 0.0) {
        return "rate " + number(fps) + " is not above 0 frames a second";
    }
    if (channelCount(layout) != clip.channelCount) {
        return "the clip has " + std::to_string(clip.channelCount) +
               " channel values a frame and the skeleton " + std::to_string(channelCount(layout));
    }
    const double step = 1.0 / (fps * clip.frameTime);  // Old frames per new frame.
    const double frames = std::floor(clip.duration() * fps + kOnFrame) + 1.0;
    if (clip.empty()) {
        clip.frameTime = 1.0 / fps;
        return "";
    }
    if (frames > kMaxFrames) {
        return "rate " + number(fps) + " makes " + number(frames) + " frames, more than " +
               std::to_string(kMaxFrames);
    }
    Clip out;
    out.frameTime = 1.0 / fps;
    out.channelCount = clip.channelCount;
    out.frameCount = static_cast<int>(frames);
    out.values.resize(static_cast<std::size_t>(out.frameCount) *
                      static_cast<std::size_t>(out.channelCount));
    for (int k = 0; k < out.frameCount; ++k) {
        const double u = std::min(k * step, static_cast<double>(clip.frameCount - 1));
        const double nearest = std::round(u);
        if (std::abs(u - nearest) < kOnFrame) {
            const float* row = clip.frame(static_cast<int>(nearest));
            std::copy(row, row + clip.channelCount, out.frame(k));
            continue;
        }
        const int a = static_cast<int>(std::floor(u));
        interpolateRow(layout, clip.frame(a), clip.frame(a + 1), static_cast<float>(u - a),
                       out.frame(k));
    }
    clip = std::move(out);
    return "";
}

}  // namespace skel
