#include "formats/GltfSampler.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace skel::gltf {

namespace {

// Key k's value (for CUBICSPLINE the middle of its three groups).
const double* keyValue(const Track& track, std::size_t k) {
    const std::size_t w = static_cast<std::size_t>(track.width);
    return track.interpolation == Interpolation::kCubicSpline ? &track.values[(3 * k + 1) * w]
                                                              : &track.values[k * w];
}

void normalise(double* q) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (n > 0.0) {
        for (int i = 0; i < 4; ++i) {
            q[i] /= n;
        }
    }
}

// The specification's slerp: the shorter arc, linear (then normalised) when
// the two are nearly parallel.
void slerp(const double* a, const double* b, double s, double* out) {
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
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
    const double dt = track.times[k + 1] - track.times[k];
    const double* v0 = &track.values[(3 * k + 1) * w];
    const double* b0 = &track.values[(3 * k + 2) * w];  // Key k's out-tangent.
    const double* a1 = &track.values[(3 * k + 3) * w];  // Key k + 1's in-tangent.
    const double* v1 = &track.values[(3 * k + 4) * w];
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

}  // namespace

void normaliseKeys(Track& track) {
    if (!track.rotation || track.interpolation == Interpolation::kCubicSpline) {
        return;
    }
    for (std::size_t i = 0; i + 4 <= track.values.size(); i += 4) {
        normalise(&track.values[i]);
    }
}

void sampleTrack(const Track& track, double t, double* out) {
    const std::size_t n = track.times.size();
    const int w = track.width;
    const double* value = nullptr;
    if (n == 1 || !(t > track.times.front())) {
        value = keyValue(track, 0);
    } else if (t >= track.times.back()) {
        value = keyValue(track, n - 1);
    } else {
        // The interval [times[k], times[k + 1]) holding t.
        const std::size_t k = static_cast<std::size_t>(
            std::upper_bound(track.times.begin(), track.times.end(), t) - track.times.begin() - 1);
        const double s = (t - track.times[k]) / (track.times[k + 1] - track.times[k]);
        if (track.interpolation == Interpolation::kStep) {
            value = keyValue(track, k);
        } else if (track.interpolation == Interpolation::kCubicSpline) {
            cubic(track, k, s, out);
        } else if (track.rotation) {
            slerp(keyValue(track, k), keyValue(track, k + 1), s, out);
            return;
        } else {
            const double* a = keyValue(track, k);
            const double* b = keyValue(track, k + 1);
            for (int i = 0; i < w; ++i) {
                out[i] = a[i] + s * (b[i] - a[i]);
            }
        }
    }
    if (value) {
        std::copy(value, value + w, out);
    }
    if (track.rotation) {
        normalise(out);
    }
}

}  // namespace skel::gltf
