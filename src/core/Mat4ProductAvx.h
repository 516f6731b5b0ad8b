// The AVX kernels behind skel::mat4Product, boneProduct and leafProduct, as
// inline functions (private to the core): for the run-time table in
// Mat4Product.cpp, and for code that picks AVX once and inlines them, as the
// transform walk does for every joint and bone (TransformWalk.cpp). Call them
// only where the CPU has AVX (avx::active()): each is compiled for it with a
// target attribute, whatever the rest of the build targets. Their contract,
// bit for bit glm's, is in skeleton/Mat4Product.h.
#pragma once

#if defined(__x86_64__) || defined(__i386__)
#define SKEL_X86 1
#include <immintrin.h>

#include <glm/mat4x4.hpp>

#include "skeleton/Mat4Product.h"

namespace skel::avx {

// True when this CPU runs these kernels: skel::mat4Product uses them.
bool active();

// Two columns of a * b in each 256-bit register: b01 holds b's columns 0 and
// 1 (a 128-bit lane each), b23 columns 2 and 3. In-lane shuffles spread
// element k of each column across its lane, to multiply column k of a, which
// is broadcast to both lanes.
struct AvxColumns {
    __m256 a0, a1, a2, a3;
};

__attribute__((target("avx"))) inline AvxColumns loadColumns(const float* pa) {
    return {_mm256_broadcast_ps(reinterpret_cast<const __m128*>(pa)),
            _mm256_broadcast_ps(reinterpret_cast<const __m128*>(pa + 4)),
            _mm256_broadcast_ps(reinterpret_cast<const __m128*>(pa + 8)),
            _mm256_broadcast_ps(reinterpret_cast<const __m128*>(pa + 12))};
}

__attribute__((target("avx"))) inline void productAvx(const AvxColumns& a, __m256 b01, __m256 b23,
                                                      __m256& r01, __m256& r23) {
    const __m256 a0 = a.a0, a1 = a.a1, a2 = a.a2, a3 = a.a3;
    r01 = _mm256_mul_ps(a0, _mm256_shuffle_ps(b01, b01, 0x00));
    r23 = _mm256_mul_ps(a0, _mm256_shuffle_ps(b23, b23, 0x00));
    r01 = _mm256_add_ps(r01, _mm256_mul_ps(a1, _mm256_shuffle_ps(b01, b01, 0x55)));
    r23 = _mm256_add_ps(r23, _mm256_mul_ps(a1, _mm256_shuffle_ps(b23, b23, 0x55)));
    r01 = _mm256_add_ps(r01, _mm256_mul_ps(a2, _mm256_shuffle_ps(b01, b01, 0xAA)));
    r23 = _mm256_add_ps(r23, _mm256_mul_ps(a2, _mm256_shuffle_ps(b23, b23, 0xAA)));
    r01 = _mm256_add_ps(r01, _mm256_mul_ps(a3, _mm256_shuffle_ps(b01, b01, 0xFF)));
    r23 = _mm256_add_ps(r23, _mm256_mul_ps(a3, _mm256_shuffle_ps(b23, b23, 0xFF)));
}

__attribute__((target("avx"))) inline void store(__m256 r01, __m256 r23, glm::mat4& out) {
    _mm256_storeu_ps(&out[0][0], r01);
    _mm256_storeu_ps(&out[2][0], r23);
}

// a * b, stored to each of `out1` and `out2` that is not null, and returned
// as the columns its children's products take: from the registers that hold
// it, where reading back what was just written would wait for the stores.
__attribute__((target("avx"))) inline AvxColumns productColumns(const AvxColumns& a,
                                                                const glm::mat4& b, glm::mat4* out1,
                                                                glm::mat4* out2) {
    __m256 r01, r23;
    productAvx(a, _mm256_loadu_ps(&b[0][0]), _mm256_loadu_ps(&b[2][0]), r01, r23);
    if (out1) {
        store(r01, r23, *out1);
    }
    if (out2) {
        store(r01, r23, *out2);
    }
    return {_mm256_permute2f128_ps(r01, r01, 0x00), _mm256_permute2f128_ps(r01, r01, 0x11),
            _mm256_permute2f128_ps(r23, r23, 0x00), _mm256_permute2f128_ps(r23, r23, 0x11)};
}

// out = a * b, with a's columns already in registers (a parent's, loaded once
// for all of its children).
__attribute__((target("avx"))) inline void productAvx(const AvxColumns& a, const glm::mat4& b,
                                                      glm::mat4& out) {
    productColumns(a, b, &out, nullptr);  // The columns, unused, compile away.
}

__attribute__((target("avx"))) inline void productAvx(const glm::mat4& a, const glm::mat4& b,
                                                      glm::mat4& out) {
    productAvx(loadColumns(&a[0][0]), b, out);
}

// The bone's local matrix, as two registers (columns 0 and 1, columns 2 and
// 3), made from its axes and the offset `o4` (x, y, z; w unread). It is never
// stored: a matrix written in pieces and read back whole makes the read wait
// for the pieces.
__attribute__((target("avx"))) inline void boneColumns(const BoneAxes& axes, __m128 o4, __m256& b01,
                                                       __m256& b23) {
    const __m128 o = _mm_blend_ps(o4, _mm_setzero_ps(), 0x8);
    const __m128 half = _mm_blend_ps(_mm_mul_ps(o4, _mm_set1_ps(0.5f)), _mm_set1_ps(1.0f), 0x8);
    b01 = _mm256_loadu_ps(&axes.x.x);
    b23 = _mm256_set_m128(half, o);
}

// The same for a leaf, whose columns 2 and 3 of its transform, t23, are
// already in a register: the offset is its upper lane. (o, 0 | o / 2, 1).
__attribute__((target("avx"))) inline void boneColumns(const BoneAxes& axes, __m256 t23,
                                                       __m256& b01, __m256& b23) {
    const __m256 oo = _mm256_permute2f128_ps(t23, t23, 0x11);
    const __m256 scale = _mm256_setr_ps(1.0f, 1.0f, 1.0f, 0.0f, 0.5f, 0.5f, 0.5f, 0.0f);
    const __m256 w = _mm256_setr_ps(0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    b01 = _mm256_loadu_ps(&axes.x.x);
    b23 = _mm256_blend_ps(_mm256_mul_ps(oo, scale), w, 0x88);
}

__attribute__((target("avx"))) inline void boneAvx(const AvxColumns& a, const BoneAxes& axes,
                                                   const glm::vec4& offset, glm::mat4& out) {
    __m256 b01, b23, r01, r23;
    boneColumns(axes, _mm_loadu_ps(&offset.x), b01, b23);
    productAvx(a, b01, b23, r01, r23);
    store(r01, r23, out);
}

__attribute__((target("avx"))) inline void boneAvx(const glm::mat4& a, const BoneAxes& axes,
                                                   const glm::vec4& offset, glm::mat4& out) {
    boneAvx(loadColumns(&a[0][0]), axes, offset, out);
}

// A leaf's joint and bone: a's columns serve both products, and the offset
// comes from the register that holds b's last two columns.
__attribute__((target("avx"))) inline void leafAvx(const AvxColumns& a, const glm::mat4& b,
                                                   const BoneAxes& axes, glm::mat4& joint,
                                                   glm::mat4& bone) {
    const __m256 j01 = _mm256_loadu_ps(&b[0][0]);
    const __m256 j23 = _mm256_loadu_ps(&b[2][0]);
    __m256 b01, b23;
    boneColumns(axes, j23, b01, b23);
    __m256 r01, r23, s01, s23;
    productAvx(a, j01, j23, r01, r23);
    productAvx(a, b01, b23, s01, s23);
    store(r01, r23, joint);
    store(s01, s23, bone);
}

__attribute__((target("avx"))) inline void leafAvx(const glm::mat4& a, const glm::mat4& b,
                                                   const BoneAxes& axes, glm::mat4& joint,
                                                   glm::mat4& bone) {
    leafAvx(loadColumns(&a[0][0]), b, axes, joint, bone);
}

}  // namespace skel::avx

#endif
