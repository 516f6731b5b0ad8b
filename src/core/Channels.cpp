#include "skeleton/Channels.h"

#include <cctype>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace skel {

namespace {

const char* const kNames[kMaxChannels] = {"Xposition", "Yposition", "Zposition",
                                          "Xrotation", "Yrotation", "Zrotation"};

// The rotation by `radians` about axis 0, 1 or 2 (x, y, z), column-major.
glm::mat3 axisRotation(int axis, float radians) {
    const float c = std::cos(radians);
    const float s = std::sin(radians);
    switch (axis) {
        case 0:
            return glm::mat3(1, 0, 0, 0, c, s, 0, -s, c);
        case 1:
            return glm::mat3(c, 0, -s, 0, 1, 0, s, 0, c);
        default:
            return glm::mat3(c, s, 0, -s, c, 0, 0, 0, 1);
    }
}

}  // namespace

bool ChannelList::has(Channel c) const {
    return std::find(begin(), end(), c) != end();
}

bool ChannelList::hasRotation() const {
    return std::any_of(begin(), end(), isRotation);
}

bool ChannelList::hasPosition() const {
    return !std::all_of(begin(), end(), isRotation);
}

std::string ChannelList::rotationOrder() const {
    std::string order;
    for (const Channel c : *this) {
        if (isRotation(c)) {
            order += static_cast<char>('X' + channelAxis(c));
        }
    }
    return order;
}

ChannelList skelChannels() {
    ChannelList c;
    c.list = {Channel::kZrotation, Channel::kYrotation, Channel::kXrotation};
    c.count = 3;
    return c;
}

const char* channelName(Channel c) {
    return kNames[static_cast<int>(c)];
}

bool channelFromName(std::string_view name, Channel& out) {
    for (int i = 0; i < kMaxChannels; ++i) {
        const std::string_view known = kNames[i];
        const bool same = name.size() == known.size() &&
                          std::equal(name.begin(), name.end(), known.begin(), [](char a, char b) {
                              return std::tolower(static_cast<unsigned char>(a)) ==
                                     std::tolower(static_cast<unsigned char>(b));
                          });
        if (same) {
            out = static_cast<Channel>(i);
            return true;
        }
    }
    return false;
}

void readChannelValues(const ChannelList& channels, const float* values, glm::vec3& translation,
                       glm::vec3& degrees) {
    for (const Channel c : channels) {
        (isRotation(c) ? degrees : translation)[channelAxis(c)] = *values++;
    }
}

// Multiplying by the elementary matrices one at a time rounds exactly as the
// closed form of Rz * Ry * Rx does (eulerXYZDegrees): every other term of
// each sum is a product with an exact 0 or 1.
glm::mat3 rotationDegrees(const ChannelList& channels, const glm::vec3& degrees) {
    const glm::vec3 radians = degrees * (glm::pi<float>() / 180.0f);
    glm::mat3 r(1.0f);
    for (const Channel c : channels) {
        if (isRotation(c)) {
            r = r * axisRotation(channelAxis(c), radians[channelAxis(c)]);
        }
    }
    return r;
}

}  // namespace skel
