// The bones' axes of a whole model at once (private to the core).
//
// A load makes every bone's two axes from its offset: two square roots and
// two divisions a bone, about 8.6 ns each one at a time (a 10^6-joint model
// spent 9 ms on them). The AVX kernel makes eight at a time, picked once at
// run time like skel::mat4Product's. Every kernel gives exactly what
// boneLocalMatrix(offset) has in its first two columns, bit for bit: square
// roots and divisions round correctly in every width, and the kernels do the
// same operations in the same order (no fused multiply-add).
#pragma once

#include <cstddef>
#include <glm/vec3.hpp>

#include "skeleton/Mat4Product.h"

namespace skel::detail {

// out[i] = the axes of boneLocalMatrix(offsets[i]), for i < n.
using BoneAxesFn = void (*)(const glm::vec3* offsets, std::size_t n, BoneAxes* out);

struct BoneAxesKernel {
    const char* name;
    BoneAxesFn fn;
    bool supported;  // This CPU can run it.
};

// The kernels this build has, widest first, one bone at a time last.
const BoneAxesKernel* boneAxesKernels(int* count);

// The widest kernel this CPU runs.
void makeBoneAxes(const glm::vec3* offsets, std::size_t n, BoneAxes* out);

}  // namespace skel::detail
