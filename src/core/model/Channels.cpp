#include "skeleton/model/Channels.h"

#include <cctype>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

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

namespace {

// Row-major access to a column-major matrix: m(row, col).
using DMat = glm::dmat3;
double at(const DMat& m, int row, int col) {
    return m[col][row];
}

DMat axisRotationD(int axis, double degrees) {
    const double rad = degrees * (glm::pi<double>() / 180.0);
    const double c = std::cos(rad);
    const double s = std::sin(rad);
    switch (axis) {
        case 0:
            return DMat(1, 0, 0, 0, c, s, 0, -s, c);
        case 1:
            return DMat(c, 0, -s, 0, 1, 0, s, 0, c);
        default:
            return DMat(c, s, 0, -s, c, 0, 0, 0, 1);
    }
}

double degreesOf(double radians) {
    return radians * (180.0 / glm::pi<double>());
}

// `angle` plus the multiple of 360 that brings it nearest `previous`.
double nearestTurn(double angle, double previous) {
    return angle + 360.0 * std::round((previous - angle) / 360.0);
}

// An angle's difference wrapped into [-180, 180].
double wrapped(double d) {
    return d - 360.0 * std::round(d / 360.0);
}

// The angle about `axis` whose rotation is nearest `m` in the Frobenius norm:
// it maximises trace(R_axis^T m). `fallback` when every angle is as near.
double fitAxis(int axis, const DMat& m, double fallback) {
    const int k1 = (axis + 1) % 3;
    const int k2 = (axis + 2) % 3;
    const double s = at(m, k2, k1) - at(m, k1, k2);
    const double c = at(m, k1, k1) + at(m, k2, k2);
    if (std::abs(s) < 1e-12 && std::abs(c) < 1e-12) {
        return fallback;
    }
    return degreesOf(std::atan2(s, c));
}

struct Angles3 {
    double a, b, c;  // About axes i, j, k: R = Ri(a) * Rj(b) * Rk(c).
};

// Decomposes m = Ri(a) Rj(b) Rk(c) (i, j, k distinct): both solutions, and
// whether the middle angle is at +-90 (then `locked` is set and only the
// first is filled; a and c are then one line of solutions, c + s*a fixed,
// s = lockSign).
struct Decomposition {
    Angles3 first{}, second{};
    bool locked = false;
    double lockSum = 0.0;  // c + s*a, degrees.
    double lockSign = 1.0;
};

Decomposition decompose(const DMat& m, int i, int j, int k) {
    const double sigma = (j == (i + 1) % 3) ? 1.0 : -1.0;  // Even permutation: +1.
    Decomposition d;
    // cos b from the row's other two elements (cos b cos c, cos b sin c): near
    // the lock it keeps digits that 1 - sin^2 b loses.
    const double sb = std::clamp(sigma * at(m, i, k), -1.0, 1.0);
    const double cb = std::hypot(at(m, i, i), at(m, i, j));
    const double b = degreesOf(std::atan2(sb, cb));
    if (cb < 1e-6) {
        // m = Rj(b) Rk(c + s*a) with b = +-90: Ri(t) Rj(b) = Rj(b) Rk(s t).
        d.locked = true;
        const double bLock = sb > 0 ? 90.0 : -90.0;
        d.lockSign = at(axisRotationD(j, bLock), i, k) > 0 ? 1.0 : -1.0;
        const DMat rest = glm::transpose(axisRotationD(j, bLock)) * m;
        d.lockSum = fitAxis(k, rest, 0.0);
        d.first = {0.0, bLock, d.lockSum};
        return d;
    }
    const double a = degreesOf(std::atan2(-sigma * at(m, j, k), at(m, k, k)));
    const double c = degreesOf(std::atan2(-sigma * at(m, i, j), at(m, i, i)));
    d.first = {a, b, c};
    d.second = {a + 180.0, 180.0 - b, c + 180.0};
    return d;
}

double distance2(const Angles3& x, const Angles3& p) {
    return (x.a - p.a) * (x.a - p.a) + (x.b - p.b) * (x.b - p.b) + (x.c - p.c) * (x.c - p.c);
}

Angles3 nearestTurns(const Angles3& x, const Angles3& p) {
    return {nearestTurn(x.a, p.a), nearestTurn(x.b, p.b), nearestTurn(x.c, p.c)};
}

Angles3 nearestThree(const DMat& m, int i, int j, int k, const Angles3& p) {
    const Decomposition d = decompose(m, i, j, k);
    if (d.locked) {
        // Least (a - pa)^2 + (c - pc)^2 with c + s*a = lockSum (mod 360).
        const double s = d.lockSign;
        const double e = wrapped(d.lockSum - (p.c + s * p.a));
        return {p.a + s * e / 2, nearestTurn(d.first.b, p.b), p.c + e / 2};
    }
    const Angles3 x = nearestTurns(d.first, p);
    const Angles3 y = nearestTurns(d.second, p);
    return distance2(x, p) <= distance2(y, p) ? x : y;
}

// trace(Ri(a) Rj(b))^T m): larger is nearer.
double closeness(const DMat& m, int i, int j, double a, double b) {
    const DMat t = glm::transpose(axisRotationD(i, a) * axisRotationD(j, b)) * m;
    return t[0][0] + t[1][1] + t[2][2];
}

}  // namespace

glm::vec3 nearestRotationDegrees(const ChannelList& channels, const glm::mat3& r,
                                 const glm::vec3& previous) {
    int axes[3];
    int n = 0;
    for (const Channel ch : channels) {
        if (isRotation(ch) && n < 3) {
            axes[n++] = channelAxis(ch);
        }
    }
    const DMat m(r);
    const glm::dvec3 prev(previous);
    glm::dvec3 out(0.0);
    if (n == 1) {
        out[axes[0]] = nearestTurn(fitAxis(axes[0], m, prev[axes[0]]), prev[axes[0]]);
    } else if (n == 2) {
        const int i = axes[0];
        const int j = axes[1];
        const int k = 3 - i - j;
        const Decomposition d = decompose(m, i, j, k);
        double bestA = d.first.a;
        double bestB = d.first.b;
        double best = -1e300;
        for (const Angles3& start : {d.first, d.second}) {
            double a = start.a;
            double b = start.b;
            for (int round = 0; round < 16; ++round) {
                b = fitAxis(j, glm::transpose(axisRotationD(i, a)) * m, b);
                a = fitAxis(i, m * glm::transpose(axisRotationD(j, b)), a);
            }
            const double near = closeness(m, i, j, a, b);
            if (near > best) {
                best = near;
                bestA = a;
                bestB = b;
            }
            if (d.locked) {
                break;
            }
        }
        out[i] = nearestTurn(bestA, prev[i]);
        out[j] = nearestTurn(bestB, prev[j]);
    } else if (n == 3) {
        const int i = axes[0];
        const int j = axes[1];
        const int k = axes[2];
        const Angles3 x = nearestThree(m, i, j, k, {prev[i], prev[j], prev[k]});
        out[i] = x.a;
        out[j] = x.b;
        out[k] = x.c;
    }
    return glm::vec3(out);
}

glm::mat3 interpolateRotation(const ChannelList& channels, const glm::vec3& degreesA,
                              const glm::vec3& degreesB, float t) {
    const glm::quat a = glm::quat_cast(rotationDegrees(channels, degreesA));
    const glm::quat b = glm::quat_cast(rotationDegrees(channels, degreesB));
    return glm::mat3_cast(glm::slerp(a, b, t));  // The shorter arc.
}

float wrapDegrees(float degrees) {
    float r = std::fmod(degrees, 360.0f);  // (-360, 360), exact
    if (r > 180.0f) {
        r -= 360.0f;
    } else if (r <= -180.0f) {
        r += 360.0f;
    }
    return r == 0.0f ? 0.0f : r;  // No -0.
}

}  // namespace skel
