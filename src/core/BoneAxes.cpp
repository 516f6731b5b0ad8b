#include "BoneAxes.h"

#include <glm/mat4x4.hpp>

#include "skeleton/SkeletalModel.h"

#if defined(__x86_64__) || defined(__i386__)
#define SKEL_X86 1
#include <immintrin.h>
#endif

namespace skel::detail {
namespace {

void axesScalar(const glm::vec3* offsets, std::size_t n, BoneAxes* out) {
    for (std::size_t i = 0; i < n; ++i) {
        const glm::mat4 bone = boneLocalMatrix(offsets[i]);
        out[i] = {glm::vec3(bone[0]), glm::vec3(bone[1])};
    }
}

#if SKEL_X86
// A lane's axis component: the general case's `g` or the other's `p`, times
// the radius; zero for the zero bone.
__attribute__((target("avx"))) inline __m256 pick(__m256 g, __m256 p, __m256 general, __m256 some) {
    return _mm256_and_ps(
        _mm256_mul_ps(_mm256_blendv_ps(p, g, general), _mm256_set1_ps(kBoneRadius)), some);
}

// boneLocalMatrix's arithmetic on eight bones, one in each lane: both of its
// cases (r = (0,0,1), and r = (0,1,0) for a bone along z) and the zero bone,
// then a blend of the three by the same tests.
__attribute__((target("avx"))) void axesAvx(const glm::vec3* offsets, std::size_t n,
                                            BoneAxes* out) {
    const __m256 sign = _mm256_set1_ps(-0.0f);
    const __m256 one = _mm256_set1_ps(1.0f);
    const __m256 nearlyParallel = _mm256_set1_ps(1e-8f);
    const __m256 zero = _mm256_setzero_ps();
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        alignas(32) float abc[3][8];
        for (int k = 0; k < 8; ++k) {
            abc[0][k] = offsets[i + k].x;
            abc[1][k] = offsets[i + k].y;
            abc[2][k] = offsets[i + k].z;
        }
        const __m256 a = _mm256_load_ps(abc[0]);
        const __m256 b = _mm256_load_ps(abc[1]);
        const __m256 c = _mm256_load_ps(abc[2]);
        const __m256 na = _mm256_xor_ps(a, sign);
        const __m256 nb = _mm256_xor_ps(b, sign);
        const __m256 nc = _mm256_xor_ps(c, sign);
        const __m256 aa = _mm256_mul_ps(a, a);
        const __m256 s2 = _mm256_add_ps(aa, _mm256_mul_ps(b, b));
        const __m256 d2 = _mm256_add_ps(s2, _mm256_mul_ps(c, c));
        const __m256 invD = _mm256_div_ps(one, _mm256_sqrt_ps(d2));
        // r = (0, 0, 1).
        const __m256 invS = _mm256_div_ps(one, _mm256_sqrt_ps(s2));
        const __m256 invSD = _mm256_mul_ps(invS, invD);
        const __m256 y0 = _mm256_mul_ps(b, invS);
        const __m256 y1 = _mm256_mul_ps(na, invS);
        const __m256 x0 = _mm256_mul_ps(_mm256_mul_ps(na, c), invSD);
        const __m256 x1 = _mm256_mul_ps(_mm256_mul_ps(nb, c), invSD);
        const __m256 x2 = _mm256_mul_ps(s2, invSD);
        // r = (0, 1, 0).
        const __m256 t2 = _mm256_add_ps(aa, _mm256_mul_ps(c, c));
        const __m256 invT = _mm256_div_ps(one, _mm256_sqrt_ps(t2));
        const __m256 invTD = _mm256_mul_ps(invT, invD);
        const __m256 v0 = _mm256_mul_ps(nc, invT);
        const __m256 v2 = _mm256_mul_ps(a, invT);
        const __m256 u0 = _mm256_mul_ps(_mm256_mul_ps(na, b), invTD);
        const __m256 u1 = _mm256_mul_ps(t2, invTD);
        const __m256 u2 = _mm256_mul_ps(_mm256_mul_ps(nb, c), invTD);
        // Which case each lane is.
        const __m256 general = _mm256_cmp_ps(s2, _mm256_mul_ps(nearlyParallel, d2), _CMP_GE_OQ);
        const __m256 some = _mm256_cmp_ps(d2, zero, _CMP_GT_OQ);
        alignas(32) float axes[6][8];
        _mm256_store_ps(axes[0], pick(x0, u0, general, some));
        _mm256_store_ps(axes[1], pick(x1, u1, general, some));
        _mm256_store_ps(axes[2], pick(x2, u2, general, some));
        _mm256_store_ps(axes[3], pick(y0, v0, general, some));
        _mm256_store_ps(axes[4], pick(y1, zero, general, some));
        _mm256_store_ps(axes[5], pick(zero, v2, general, some));
        for (int k = 0; k < 8; ++k) {
            out[i + k] = {glm::vec3(axes[0][k], axes[1][k], axes[2][k]),
                          glm::vec3(axes[3][k], axes[4][k], axes[5][k])};
        }
    }
    axesScalar(offsets + i, n - i, out + i);
}
#endif

const BoneAxesKernel* kernels(int* count) {
#if SKEL_X86
    __builtin_cpu_init();  // As in Mat4Product.cpp: before any static initialiser asks.
    static const BoneAxesKernel list[] = {
        {"avx", axesAvx, __builtin_cpu_supports("avx") != 0},
        {"scalar", axesScalar, true},
    };
#else
    static const BoneAxesKernel list[] = {{"scalar", axesScalar, true}};
#endif
    *count = static_cast<int>(sizeof(list) / sizeof(list[0]));
    return list;
}

BoneAxesFn widest() {
    int n = 0;
    const BoneAxesKernel* list = kernels(&n);
    for (int i = 0; i < n; ++i) {
        if (list[i].supported) {
            return list[i].fn;
        }
    }
    return list[n - 1].fn;
}

}  // namespace

const BoneAxesKernel* boneAxesKernels(int* count) {
    return kernels(count);
}

void makeBoneAxes(const glm::vec3* offsets, std::size_t n, BoneAxes* out) {
    static const BoneAxesFn fn = widest();
    fn(offsets, n, out);
}

}  // namespace skel::detail
