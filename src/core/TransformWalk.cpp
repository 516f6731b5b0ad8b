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
    // A push's product, made from the top as the caller already holds it
    // (a link's, below), and also written to `joint` when that is not null.
    struct PushFrom {
        const Parent& top;
        glm::mat4* joint;
        Parent operator()(const glm::mat4&, const glm::mat4& b, glm::mat4& out) const {
            mat4Product(top, b, out);
            if (joint) {
                *joint = out;
            }
            return out;
        }
    };
    // A push's product from the top in the stack, the same way.
    struct Push {
        glm::mat4* joint;
        Parent operator()(const glm::mat4& a, const glm::mat4& b, glm::mat4& out) const {
            return PushFrom{a, joint}(a, b, out);
        }
    };
    // The top of a stack as the products take it.
    static Parent columns(const glm::mat4& m) { return m; }
    // A joint's matrix, written to `joint` when that is not null, for its
    // children to take from registers (a short subtree's, below).
    static Parent kept(const Parent& a, const glm::mat4& b, glm::mat4* joint) {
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
    // The walk with these kernels, which its recursion calls, and its runs
    // of links, a function of their own (linksBody).
    template <bool kJoints, bool kBones>
    static void walk(const WalkLists& out, Joint* joint, MatrixStack matrixStack);
    template <bool kJoints, bool kBones>
    [[gnu::noinline]] static Joint* links(const WalkLists& out, Joint* joint,
                                          MatrixStack& matrixStack);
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
    struct PushFrom {
        const Parent top;  // By value: a reference would keep it in memory.
        glm::mat4* joint;
        __attribute__((target("avx"))) Parent operator()(const glm::mat4&, const glm::mat4& b,
                                                         glm::mat4& out) const {
            return avx::productColumns(top, b, &out, joint);
        }
    };
    struct Push {
        glm::mat4* joint;
        __attribute__((target("avx"))) Parent operator()(const glm::mat4& a, const glm::mat4& b,
                                                         glm::mat4& out) const {
            return PushFrom{avx::loadColumns(&a[0][0]), joint}(a, b, out);
        }
    };
    __attribute__((target("avx"))) static Parent columns(const glm::mat4& m) {
        return avx::loadColumns(&m[0][0]);
    }
    __attribute__((target("avx"))) static Parent kept(const Parent& a, const glm::mat4& b,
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
    template <bool kJoints, bool kBones>
    __attribute__((target("avx"), noinline)) static Joint* links(const WalkLists& out, Joint* joint,
                                                                 MatrixStack& matrixStack);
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

// Joints come from slabs in the order they were made (JointAllocator.h), file
// order, and a walk of a file that lists parents before children visits them
// in about that order. So while the walk is at one child it asks for the
// joint ~32 joints of 96 bytes further on in memory: at 10^5 and 10^6 joints
// that saved 5% and 10% of joints + bones (bench/bench_transforms.cpp, 16
// alternating rounds). Every joint the walk reaches asks, inside a short
// subtree too: once a whole figure was one short subtree, asking only from
// the walk's own loop left joints + bones at 10^6 3% slower than before
// that change, and asking for every joint made them 7% faster (12 rounds).
// In another order the hint is only wasted, and a prefetch of an address
// outside the slab does not fault.
constexpr std::uintptr_t kPrefetchAhead = 3072;

inline void prefetchAhead(const Joint* joint) {
    const std::uintptr_t p = reinterpret_cast<std::uintptr_t>(joint) + kPrefetchAhead;
    __builtin_prefetch(reinterpret_cast<const void*>(p));
    __builtin_prefetch(reinterpret_cast<const void*>(p + 64));
}

// True when `joint`'s subtree is at most kShortLevels tall, as its height
// hint says (Joint::height), without looking down it.
[[gnu::always_inline]] inline bool isShort(const Joint* joint) {
    return joint->height <= kShortLevels;
}

// A joint whose only child's subtree is taller than kShortLevels: the joint's
// own height says so, from the line the walk has just read its transform
// from. A wrong hint only sends a joint down the other, slower path.
[[gnu::always_inline]] inline bool isLink(const Joint* joint) {
    return joint->height > kShortLevels + 1 && joint->children.size() == 1;
}

// A child whose subtree is at most kLevels tall, and that subtree, from
// registers: `parent` is the child's parent's world matrix, and each joint
// with children hands its own on to them in the same way. A joint kLevels
// down that still has children means a wrong height (Joint::height): the
// walk notes it and goes on, and walkTransforms then makes every matrix
// again without the heights. A call here instead, to walk on from that
// joint, cost 10% of the human tree's joints: the registers that hold the
// matrices of the levels above were then kept in memory.
template <int kLevels, bool kJoints, bool kBones, class K>
[[gnu::always_inline]] inline void shortSubtree(const WalkLists& out,
                                                const typename K::Parent& parent, Joint* child) {
    if (child->children.empty()) {
        leafOf<kJoints, kBones, K>(out, parent, child);
        return;
    }
    if constexpr (kLevels > 0) {
        if constexpr (kBones) {
            K::bone(parent, out.axes[at(child)], child->transform[3],
                    out.bones[boneOf(out, child)]);
        }
        const typename K::Parent m =
            K::kept(parent, child->transform, kJoints ? &out.joints[at(child)] : nullptr);
        for (Joint* grandchild : child->children) {
            prefetchAhead(grandchild);
            shortSubtree<kLevels - 1, kJoints, kBones, K>(out, m, grandchild);
        }
    } else {
        out.wrongHeight = true;  // walkTransforms starts again, the plain way.
    }
}

// A run of links (above), from `joint`: it and each only child are pushed
// with the product made from the registers that hold the one before, in a
// loop with no call in it, where a value kept across calls would live in
// memory. Returns the first joint that is not a link, pushed: the top comes
// back from the stack once, after the run. The run is a function of its own
// (K::links): inlined into the walk, its registers competed with those of
// the short subtrees, and the chain got 50% slower.
template <bool kJoints, bool kBones, class K>
[[gnu::always_inline]] inline Joint* linksBody(const WalkLists& out, Joint* joint,
                                               MatrixStack& matrixStack) {
    typename K::Parent link = matrixStack.pushWith(
        joint->transform, typename K::Push{kJoints ? &out.joints[at(joint)] : nullptr});
    do {
        Joint* child = joint->children[0];
        prefetchAhead(child);
        if constexpr (kBones) {
            K::bone(link, out.axes[at(child)], child->transform[3], out.bones[boneOf(out, child)]);
        }
        link = matrixStack.pushWith(
            child->transform,
            typename K::PushFrom{link, kJoints ? &out.joints[at(child)] : nullptr});
        joint = child;
    } while (isLink(joint));
    return joint;
}

// The recursion, with its steps made by hand. Each gives the matrices that
// pushing every joint would, bit for bit; they differ in where a parent's
// matrix is read from, and in how many stacks are made.
// - A short subtree, a child's that is at most kShortLevels tall (a leaf, a
//   hand, a limb, or a whole small figure: its height is kept in the joint,
//   Joint::height, so the walk knows without looking down), has no call in
//   it, so it needs no stack: each of its matrices is its parent's, held in
//   registers, times its transform, the product a push would make. Every
//   joint of a 13-joint human figure is in one. With the bones, one kernel
//   call (K::leaf) makes a leaf's joint and its bone.
// - A link, a joint whose only child's subtree is taller (a long spine, or
//   any joint of a chain), pushes that child with the product made from the
//   registers that hold its own matrix, in a loop with no call in it (K::links,
//   linksBody), where a value kept across the calls below would live in
//   memory. So each link waits for one product, not also for its parent's
//   stores to be read back: that took 23% off the chain of 10^4 joints.
// - A joint's last child carries on down in this call, on its stack, which
//   nothing needs after that child, where a call would take a copy: the tail
//   call a compiler would make if the stack had no destructor to run. So a
//   chain is a loop, as fast per joint as a tree, and a call happens only for
//   a child whose subtree is not short and that has a sibling after it.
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
        typename K::Parent top;
        if (isLink(joint)) {
            joint = K::template links<kJoints, kBones>(out, joint, matrixStack);
            top = K::columns(matrixStack.top());
        } else {
            top = matrixStack.pushWith(
                joint->transform, typename K::Push{kJoints ? &out.joints[at(joint)] : nullptr});
        }
        Joint* last = nullptr;  // Goes on in this call.
        const std::size_t n = joint->children.size();
        for (std::size_t k = 0; k < n; ++k) {
            Joint* child = joint->children[k];
            prefetchAhead(child);
            if (isShort(child)) {
                shortSubtree<kShortLevels, kJoints, kBones, K>(out, top, child);
                continue;
            }
            if constexpr (kBones) {
                K::bone(top, out.axes[at(child)], child->transform[3],
                        out.bones[boneOf(out, child)]);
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

template <bool kJoints, bool kBones>
Joint* TableKernels::links(const WalkLists& out, Joint* joint, MatrixStack& matrixStack) {
    return linksBody<kJoints, kBones, TableKernels>(out, joint, matrixStack);
}

#if SKEL_X86
template <bool kJoints, bool kBones>
__attribute__((target("avx"))) void AvxKernels::walk(const WalkLists& out, Joint* joint,
                                                     MatrixStack matrixStack) {
    walkBody<kJoints, kBones, AvxKernels>(out, joint, matrixStack);
}

template <bool kJoints, bool kBones>
__attribute__((target("avx"))) Joint* AvxKernels::links(const WalkLists& out, Joint* joint,
                                                        MatrixStack& matrixStack) {
    return linksBody<kJoints, kBones, AvxKernels>(out, joint, matrixStack);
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

// The recursion as the assignment writes it, every joint pushed: what the
// walk falls back to when a joint's height was wrong. The same products,
// through skel::mat4Product's table, so the same matrices.
void plainWalk(const WalkLists& out, const Joint* joint, MatrixStack matrixStack) {
    matrixStack.push(joint->transform);
    if (out.writeJoints) {
        out.joints[at(joint)] = matrixStack.top();
    }
    for (const Joint* child : joint->children) {
        if (out.writeBones) {
            boneProduct(matrixStack.top(), out.axes[at(child)], child->transform[3],
                        out.bones[boneOf(out, child)]);
        }
        plainWalk(out, child, matrixStack);
    }
}

}  // namespace

void walkTransforms(const WalkLists& out, Joint* joint, MatrixStack matrixStack) {
    out.wrongHeight = false;
    const MatrixStack start = matrixStack;  // O(1); the walk pushes above it.
    if (out.writeJoints && out.writeBones) {
        walk<true, true>(out, joint, std::move(matrixStack));
    } else if (out.writeJoints) {
        walk<true, false>(out, joint, std::move(matrixStack));
    } else if (out.writeBones) {
        walk<false, true>(out, joint, std::move(matrixStack));
    }
    if (out.wrongHeight) {
        plainWalk(out, joint, start);
    }
}

void usePortableWalk(bool on) {
    portableOnly.store(on, std::memory_order_relaxed);
}

}  // namespace skel::detail
