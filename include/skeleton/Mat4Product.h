// Mat4Product: the two matrix products that every joint and bone of
// computeTransforms costs, on 256-bit vectors where the CPU has them.
//
//   mat4Product(a, b, out):                 out = a * b
//   boneProduct(a, axes, offset, out):      out = a * boneLocalMatrix(offset),
//       with the bone matrix's first two columns given as `axes` (made once
//       at load, eight bones at a time, exactly as boneLocalMatrix makes
//       them: src/core/BoneAxes.h); its other two are (offset, 0) and
//       (offset / 2, 1), built in registers.
//   leafProduct(a, b, axes, joint, bone):   both, for a joint with no
//       children (b is its transform, b[3] its offset), in one call.
//
// glm's operator* is 128-bit SSE code; built for AVX2 or AVX-512 instead, g++ 12
// made it slower, not faster (README, Performance). So the wide kernel is
// written by hand, compiled for AVX with a target attribute, and picked once
// at run time: the first call asks the CPU and replaces the pointers. The
// transform walk inlines the same kernels instead (src/core/Mat4ProductAvx.h).
// A 512-bit kernel (the whole matrix in one register) measured slower inside
// the recursion: called through these pointers, the 16-byte loads that follow
// its 64-byte stores waited for them; inlined into the walk with the parent
// kept in registers, it was still slower than the 256-bit one, on trees and
// most of all on chains.
//
// Every kernel gives exactly glm's result, bit for bit: column j of a * b is
// ((a0 b[j].x + a1 b[j].y) + a2 b[j].z) + a3 b[j].w, in that order, each a
// separate multiply and add (no fused multiply-add, which rounds once where
// glm rounds twice). The tests hold every kernel this CPU runs to that.
#pragma once

#include <atomic>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace skel {

// Columns 0 and 1 of a bone's local matrix, zero w included: the two axes
// across the bone, scaled to its radius. 32 bytes, x then y, so that the AVX
// kernels read both in one 256-bit load.
// BoneAxes() leaves both unset, as glm's vectors are: a load sizes the list
// and then writes every entry, and a 10^6-joint model's 32 MB need not be
// zeroed first.
struct BoneAxes {
    BoneAxes() {}  // NOLINT: deliberately leaves x and y unset.
    BoneAxes(const glm::vec3& x_, const glm::vec3& y_) : x(x_, 0.0f), y(y_, 0.0f) {}
    glm::vec4 x;
    glm::vec4 y;
};

using Mat4ProductFn = void (*)(const glm::mat4& a, const glm::mat4& b, glm::mat4& out);
// `offset.w` is not read.
using BoneProductFn = void (*)(const glm::mat4& a, const BoneAxes& axes, const glm::vec4& offset,
                               glm::mat4& out);
using LeafProductFn = void (*)(const glm::mat4& a, const glm::mat4& b, const BoneAxes& axes,
                               glm::mat4& joint, glm::mat4& bone);

struct Mat4Kernel {
    const char* name;
    Mat4ProductFn product;
    BoneProductFn bone;
    LeafProductFn leaf;
    bool supported;  // This CPU can run it.
};

// The kernels this build has, widest first, glm's own product last (for tests
// and benchmarks).
const Mat4Kernel* mat4Kernels(int* count);

namespace detail {
void resolveMat4Product(const glm::mat4& a, const glm::mat4& b, glm::mat4& out);
void resolveBoneProduct(const glm::mat4& a, const BoneAxes& axes, const glm::vec4& offset,
                        glm::mat4& out);
void resolveLeafProduct(const glm::mat4& a, const glm::mat4& b, const BoneAxes& axes,
                        glm::mat4& joint, glm::mat4& bone);
// Replaced by the first call. Every kernel gives the same result, so a thread
// that still sees a resolver only resolves again.
inline std::atomic<Mat4ProductFn> mat4ProductFn{resolveMat4Product};
inline std::atomic<BoneProductFn> boneProductFn{resolveBoneProduct};
inline std::atomic<LeafProductFn> leafProductFn{resolveLeafProduct};
}  // namespace detail

// out = a * b. `out` may be `a` or `b`.
inline void mat4Product(const glm::mat4& a, const glm::mat4& b, glm::mat4& out) {
    detail::mat4ProductFn.load(std::memory_order_relaxed)(a, b, out);
}

// out = a * [axes.x, 0 | axes.y, 0 | offset, 0 | offset / 2, 1]. `out` may be `a`.
inline void boneProduct(const glm::mat4& a, const BoneAxes& axes, const glm::vec4& offset,
                        glm::mat4& out) {
    detail::boneProductFn.load(std::memory_order_relaxed)(a, axes, offset, out);
}

// Both at once, for a child with no children of its own: joint = a * b and
// bone = a * boneLocalMatrix(b[3]), the same bits as mat4Product and
// boneProduct give, in one call that loads a's columns once. The outputs may
// be a or b.
inline void leafProduct(const glm::mat4& a, const glm::mat4& b, const BoneAxes& axes,
                        glm::mat4& joint, glm::mat4& bone) {
    detail::leafProductFn.load(std::memory_order_relaxed)(a, b, axes, joint, bone);
}

}  // namespace skel
