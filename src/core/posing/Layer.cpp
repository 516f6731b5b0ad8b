#include "skeleton/posing/Layer.h"

#include <algorithm>
#include <glm/mat3x3.hpp>

namespace skel {

namespace {

// A joint's rotation in one row: its rotation channels' values (x, y, z)
// and their product, in double.
glm::vec3 rowDegrees(const ChannelList& channels, const float* values) {
    glm::vec3 translation(0.0f);
    glm::vec3 degrees(0.0f);
    readChannelValues(channels, values, translation, degrees);
    return degrees;
}

glm::dquat rowRotation(const ChannelList& channels, const float* values) {
    return glm::normalize(
        glm::dquat(glm::dmat3(rotationDegrees(channels, rowDegrees(channels, values)))));
}

// q or -q, whichever has w >= 0: the same rotation, on the shorter arc from
// the identity.
glm::dquat shorter(const glm::dquat& q) {
    return q.w < 0.0 ? -q : q;
}

}  // namespace

std::string checkEditRange(const EditRange& range, int frameCount) {
    const std::string text =
        "range " + std::to_string(range.first) + ":" + std::to_string(range.last);
    if (range.first > range.last) {
        return text + " is reversed: the first frame must not be after the last";
    }
    if (range.first < 0) {
        return text + " starts before frame 0";
    }
    if (frameCount <= 0) {
        return text + " is past the clip's end: the model has no motion";
    }
    if (range.last >= frameCount) {
        return text + " is past the clip's last frame, " + std::to_string(frameCount - 1);
    }
    if (range.easeIn < 0 || range.easeOut < 0) {
        return "ease lengths " + std::to_string(range.easeIn) + " and " +
               std::to_string(range.easeOut) + ": an ease cannot be negative";
    }
    return "";
}

double smoothstep(double u) {
    const double x = std::clamp(u, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

double editWeight(const EditRange& range, int frame) {
    if (frame >= range.first && frame <= range.last) {
        return 1.0;
    }
    if (frame < range.first && frame >= range.first - range.easeIn) {
        const double start = static_cast<double>(range.first) - range.easeIn - 1;
        return smoothstep((frame - start) / (range.easeIn + 1.0));
    }
    if (frame > range.last && frame <= range.last + range.easeOut) {
        const double end = static_cast<double>(range.last) + range.easeOut + 1;
        return smoothstep((end - frame) / (range.easeOut + 1.0));
    }
    return 0.0;
}

PoseOffset poseOffset(const ClipLayout& layout, const float* base, const float* edited) {
    PoseOffset offset;
    offset.rotation.reserve(layout.size());
    int at = 0;
    for (const ChannelList& channels : layout) {
        const glm::dquat b = rowRotation(channels, base + at);
        const glm::dquat e = rowRotation(channels, edited + at);
        offset.rotation.push_back(shorter(glm::normalize(glm::inverse(b) * e)));
        for (const Channel c : channels) {
            offset.position.push_back(isRotation(c) ? 0.0
                                                    : static_cast<double>(edited[at]) - base[at]);
            ++at;
        }
    }
    return offset;
}

PoseOffset scaledOffset(const PoseOffset& offset, double w) {
    PoseOffset out;
    out.rotation.reserve(offset.rotation.size());
    for (const glm::dquat& d : offset.rotation) {
        out.rotation.push_back(glm::slerp(glm::dquat(1.0, 0.0, 0.0, 0.0), shorter(d), w));
    }
    out.position.reserve(offset.position.size());
    for (const double p : offset.position) {
        out.position.push_back(w * p);
    }
    return out;
}

PoseOffset blendOffsets(const PoseOffset& a, const PoseOffset& b, double t) {
    PoseOffset out;
    out.rotation.reserve(a.rotation.size());
    for (std::size_t j = 0; j < a.rotation.size(); ++j) {
        // glm::slerp takes the shorter arc between the two.
        out.rotation.push_back(glm::normalize(glm::slerp(a.rotation[j], b.rotation[j], t)));
    }
    out.position.reserve(a.position.size());
    for (std::size_t k = 0; k < a.position.size(); ++k) {
        out.position.push_back(a.position[k] + t * (b.position[k] - a.position[k]));
    }
    return out;
}

void applyOffset(const ClipLayout& layout, const PoseOffset& offset, const float* base,
                 float* out) {
    int at = 0;
    for (std::size_t j = 0; j < layout.size(); ++j) {
        const ChannelList& channels = layout[j];
        const glm::vec3 previous = rowDegrees(channels, base + at);
        const glm::dquat r = rowRotation(channels, base + at) * offset.rotation[j];
        const glm::vec3 degrees = nearestRotationDegrees(
            channels, glm::mat3(glm::mat3_cast(glm::normalize(r))), previous);
        for (const Channel c : channels) {
            out[at] = isRotation(c) ? degrees[channelAxis(c)]
                                    : static_cast<float>(base[at] + offset.position[at]);
            ++at;
        }
    }
}

std::vector<float> rowWithAngles(const ClipLayout& layout, const float* row,
                                 const std::vector<glm::vec3>& angles) {
    std::vector<float> out;
    for (std::size_t j = 0; j < layout.size(); ++j) {
        for (const Channel c : layout[j]) {
            out.push_back(isRotation(c) ? angles[j][channelAxis(c)] : *row);
            ++row;
        }
    }
    return out;
}

std::string applyRangeEdit(const ClipLayout& layout, int frame, const std::vector<float>& edited,
                           const EditRange& range, Clip& clip) {
    const int n = channelCount(layout);
    if (clip.channelCount != n || static_cast<int>(edited.size()) != n) {
        return "the edit has " + std::to_string(edited.size()) + " channel values and the clip " +
               std::to_string(clip.channelCount) + ", the skeleton " + std::to_string(n);
    }
    const std::string why = checkEditRange(range, clip.frameCount);
    if (!why.empty()) {
        return why;
    }
    if (frame < range.first || frame > range.last) {
        return "frame " + std::to_string(frame) + " is outside the range " +
               std::to_string(range.first) + ":" + std::to_string(range.last);
    }
    const PoseOffset offset = poseOffset(layout, clip.frame(frame), edited.data());
    const int from = std::max(0, range.first - range.easeIn);
    const int to = std::min(clip.frameCount - 1, range.last + range.easeOut);
    for (int f = from; f <= to; ++f) {
        const double w = editWeight(range, f);
        if (f == frame) {
            std::copy(edited.begin(), edited.end(), clip.frame(f));
        } else if (w > 0.0) {
            applyOffset(layout, w == 1.0 ? offset : scaledOffset(offset, w), clip.frame(f),
                        clip.frame(f));
        }
    }
    return "";
}

}  // namespace skel
