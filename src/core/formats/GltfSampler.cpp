#include "formats/GltfSampler.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace skel::gltf {

namespace {

// Key k's value (for CUBICSPLINE the middle of its three groups).
const float* keyValue(const Track& track, std::size_t k) {
    const std::size_t w = static_cast<std::size_t>(track.width);
    return track.interpolation == Interpolation::kCubicSpline ? &track.values[(3 * k + 1) * w]
                                                              : &track.values[k * w];
}

template <typename T>
void normalise(T* q) {
    const double n = std::sqrt(static_cast<double>(q[0]) * q[0] + static_cast<double>(q[1]) * q[1] +
                               static_cast<double>(q[2]) * q[2] + static_cast<double>(q[3]) * q[3]);
    if (n > 0.0) {
        for (int i = 0; i < 4; ++i) {
            q[i] = static_cast<T>(q[i] / n);
        }
    }
}

// The specification's slerp: the shorter arc, linear (then normalised) when
// the two are nearly parallel.
void slerp(const float* a, const float* b, double s, double* out) {
    double d = 0.0;
    for (int i = 0; i < 4; ++i) {
        d += static_cast<double>(a[i]) * b[i];
    }
    const double sign = d < 0.0 ? -1.0 : 1.0;
    d *= sign;
    double wa = 1.0 - s;
    double wb = s;
    if (d < 1.0 - 1e-9) {
        const double theta = std::acos(std::min(d, 1.0));
        const double sinTheta = std::sin(theta);
        wa = std::sin((1.0 - s) * theta) / sinTheta;
        wb = std::sin(s * theta) / sinTheta;
    }
    for (int i = 0; i < 4; ++i) {
        out[i] = wa * a[i] + sign * wb * b[i];
    }
    normalise(out);
}

// The Hermite spline between keys k and k + 1 at s in [0, 1].
void cubic(const Track& track, std::size_t k, double s, double* out) {
    const std::size_t w = static_cast<std::size_t>(track.width);
    const double dt = static_cast<double>(track.times[k + 1]) - track.times[k];
    const float* v0 = &track.values[(3 * k + 1) * w];
    const float* b0 = &track.values[(3 * k + 2) * w];  // Key k's out-tangent.
    const float* a1 = &track.values[(3 * k + 3) * w];  // Key k + 1's in-tangent.
    const float* v1 = &track.values[(3 * k + 4) * w];
    const double s2 = s * s;
    const double s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1;
    const double h10 = s3 - 2 * s2 + s;
    const double h01 = -2 * s3 + 3 * s2;
    const double h11 = s3 - s2;
    for (std::size_t i = 0; i < w; ++i) {
        out[i] = h00 * v0[i] + h10 * dt * b0[i] + h01 * v1[i] + h11 * dt * a1[i];
    }
}

// The last key at or before t (0 when t is before the first).
std::size_t keyAtOrBefore(const std::vector<float>& times, double t, Cursor* cursor) {
    std::size_t k = 0;
    if (cursor && cursor->key < times.size() && times[cursor->key] <= t) {
        k = cursor->key;
        while (k + 1 < times.size() && times[k + 1] <= t) {
            ++k;
        }
    } else {
        const auto after = std::upper_bound(times.begin(), times.end(), t);
        k = after == times.begin() ? 0 : static_cast<std::size_t>(after - times.begin()) - 1;
    }
    if (cursor) {
        cursor->key = k;
    }
    return k;
}

}  // namespace

void normaliseKeys(Track& track) {
    if (!track.rotation || track.interpolation == Interpolation::kCubicSpline) {
        return;
    }
    for (std::size_t i = 0; i + 4 <= track.values.size(); i += 4) {
        normalise(&track.values[i]);
    }
}

void sampleTrack(const Track& track, double t, double* out, double snap, Cursor* cursor) {
    const std::vector<float>& times = track.times;
    const std::size_t n = times.size();
    const std::size_t k = keyAtOrBefore(times, t, cursor);
    std::size_t key = k;  // The key whose value t takes, unless it lies between two.
    if (n == 1 || !(t > times.front() + snap)) {
        key = 0;
    } else if (t >= times.back() - snap) {
        key = n - 1;
    } else if (times[k + 1] - t <= snap) {
        key = k + 1;
    } else if (t - times[k] > snap && track.interpolation != Interpolation::kStep) {
        const double s = (t - times[k]) / (static_cast<double>(times[k + 1]) - times[k]);
        if (track.interpolation == Interpolation::kCubicSpline) {
            cubic(track, k, s, out);
            if (track.rotation) {
                normalise(out);
            }
        } else if (track.rotation) {
            slerp(keyValue(track, k), keyValue(track, k + 1), s, out);
        } else {
            const float* a = keyValue(track, k);
            const float* b = keyValue(track, k + 1);
            for (int i = 0; i < track.width; ++i) {
                out[i] = a[i] + s * (static_cast<double>(b[i]) - a[i]);
            }
        }
        return;
    }
    const float* value = keyValue(track, key);
    std::copy(value, value + track.width, out);
    if (track.rotation) {
        normalise(out);
    }
}

}  // namespace skel::gltf
