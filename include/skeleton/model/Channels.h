// Channels: the six motion channels of a joint (as BVH names them), and the
// rotation that a joint's rotation channels make.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <string_view>

namespace skel {

enum class Channel : std::uint8_t {
    kXposition,
    kYposition,
    kZposition,
    kXrotation,
    kYrotation,
    kZrotation
};

inline constexpr int kMaxChannels = 6;

// A joint's channels in the order its file lists them (each at most once).
struct ChannelList {
    std::array<Channel, kMaxChannels> list{};
    std::uint8_t count = 0;

    const Channel* begin() const { return list.data(); }
    const Channel* end() const { return list.data() + count; }
    bool operator==(const ChannelList& o) const {
        return count == o.count && std::equal(begin(), end(), o.begin());
    }
    bool operator!=(const ChannelList& o) const { return !(*this == o); }
    // True when `c` is listed.
    bool has(Channel c) const;
    // True when at least one rotation (position) channel is listed.
    bool hasRotation() const;
    bool hasPosition() const;
    // The rotation axes in listed order, e.g. "ZXY"; "" without rotations.
    std::string rotationOrder() const;
};

// The channels of every .skel joint: R = Rz * Ry * Rx, the assignment's order.
ChannelList skelChannels();

// 0, 1, 2 for the X, Y, Z channel of either kind.
inline int channelAxis(Channel c) {
    return static_cast<int>(c) % 3;
}
inline bool isRotation(Channel c) {
    return static_cast<int>(c) >= 3;
}

// "Xposition" ... "Zrotation", as BVH writes them.
const char* channelName(Channel c);
// The channel a BVH name denotes, in any letter case; false for another word.
bool channelFromName(std::string_view name, Channel& out);

// Reads a joint's channel values (`values`, in the list's order): a position
// channel's value replaces its component of `translation`, a rotation
// channel's its component of `degrees` (x, y, z). Others are left as given.
void readChannelValues(const ChannelList& channels, const float* values, glm::vec3& translation,
                       glm::vec3& degrees);

// The product of the listed rotation channels, left to right, with the angle
// of each axis taken from `degrees` (x, y, z): Zrotation Xrotation Yrotation
// gives Rz(z) * Rx(x) * Ry(y). The identity when none is listed.
glm::mat3 rotationDegrees(const ChannelList& channels, const glm::vec3& degrees);

// The channel values (x, y, z degrees, as SkeletalModel::jointAngles holds
// them) whose rotationDegrees(channels, .) is `r`, among all the equivalent
// ones the nearest to `previous` (least sum of squared differences), so that
// a rotation that moves a little never flips an angle through 360. `r` must
// be a rotation. By the joint's rotation channels:
//   three: exact up to rounding; both Euler solutions, each angle +-360k, are
//     weighed; at gimbal lock (the middle angle +-90) the outer two are split
//     evenly from `previous` along the line of equivalent ones.
//   two (R = Ra(a) * Rb(b)): the product of the two nearest `r` in the
//     Frobenius norm (the least residual rotation), found from the three-axis
//     solution by alternating the exact one-axis fits.
//   one: the angle about that axis nearest `r` in the same norm (closed
//     form); `previous` when every angle is as near (a half turn about a
//     perpendicular axis).
//   none: zeros.
// Axes without a channel get 0.
glm::vec3 nearestRotationDegrees(const ChannelList& channels, const glm::mat3& r,
                                 const glm::vec3& previous);

// The rotation at `t` (0..1) between the channel values `degreesA` and
// `degreesB`, as the viewer samples between two frames: the quaternion slerp
// of their rotationDegrees along the shorter arc.
glm::mat3 interpolateRotation(const ChannelList& channels, const glm::vec3& degreesA,
                              const glm::vec3& degreesB, float t);

// `degrees` wrapped into (-180, 180], the range every angle the program
// writes is in: 180 stays, -180 becomes 180, 1000 becomes -80; never -0.
float wrapDegrees(float degrees);

}  // namespace skel
