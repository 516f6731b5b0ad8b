// GltfSampler: one glTF 2.0 animation sampler, evaluated as the
// specification's appendix says, with no tinygltf in it.
//
// A Track holds a sampler's key times (strictly increasing, finite) and its
// output values as the file's floats, `width` numbers a key (3 for
// translation and scale, 4 for a rotation quaternion x, y, z, w); for
// CUBICSPLINE three such groups a key, in-tangent, value, out-tangent.
// sampleTrack evaluates it at any time, in double precision:
//   - before the first key and after the last, the first and last value
//     (clamped);
//   - STEP: the value of the last key at or before t;
//   - LINEAR: linear interpolation; for rotations the spherical one (slerp
//     along the shorter arc, as the specification's reference does);
//   - CUBICSPLINE: the cubic Hermite spline through the two keys' values,
//     with the first key's out-tangent and the second's in-tangent scaled by
//     the interval's length;
//   - a rotation comes out normalised (CUBICSPLINE and LINEAR near-parallel
//     quaternions need it; for unit keys STEP and slerp keep unit length).
// The caller validates the track (readGltf does, naming the sampler).
#pragma once

#include <cstddef>
#include <vector>

namespace skel::gltf {

enum class Interpolation { kLinear, kStep, kCubicSpline };

struct Track {
    Interpolation interpolation = Interpolation::kLinear;
    int width = 3;              // Numbers in one value: 3, or 4 for a rotation.
    bool rotation = false;      // A unit quaternion (x, y, z, w): slerp, normalised.
    std::vector<float> times;   // At least one key, strictly increasing.
    std::vector<float> values;  // times.size() * width, or 3 times that for CUBICSPLINE.
};

// Where the last sampling of a track found its time: the last key at or
// before it. Sampling at increasing times with one cursor a track then
// searches nothing (the keys are walked once in all); a time before the
// cursor's key is found by binary search, so any order stays correct.
struct Cursor {
    std::size_t key = 0;
};

// Writes the track's value at time t into out[0 .. width). A time within
// `snap` seconds of a key (before or after it) is that key, exactly: its
// value, for STEP too; a frame grid that float key times miss by their
// rounding then lands on the keys. `cursor` may be null.
void sampleTrack(const Track& track, double t, double* out, double snap = 0.0,
                 Cursor* cursor = nullptr);

// Scales a LINEAR or STEP rotation track's keys to unit length (zero ones
// are left), so that slerp turns at a steady rate between them: files often
// round their quaternions to three or four digits, a length off 1 by 1e-4
// that would bend slerp's path by as much. The reader calls it on every
// such track; CUBICSPLINE keys and tangents are left as the file has them.
void normaliseKeys(Track& track);

}  // namespace skel::gltf
