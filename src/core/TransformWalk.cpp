#include "TransformWalk.h"

#include <atomic>
#include <cstdint>
#include <utility>

#include "Mat4ProductAvx.h"

namespace skel::detail {
namespace {

std::atomic<bool> portableOnly{false};

// The bone that ends at `child` (not the root): SkeletalModel::boneChild's
// inverse.
std::size_t boneOf(const WalkLists& out, const Joint* child) {
    return static_cast<std::size_t>(child->index - (child->index > out.root ? 1 : 0));
}

std::size_t at(const Joint* joint) {
    return static_cast<std::size_t>(joint->index);
}

// The walk's products, through skel::mat4Product's run-time table: any CPU.
// `Parent` is the matrix on top of the stack, as the products take it.
struct TableKernels {
    using Parent = glm::mat4;
    // A push's product, also written to `joint` when that is not null.
    struct Push {
        glm::mat4* joint;
        Parent operator()(const glm::mat4& a, const glm::mat4& b, glm::mat4& out) const {
            mat4Product(a, b, out);
            if (joint) {
                *joint = out;
            }
            return out;
        }
    };
    // A twig's matrix (below), written to `joint` when that is not null.
    static Parent twig(const Parent& a, const glm::mat4& b, glm::mat4* joint) {
        glm::mat4 m;
        mat4Product(a, b, m);
        if (joint) {
            *joint = m;
        }
        return m;
    }
    static void product(const Parent& a, const glm::mat4& b, glm::mat4& out) {
        mat4Product(a, b, out);
    }
    static void bone(const Parent& a, const BoneAxes& axes, const glm::vec4& offset,
                     glm::mat4& out) {
        boneProduct(a, axes, offset, out);
    }
    static void leaf(const Parent& a, const glm::mat4& b, const BoneAxes& axes, glm::mat4& joint,
                     glm::mat4& bone) {
        leafProduct(a, b, axes, joint, bone);
    }
    // The walk with these kernels, which its recursion calls.
    template <bool kJoints, bool kBones>
    static void walk(const WalkLists& out, Joint* joint, MatrixStack matrixStack);
};

#if SKEL_X86
// The same products by the AVX kernels, called directly, so that they inline
// into the copy of the walk compiled for AVX: the same bits as the table's,
// without a call through a pointer for every joint and bone. The parent is
// four registers, each of its columns in both lanes; a push hands its result
// on in them, as it was computed, where reading back the stores it just made
// would wait for them.
struct AvxKernels {
    using Parent = avx::AvxColumns;
    struct Push {
        glm::mat4* joint;
        __attribute__((target("avx"))) Parent operator()(const glm::mat4& a, const glm::mat4& b,
                                                         glm::mat4& out) const {
            return avx::productColumns(avx::loadColumns(&a[0][0]), b, &out, joint);
        }
    };
    __attribute__((target("avx"))) static Parent twig(const Parent& a, const glm::mat4& b,
                                                      glm::mat4* joint) {
        return avx::productColumns(a, b, joint, nullptr);
    }
    __attribute__((target("avx"))) static void product(const Parent& a, const glm::mat4& b,
                                                       glm::mat4& out) {
        avx::productAvx(a, b, out);
    }
    __attribute__((target("avx"))) static void bone(const Parent& a, const BoneAxes& axes,
                                                    const glm::vec4& offset, glm::mat4& out) {
        avx::boneAvx(a, axes, offset, out);
    }
    __attribute__((target("avx"))) static void leaf(const Parent& a, const glm::mat4& b,
                                                    const BoneAxes& axes, glm::mat4& joint,
                                                    glm::mat4& bone) {
        avx::leafAvx(a, b, axes, joint, bone);
    }
    template <bool kJoints, bool kBones>
    __attribute__((target("avx"))) static void walk(const WalkLists& out, Joint* joint,
                                                    MatrixStack matrixStack);
};
#endif

// A joint with no children: its world matrix, its bone, or both.
template <bool kJoints, bool kBones, class K>
[[gnu::always_inline]] inline void leafOf(const WalkLists& out, const typename K::Parent& parent,
                                          const Joint* leaf) {
    if constexpr (kJoints && kBones) {
        K::leaf(parent, leaf->transform, out.axes[at(leaf)], out.joints[at(leaf)],
                out.bones[boneOf(out, leaf)]);
    } else if constexpr (kJoints) {
        K::product(parent, leaf->transform, out.joints[at(leaf)]);
    } else {
        K::bone(parent, out.axes[at(leaf)], leaf->transform[3], out.bones[boneOf(out, leaf)]);
    }
}

// A joint whose children are all leaves.
inline bool isTwig(const Joint* joint) {
    for (const Joint* child : joint->children) {
        if (!child->children.empty()) {
            return false;
        }
    }
    return true;
}

// Joints come from slabs in the order they were made (JointAllocator.h), file
// order, and a walk of a file that lists parents before children visits them
// in about that order. So while the walk is at one child it asks for the
// joint ~32 joints of 96 bytes further on in memory: at 10^5 and 10^6 joints
// that saved 5% and 10% of joints + bones (bench/bench_transforms.cpp, 16
// alternating rounds). In another order the hint is only wasted, and a
// prefetch of an address outside the slab does not fault.
constexpr std::uintptr_t kPrefetchAhead = 3072;

inline void prefetchAhead(const Joint* joint) {
    const std::uintptr_t p = reinterpret_cast<std::uintptr_t>(joint) + kPrefetchAhead;
    __builtin_prefetch(reinterpret_cast<const void*>(p));
    __builtin_prefetch(reinterpret_cast<const void*>(p + 64));
}

// The recursion, with three kinds of call made by hand:
// - A leaf child needs no stack of its own: its matrix is the top times its
//   transform, the product that pushing it would make. 4 of a human figure's
//   13 joints are leaves. With the bones, one kernel call (K::leaf)
//   makes a leaf's joint and its bone.
// - A twig, a child whose children are all leaves (a finger's last joint but
//   one, a figure's forearm), needs none either: its matrix stays in
//   registers for its leaves, and nothing is pushed.
// - A joint's last child carries on down in this call, on its stack, which
//   nothing needs after that child, where a call would take a copy: the tail
//   call a compiler would make if the stack had no destructor to run. So a
//   chain is a loop, as fast per joint as a tree, and a call happens only for
//   a child that is neither a leaf nor a twig and has a sibling after it.
// A bone is the stack's top times the bone's own matrix. That is what pushing
// the bone matrix, reading top() and popping it again gives (the bone is not
// part of the hierarchy, so nothing below is pushed with it), without writing
// a matrix into the stack only to take it out. The bone's matrix is
// boneLocalMatrix(offset): its two axes were made at load (their square roots
// and divisions took ~3 of 15.5 ns a joint), the other two columns are the
// offset, and K::bone makes them in registers.
// K is the kernels. The body is written once and compiled twice, for the
// table and for AVX.
template <bool kJoints, bool kBones, class K>
[[gnu::always_inline]] inline void walkBody(const WalkLists& out, Joint* joint,
                                            MatrixStack& matrixStack) {
    while (joint) {
        const typename K::Parent top = matrixStack.pushWith(
            joint->transform, typename K::Push{kJoints ? &out.joints[at(joint)] : nullptr});
        Joint* last = nullptr;  // Goes on in this call.
        const std::size_t n = joint->children.size();
        for (std::size_t k = 0; k < n; ++k) {
            Joint* child = joint->children[k];
            prefetchAhead(child);
            if (child->children.empty()) {
                leafOf<kJoints, kBones, K>(out, top, child);
                continue;
            }
            if constexpr (kBones) {
                K::bone(top, out.axes[at(child)], child->transform[3],
                        out.bones[boneOf(out, child)]);
            }
            if (isTwig(child)) {
                const typename K::Parent twig =
                    K::twig(top, child->transform, kJoints ? &out.joints[at(child)] : nullptr);
                for (const Joint* leaf : child->children) {
                    leafOf<kJoints, kBones, K>(out, twig, leaf);
                }
                continue;
            }
            if (k + 1 == n) {
                last = child;
            } else {
                K::template walk<kJoints, kBones>(out, child, matrixStack);
            }
        }
        joint = last;
    }
}

template <bool kJoints, bool kBones>
void TableKernels::walk(const WalkLists& out, Joint* joint, MatrixStack matrixStack) {
    walkBody<kJoints, kBones, TableKernels>(out, joint, matrixStack);
}

#if SKEL_X86
template <bool kJoints, bool kBones>
__attribute__((target("avx"))) void AvxKernels::walk(const WalkLists& out, Joint* joint,
                                                     MatrixStack matrixStack) {
    walkBody<kJoints, kBones, AvxKernels>(out, joint, matrixStack);
}
#endif

// The walk for this CPU: the AVX one where skel::mat4Product uses AVX.
template <bool kJoints, bool kBones>
void walk(const WalkLists& out, Joint* joint, MatrixStack matrixStack) {
#if SKEL_X86
    static const bool avx = avx::active();
    if (avx && !portableOnly.load(std::memory_order_relaxed)) {
        AvxKernels::walk<kJoints, kBones>(out, joint, std::move(matrixStack));
        return;
    }
#endif
    TableKernels::walk<kJoints, kBones>(out, joint, std::move(matrixStack));
}

}  // namespace

void walkTransforms(const WalkLists& out, Joint* joint, MatrixStack matrixStack) {
    if (out.writeJoints && out.writeBones) {
        walk<true, true>(out, joint, std::move(matrixStack));
    } else if (out.writeJoints) {
        walk<true, false>(out, joint, std::move(matrixStack));
    } else if (out.writeBones) {
        walk<false, true>(out, joint, std::move(matrixStack));
    }
}

void usePortableWalk(bool on) {
    portableOnly.store(on, std::memory_order_relaxed);
}

}  // namespace skel::detail
