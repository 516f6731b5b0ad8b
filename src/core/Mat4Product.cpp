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

void leafGlm(const glm::mat4& a, const glm::mat4& b, const BoneAxes& axes, glm::mat4& joint,
             glm::mat4& bone) {
    const glm::mat4 j = a * b;
    boneGlm(a, axes, b[3], bone);
    joint = j;
}

#if SKEL_X86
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

__attribute__((target("avx"))) inline void productAvx(const float* pa, __m256 b01, __m256 b23,
                                                      float* po) {
    __m256 r01, r23;
    productAvx(loadColumns(pa), b01, b23, r01, r23);
    _mm256_storeu_ps(po, r01);
    _mm256_storeu_ps(po + 8, r23);
}

__attribute__((target("avx"))) void productAvx(const glm::mat4& a, const glm::mat4& b,
                                               glm::mat4& out) {
    const float* pb = &b[0][0];
    productAvx(&a[0][0], _mm256_loadu_ps(pb), _mm256_loadu_ps(pb + 8), &out[0][0]);
}

// The bone's local matrix, as two registers (columns 0 and 1, columns 2 and
// 3), made from its 24 bytes of axes and the offset `o4` (x, y, z; w unread).
// It is never stored: a matrix written in pieces and read back whole makes
// the read wait for the pieces.
__attribute__((target("avx"))) inline void boneColumns(const BoneAxes& axes, __m128 o4, __m256& b01,
                                                       __m256& b23) {
    const __m128 zero = _mm_setzero_ps();
    // (x.x, x.y, x.z, y.x) with the last lane zeroed; then the four floats from
    // x.z on, shifted down one lane with a zero coming in: (y.x, y.y, y.z, 0).
    const __m128 x = _mm_blend_ps(_mm_loadu_ps(&axes.x.x), zero, 0x8);
    const __m128 y = _mm_castsi128_ps(_mm_srli_si128(_mm_castps_si128(_mm_loadu_ps(&axes.x.z)), 4));
    const __m128 o = _mm_blend_ps(o4, zero, 0x8);
    const __m128 half = _mm_blend_ps(_mm_mul_ps(o4, _mm_set1_ps(0.5f)), _mm_set1_ps(1.0f), 0x8);
    b01 = _mm256_set_m128(y, x);
    b23 = _mm256_set_m128(half, o);
}

__attribute__((target("avx"))) void boneAvx(const glm::mat4& a, const BoneAxes& axes,
                                            const glm::vec4& offset, glm::mat4& out) {
    __m256 b01, b23;
    boneColumns(axes, _mm_loadu_ps(&offset.x), b01, b23);
    productAvx(&a[0][0], b01, b23, &out[0][0]);
}

// A leaf's joint and bone: a's columns are loaded once for both products, and
// the offset comes from the register that holds b's last two columns.
__attribute__((target("avx"))) void leafAvx(const glm::mat4& a, const glm::mat4& b,
                                            const BoneAxes& axes, glm::mat4& joint,
                                            glm::mat4& bone) {
    const AvxColumns ac = loadColumns(&a[0][0]);
    const __m256 j01 = _mm256_loadu_ps(&b[0][0]);
    const __m256 j23 = _mm256_loadu_ps(&b[2][0]);
    __m256 b01, b23;
    boneColumns(axes, _mm256_extractf128_ps(j23, 1), b01, b23);
    __m256 r01, r23, s01, s23;
    productAvx(ac, j01, j23, r01, r23);
    productAvx(ac, b01, b23, s01, s23);
    _mm256_storeu_ps(&joint[0][0], r01);
    _mm256_storeu_ps(&joint[2][0], r23);
    _mm256_storeu_ps(&bone[0][0], s01);
    _mm256_storeu_ps(&bone[2][0], s23);
}
#endif

const Mat4Kernel* kernels(int* count) {
#if SKEL_X86
    // The first product may come from a static initialiser, before libgcc's
    // own constructor has read the CPU's features: read them here first.
    __builtin_cpu_init();
    static const Mat4Kernel list[] = {
        {"avx", productAvx, boneAvx, leafAvx, __builtin_cpu_supports("avx") != 0},
        {"glm", productGlm, boneGlm, leafGlm, true},
    };
#else
    static const Mat4Kernel list[] = {{"glm", productGlm, boneGlm, leafGlm, true}};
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

void resolveLeafProduct(const glm::mat4& a, const glm::mat4& b, const BoneAxes& axes,
                        glm::mat4& joint, glm::mat4& bone) {
    const LeafProductFn fn = best().leaf;
    leafProductFn.store(fn, std::memory_order_relaxed);
    fn(a, b, axes, joint, bone);
}
}  // namespace detail

}  // namespace skel
