// Transforms: computeTransforms (joints, and joints + bones) against the
// textbook recursion and the memory-traffic floor, per joint.
//   (a) the project: SkeletalModel::computeTransforms / computeJointTransforms
//   (b) textbook: the recursion with a std::vector<glm::mat4>-backed stack
//       copied at every call, each bone's rotation rebuilt with acos/rotate
//   (c) floor: read 64 bytes and write 64 (joints) or 128 (with bones) bytes
//       per joint: the traffic the job cannot avoid
//   (d) reference, not the design: a flat loop over arrays in parents-first
//       order, world[i] = world[parent[i]] * local[i], with each bone's local
//       matrix computed before the timed loop - the most favourable design
//       that gives up the recursion, to show how near the floor any design
//       gets on this machine. It uses the project's own products, inlined
//       for AVX as the project's walk has them (src/core/Mat4ProductAvx.h),
//       so that only the design differs.
//   (e) reference, not a design: the least a recursion over the Joint* tree
//       does. It visits every joint and copies its transform into
//       jointMatList at its index, with no product, no stack and no bones.
//       What it costs above the floor is the cost of reaching the joints
//       through the tree: each child's pointer, its children list and its
//       index.
//   (f) reference, not a design: the chain's products alone, each joint's
//       world matrix its parent's times its transform, with the parent's
//       in registers, in a loop over an array that does nothing else. Each
//       product needs the one before, so this is the time one product
//       takes from its input to its result: what a chain cannot go below
//       with the walk's products, whatever walks it.
//   (g) reference, not a design: the walk's own memory traffic with bones,
//       streamed. A loop over arrays that reads what the walk reads per
//       joint (a Joint's 96 bytes, one 8-byte pointer of a children list,
//       a bone's 32-byte axes) and writes what it writes (two 64-byte
//       matrices), in the same order, and does nothing else. Where the walk
//       waits on memory (10^6 joints) this is about as fast as any walk over
//       the project's data layout can go: a faster one needs fewer bytes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <memory>
#include <numeric>
#include <vector>

#include "BenchModels.h"
#include "Mat4ProductAvx.h"
#include "Stats.h"
#include "skeleton/Mat4Product.h"
#include "skeleton/SkeletalModel.h"

namespace {

enum Shape { kHuman = 0, kStar = 1, kChain = 2 };

const SkeletalModel& model(Shape shape, int joints) {
    static std::map<std::pair<int, int>, std::unique_ptr<SkeletalModel>> cache;
    auto& slot = cache[{shape, joints}];
    if (!slot) {
        slot = std::make_unique<SkeletalModel>();
        const std::string text = shape == kHuman  ? skelbench::humanCrowd((joints - 1) / 13)
                                 : shape == kStar ? skelbench::star(joints)
                                                  : skelbench::chain(joints);
        slot->loadSkeletonFromText(text, "bench.skel");
        slot->computeTransforms();  // Sizes the lists computeJointTransforms writes.
    }
    return *slot;
}

void perJoint(benchmark::State& state, std::size_t joints) {
    state.counters["ns/joint"] = benchmark::Counter(
        static_cast<double>(joints) * static_cast<double>(state.iterations()) * 1e-9,
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The project, joints only: computeJointTransforms from the root, as
// computeTransforms calls it.
void ProjectJoints(benchmark::State& state) {
    SkeletalModel& m =
        const_cast<SkeletalModel&>(model(Shape(state.range(0)), int(state.range(1))));
    MatrixStack stack;  // Kept and reserved, as computeTransforms keeps its stack.
    stack.reserve(static_cast<std::size_t>(m.maxDepth()) + 1);
    for (auto _ : state) {
        m.computeJointTransforms(const_cast<Joint*>(m.rootJoint()), stack);
        benchmark::DoNotOptimize(m.jointMatList.data());
    }
    perJoint(state, m.jointCount());
}

void ProjectJointsAndBones(benchmark::State& state) {
    SkeletalModel& m =
        const_cast<SkeletalModel&>(model(Shape(state.range(0)), int(state.range(1))));
    for (auto _ : state) {
        m.computeTransforms();
        benchmark::DoNotOptimize(m.boneMatList.data());
    }
    perJoint(state, m.jointCount());
}

// --- (b) the textbook recursion ----------------------------------------------

struct VectorStack {
    std::vector<glm::mat4> m{glm::mat4(1.0f)};
    void push(const glm::mat4& x) { m.push_back(m.back() * x); }
    void pop() { m.pop_back(); }
    const glm::mat4& top() const { return m.back(); }
};

void textbookJoints(Joint* joint, VectorStack stack, std::vector<glm::mat4>& out) {
    stack.push(joint->transform);
    out.push_back(stack.top());
    for (Joint* child : joint->children) {
        textbookJoints(child, stack, out);
    }
    stack.pop();
}

void textbookBones(Joint* joint, VectorStack stack, std::vector<glm::mat4>& out) {
    stack.push(joint->transform);
    for (Joint* child : joint->children) {
        const glm::vec3 offset(child->transform[3]);
        const float d = glm::length(offset);
        const glm::vec3 dir = offset / d;
        // Rotation from +z to the bone direction, rebuilt with acos/rotate.
        glm::vec3 axis = glm::cross(glm::vec3(0, 0, 1), dir);
        const float angle = std::acos(glm::clamp(dir.z, -1.0f, 1.0f));
        if (glm::length(axis) < 1e-6f) {
            axis = glm::vec3(1, 0, 0);
        }
        stack.push(glm::rotate(glm::mat4(1.0f), angle, glm::normalize(axis)));
        stack.push(glm::scale(glm::mat4(1.0f), glm::vec3(0.01f, 0.01f, d)));
        stack.push(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 0.5f)));
        out.push_back(stack.top());
        stack.pop();
        stack.pop();
        stack.pop();
        textbookBones(child, stack, out);
    }
    stack.pop();
}

void BaselineJoints(benchmark::State& state) {
    const SkeletalModel& m = model(Shape(state.range(0)), int(state.range(1)));
    std::vector<glm::mat4> out;
    for (auto _ : state) {
        out.clear();
        textbookJoints(const_cast<Joint*>(m.rootJoint()), VectorStack(), out);
        benchmark::DoNotOptimize(out.data());
    }
    perJoint(state, m.jointCount());
}

void BaselineJointsAndBones(benchmark::State& state) {
    const SkeletalModel& m = model(Shape(state.range(0)), int(state.range(1)));
    std::vector<glm::mat4> joints, bones;
    for (auto _ : state) {
        joints.clear();
        bones.clear();
        textbookJoints(const_cast<Joint*>(m.rootJoint()), VectorStack(), joints);
        textbookBones(const_cast<Joint*>(m.rootJoint()), VectorStack(), bones);
        benchmark::DoNotOptimize(bones.data());
    }
    perJoint(state, m.jointCount());
}

// --- (c) the floor ----------------------------------------------------------

void floorLoop(benchmark::State& state, int writes) {
    const std::size_t n = static_cast<std::size_t>(state.range(1));
    std::vector<glm::mat4> in(n, glm::mat4(1.0f)), a(n), b(n);
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i) {
            a[i] = in[i];
            if (writes == 2) {
                b[i] = in[i];
            }
        }
        benchmark::DoNotOptimize(a.data());
        benchmark::DoNotOptimize(b.data());
    }
    perJoint(state, n);
}
void FloorJoints(benchmark::State& state) {
    floorLoop(state, 1);
}
void FloorJointsAndBones(benchmark::State& state) {
    floorLoop(state, 2);
}

// --- (d) the flat reference -----------------------------------------------------

// The model as arrays, in parents-first order (by depth: a parent is one level
// above its children), with the bone local matrices made in advance: bone
// matrices depend on the offsets only, and no pose changes those.
struct FlatModel {
    std::vector<int> parent;  // Position in these arrays of each joint's parent; -1 for the root.
    std::vector<glm::mat4> local, boneLocal, world, bone;

    explicit FlatModel(const SkeletalModel& m) {
        const std::size_t n = m.jointCount();
        std::vector<int> order(n), at(n);
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](int a, int b) { return m.depth(a) < m.depth(b); });
        for (std::size_t k = 0; k < n; ++k) {
            at[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
        }
        for (const int j : order) {
            parent.push_back(m.parent(j) < 0 ? -1 : at[static_cast<std::size_t>(m.parent(j))]);
            local.push_back(m.joints()[static_cast<std::size_t>(j)]->transform);
            boneLocal.push_back(skel::boneLocalMatrix(m.offset(j)));
        }
        world.resize(n);
        bone.resize(n);
    }

    // Joint 0 is the root: parents first. P is the product; the loops inline
    // into each caller, so that the AVX one inlines its product.
    template <class P>
    [[gnu::always_inline]] void joints(P product) {
        world[0] = local[0];
        for (std::size_t i = 1; i < local.size(); ++i) {
            product(world[static_cast<std::size_t>(parent[i])], local[i], world[i]);
        }
    }
    template <class P>
    [[gnu::always_inline]] void jointsAndBones(P product) {
        world[0] = local[0];
        for (std::size_t i = 1; i < local.size(); ++i) {
            const glm::mat4& w = world[static_cast<std::size_t>(parent[i])];
            product(w, boneLocal[i], bone[i - 1]);
            product(w, local[i], world[i]);
        }
    }
    void joints() { joints(skel::mat4Product); }
    void jointsAndBones() { jointsAndBones(skel::mat4Product); }
#if SKEL_X86
    struct Avx {
        __attribute__((target("avx"))) void operator()(const glm::mat4& a, const glm::mat4& b,
                                                       glm::mat4& out) const {
            skel::avx::productAvx(a, b, out);
        }
    };
    __attribute__((target("avx"))) void jointsAvx() {
        joints(Avx{});
    }
    __attribute__((target("avx"))) void jointsAndBonesAvx() {
        jointsAndBones(Avx{});
    }
#endif
};

void flatLoop(benchmark::State& state, void (FlatModel::*pass)()) {
    FlatModel f(model(Shape(state.range(0)), int(state.range(1))));
    for (auto _ : state) {
        (f.*pass)();
        benchmark::DoNotOptimize(f.world.data());
        benchmark::DoNotOptimize(f.bone.data());
    }
    perJoint(state, f.local.size());
}
// With the products inlined where the project's walk inlines them.
void FlatJoints(benchmark::State& state) {
#if SKEL_X86
    if (skel::avx::active()) {
        flatLoop(state, &FlatModel::jointsAvx);
        return;
    }
#endif
    flatLoop(state, &FlatModel::joints);
}
void FlatJointsAndBones(benchmark::State& state) {
#if SKEL_X86
    if (skel::avx::active()) {
        flatLoop(state, &FlatModel::jointsAndBonesAvx);
        return;
    }
#endif
    flatLoop(state, &FlatModel::jointsAndBones);
}

// --- (e) the visit -------------------------------------------------------------

// A leaf is copied in its parent's loop, with no call, as the project's walk
// makes it: with a call for every leaf, this visit was slower than the walk
// on the star. It does not prefetch as the walk does: in the cache, at 10^5
// joints, that made it slower (at 10^6 it made it faster).
void visitJoints(const Joint* joint, glm::mat4* out) {
    out[joint->index] = joint->transform;
    for (const Joint* child : joint->children) {
        if (child->children.empty()) {
            out[child->index] = child->transform;
        } else {
            visitJoints(child, out);
        }
    }
}

// It writes the model's own jointMatList, as the project does, which the
// project's benchmarks then write over.
void VisitJoints(benchmark::State& state) {
    SkeletalModel& m =
        const_cast<SkeletalModel&>(model(Shape(state.range(0)), int(state.range(1))));
    for (auto _ : state) {
        visitJoints(m.rootJoint(), m.jointMatList.data());
        benchmark::DoNotOptimize(m.jointMatList.data());
    }
    perJoint(state, m.jointCount());
}

// --- (f) the chain's products ----------------------------------------------------

#if SKEL_X86
__attribute__((target("avx"))) void productChainAvx(const std::vector<glm::mat4>& local,
                                                    std::vector<glm::mat4>& world) {
    skel::avx::AvxColumns p = skel::avx::loadColumns(&local[0][0][0]);
    world[0] = local[0];
    for (std::size_t i = 1; i < local.size(); ++i) {
        p = skel::avx::productColumns(p, local[i], &world[i], nullptr);
    }
}
#endif

void productChain(const std::vector<glm::mat4>& local, std::vector<glm::mat4>& world) {
#if SKEL_X86
    if (skel::avx::active()) {
        productChainAvx(local, world);
        return;
    }
#endif
    world[0] = local[0];
    for (std::size_t i = 1; i < local.size(); ++i) {
        skel::mat4Product(world[i - 1], local[i], world[i]);
    }
}

void ProductChain(benchmark::State& state) {
    const SkeletalModel& m = model(kChain, int(state.range(1)));
    std::vector<glm::mat4> local, world(m.jointCount());
    for (const Joint* joint : m.joints()) {  // File order: each joint's parent is the one before.
        local.push_back(joint->transform);
    }
    for (auto _ : state) {
        productChain(local, world);
        benchmark::DoNotOptimize(world.data());
    }
    perJoint(state, m.jointCount());
}

// --- (g) the walk's traffic ------------------------------------------------------

// What the walk reads per joint: the whole Joint, its bone's axes, and its
// share of the children lists, which `lists` stands for with one pointer a
// joint: each 13-joint figure's lists take 104 bytes of slab slots
// (src/core/JointAllocator.h: one of 32, one of 16 and seven of 8).
constexpr std::size_t kJointBytes = sizeof(Joint);
constexpr std::size_t kAxesBytes = sizeof(skel::BoneAxes);
static_assert(kJointBytes % 32 == 0 && kAxesBytes == 32, "the loop below reads 32 bytes at a time");

struct Traffic {
    std::vector<char> joints, axes;
    std::vector<Joint*> lists;
    std::vector<glm::mat4> jointMats, boneMats;
    explicit Traffic(std::size_t n)
        : joints(n * kJointBytes, 1),
          axes(n * kAxesBytes, 1),
          lists(n),
          jointMats(n),
          boneMats(n) {}
};

// Every byte it reads reaches a store or the result, so that none of the
// loads can be left out: the joint's first 64 bytes are its matrix, its axes
// and its next 32 bytes the bone's, and the rest of the joint and the list
// pointers are folded into the result.
#if SKEL_X86
__attribute__((target("avx"))) std::uintptr_t trafficAvx(Traffic& t) {
    __m256 rest = _mm256_setzero_ps();
    std::uintptr_t lists = 0;
    const std::size_t n = t.lists.size();
    for (std::size_t i = 0; i < n; ++i) {
        const float* joint = reinterpret_cast<const float*>(t.joints.data() + i * kJointBytes);
        const __m256 m01 = _mm256_loadu_ps(joint);
        const __m256 m23 = _mm256_loadu_ps(joint + 8);
        for (std::size_t k = 64; k < kJointBytes; k += 32) {
            rest = _mm256_or_ps(rest, _mm256_loadu_ps(joint + k / 4));
        }
        const __m256 axes =
            _mm256_loadu_ps(reinterpret_cast<const float*>(t.axes.data() + i * kAxesBytes));
        lists += reinterpret_cast<std::uintptr_t>(t.lists[i]);
        _mm256_storeu_ps(&t.jointMats[i][0][0], m01);
        _mm256_storeu_ps(&t.jointMats[i][2][0], m23);
        _mm256_storeu_ps(&t.boneMats[i][0][0], axes);
        _mm256_storeu_ps(&t.boneMats[i][2][0], m23);
    }
    return lists + static_cast<std::uintptr_t>(_mm256_movemask_ps(rest));
}
#endif

std::uintptr_t traffic(Traffic& t) {
#if SKEL_X86
    if (skel::avx::active()) {
        return trafficAvx(t);
    }
#endif
    std::uintptr_t sum = 0;
    for (std::size_t i = 0; i < t.lists.size(); ++i) {
        const char* joint = t.joints.data() + i * kJointBytes;
        std::memcpy(&t.jointMats[i], joint, 64);
        std::memcpy(&t.boneMats[i], t.axes.data() + i * kAxesBytes, 32);
        std::memcpy(&t.boneMats[i][2], joint + 32, 32);
        for (std::size_t k = 64; k < kJointBytes; ++k) {
            sum += static_cast<unsigned char>(joint[k]);
        }
        sum += reinterpret_cast<std::uintptr_t>(t.lists[i]);
    }
    return sum;
}

void TrafficJointsAndBones(benchmark::State& state) {
    Traffic t(static_cast<std::size_t>(state.range(1)));
    for (auto _ : state) {
        benchmark::DoNotOptimize(traffic(t));
        benchmark::DoNotOptimize(t.jointMats.data());
        benchmark::DoNotOptimize(t.boneMats.data());
    }
    perJoint(state, t.lists.size());
}

void shapes(benchmark::internal::Benchmark* b) {
    b->Args({kHuman, 1000})->Args({kHuman, 100000})->Args({kHuman, 1000000});
    b->Args({kStar, 100000})->Args({kChain, 10000});
    b->ArgNames({"shape", "joints"});
    b->Unit(benchmark::kMicrosecond)->UseRealTime();
    skelbench::reportMinimum(b);
}

}  // namespace

BENCHMARK(ProjectJoints)->Apply(shapes);
BENCHMARK(ProjectJointsAndBones)->Apply(shapes);
BENCHMARK(BaselineJoints)->Apply(shapes);
BENCHMARK(BaselineJointsAndBones)->Apply(shapes);
BENCHMARK(FloorJoints)->Apply(shapes);
BENCHMARK(FloorJointsAndBones)->Apply(shapes);
BENCHMARK(FlatJoints)->Apply(shapes);
BENCHMARK(FlatJointsAndBones)->Apply(shapes);
BENCHMARK(VisitJoints)->Apply(shapes);
BENCHMARK(TrafficJointsAndBones)
    ->Args({kHuman, 100000})
    ->Args({kHuman, 1000000})
    ->ArgNames({"shape", "joints"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->Apply(skelbench::reportMinimum);
BENCHMARK(ProductChain)
    ->Args({kChain, 10000})
    ->ArgNames({"shape", "joints"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->Apply(skelbench::reportMinimum);
BENCHMARK_MAIN();
