#include "skeleton/Mat4Product.h"

#include "Mat4ProductAvx.h"

namespace skel {
namespace {

// glm's own products: the reference every other kernel matches.
void productGlm(const glm::mat4& a, const glm::mat4& b, glm::mat4& out) {
    out = a * b;
}

void boneGlm(const glm::mat4& a, const BoneAxes& axes, const glm::vec4& offset, glm::mat4& out) {
    const glm::vec3 o(offset);
    out = a * glm::mat4(axes.x, axes.y, glm::vec4(o, 0.0f), glm::vec4(o * 0.5f, 1.0f));
}

void leafGlm(const glm::mat4& a, const glm::mat4& b, const BoneAxes& axes, glm::mat4& joint,
             glm::mat4& bone) {
    const glm::mat4 j = a * b;
    boneGlm(a, axes, b[3], bone);
    joint = j;
}

const Mat4Kernel* kernels(int* count) {
#if SKEL_X86
    // The first product may come from a static initialiser, before libgcc's
    // own constructor has read the CPU's features: read them here first.
    __builtin_cpu_init();
    static const Mat4Kernel list[] = {
        {"avx", avx::productAvx, avx::boneAvx, avx::leafAvx, __builtin_cpu_supports("avx") != 0},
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

#if SKEL_X86
bool avx::active() {
    return best().product == static_cast<Mat4ProductFn>(&avx::productAvx);
}
#endif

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
