#include "skeleton/Mat4Product.h"

#if defined(__x86_64__) || defined(__i386__)
#define SKEL_X86 1
#include <immintrin.h>
#endif

namespace skel {
namespace {

// glm's own products: the reference every other kernel matches.
void productGlm(const glm::mat4& a, const glm::mat4& b, glm::mat4& out) {
    out = a * b;
}

void boneGlm(const glm::mat4& a, const BoneAxes& axes, const glm::vec4& offset, glm::mat4& out) {
    const glm::vec3 o(offset);
    out = a * glm::mat4(glm::vec4(axes.x, 0.0f), glm::vec4(axes.y, 0.0f), glm::vec4(o, 0.0f),
                        glm::vec4(o * 0.5f, 1.0f));
}

#if SKEL_X86
// Two columns of a * b in each 256-bit register: b01 holds b's columns 0 and
// 1 (a 128-bit lane each), b23 columns 2 and 3. In-lane shuffles spread
// element k of each column across its lane, to multiply column k of a, which
// is broadcast to both lanes.
__attribute__((target("avx"))) inline void productAvx(const float* pa, __m256 b01, __m256 b23,
                                                      float* po) {
    const __m256 a0 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(pa));
    const __m256 a1 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(pa + 4));
    const __m256 a2 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(pa + 8));
    const __m256 a3 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(pa + 12));
    __m256 r01 = _mm256_mul_ps(a0, _mm256_shuffle_ps(b01, b01, 0x00));
    __m256 r23 = _mm256_mul_ps(a0, _mm256_shuffle_ps(b23, b23, 0x00));
    r01 = _mm256_add_ps(r01, _mm256_mul_ps(a1, _mm256_shuffle_ps(b01, b01, 0x55)));
    r23 = _mm256_add_ps(r23, _mm256_mul_ps(a1, _mm256_shuffle_ps(b23, b23, 0x55)));
    r01 = _mm256_add_ps(r01, _mm256_mul_ps(a2, _mm256_shuffle_ps(b01, b01, 0xAA)));
    r23 = _mm256_add_ps(r23, _mm256_mul_ps(a2, _mm256_shuffle_ps(b23, b23, 0xAA)));
    r01 = _mm256_add_ps(r01, _mm256_mul_ps(a3, _mm256_shuffle_ps(b01, b01, 0xFF)));
    r23 = _mm256_add_ps(r23, _mm256_mul_ps(a3, _mm256_shuffle_ps(b23, b23, 0xFF)));
    _mm256_storeu_ps(po, r01);
    _mm256_storeu_ps(po + 8, r23);
}

__attribute__((target("avx"))) void productAvx(const glm::mat4& a, const glm::mat4& b,
                                               glm::mat4& out) {
    const float* pb = &b[0][0];
    productAvx(&a[0][0], _mm256_loadu_ps(pb), _mm256_loadu_ps(pb + 8), &out[0][0]);
}

// The bone's matrix is made in registers from its 24 bytes of axes and the
// offset, never stored: a matrix written in pieces and read back whole makes
// the read wait for the pieces.
__attribute__((target("avx"))) void boneAvx(const glm::mat4& a, const BoneAxes& axes,
                                            const glm::vec4& offset, glm::mat4& out) {
    const __m128 zero = _mm_setzero_ps();
    // (x.x, x.y, x.z, y.x) with the last lane zeroed; then the four floats from
    // x.z on, shifted down one lane with a zero coming in: (y.x, y.y, y.z, 0).
    const __m128 x = _mm_blend_ps(_mm_loadu_ps(&axes.x.x), zero, 0x8);
    const __m128 y = _mm_castsi128_ps(_mm_srli_si128(_mm_castps_si128(_mm_loadu_ps(&axes.x.z)), 4));
    const __m128 o4 = _mm_loadu_ps(&offset.x);
    const __m128 o = _mm_blend_ps(o4, zero, 0x8);
    const __m128 half = _mm_blend_ps(_mm_mul_ps(o4, _mm_set1_ps(0.5f)), _mm_set1_ps(1.0f), 0x8);
    productAvx(&a[0][0], _mm256_set_m128(y, x), _mm256_set_m128(half, o), &out[0][0]);
}
#endif

const Mat4Kernel* kernels(int* count) {
#if SKEL_X86
    // The first product may come from a static initialiser, before libgcc's
    // own constructor has read the CPU's features: read them here first.
    __builtin_cpu_init();
    static const Mat4Kernel list[] = {
        {"avx", productAvx, boneAvx, __builtin_cpu_supports("avx") != 0},
        {"glm", productGlm, boneGlm, true},
    };
#else
    static const Mat4Kernel list[] = {{"glm", productGlm, boneGlm, true}};
#endif
    *count = static_cast<int>(sizeof(list) / sizeof(list[0]));
    return list;
}

// The widest kernel this CPU runs.
const Mat4Kernel& best() {
    int n = 0;
    const Mat4Kernel* list = kernels(&n);
    for (int i = 0; i < n; ++i) {
        if (list[i].supported) {
            return list[i];
        }
    }
    return list[n - 1];
}

}  // namespace

const Mat4Kernel* mat4Kernels(int* count) {
    return kernels(count);
}

namespace detail {
void resolveMat4Product(const glm::mat4& a, const glm::mat4& b, glm::mat4& out) {
    const Mat4ProductFn fn = best().product;
    mat4ProductFn.store(fn, std::memory_order_relaxed);
    fn(a, b, out);
}

void resolveBoneProduct(const glm::mat4& a, const BoneAxes& axes, const glm::vec4& offset,
                        glm::mat4& out) {
    const BoneProductFn fn = best().bone;
    boneProductFn.store(fn, std::memory_order_relaxed);
    fn(a, axes, offset, out);
}
}  // namespace detail

}  // namespace skel
