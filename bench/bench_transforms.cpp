// Transforms: the matrices from a tree, and from every frame of a clip, the
// project against the textbook (bench/Textbook.h) in the same run, per joint.
//   Project*        SkeletalModel::computeJointTransforms from the root with a
//                   reserved MatrixStack (joints), computeTransforms (joints
//                   and bones)
//   Baseline*       the textbook recursions over a copy of the same tree
//   VectorStack*    the project's joint recursion with the textbook's stack,
//                   a std::vector<glm::mat4> copied at every call: what the
//                   copy-on-write MatrixStack saves
//   ProjectClip     setFrame(f) for every frame of ../shared/bvh/cmu_01_01_zyx.bvh
//                   (real_file = 1), or where that file is not at hand of a
//                   clip of its shape (bench/BenchModels.h, real_file = 0)
//   BaselineClip    per frame: each joint's local matrix by glm::translate
//                   and a glm::rotate per rotation channel, then the
//                   textbook recursions for joints and bones
// Shapes: a crowd of 13-joint figures under one root (10^3, 10^5, 10^6
// joints), chains of 10^3 and 10^4, and the 38-joint motion-capture figure.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <memory>
#include <vector>

#include "BenchModels.h"
#include "Stats.h"
#include "Textbook.h"
#include "skeleton/model/SkeletalModel.h"

namespace {

using skelbench::TextbookModel;
using skelbench::VectorStack;

enum Shape { kHuman = 0, kChain = 1, kMocap = 2 };

SkeletalModel& model(Shape shape, int joints) {
    static std::map<std::pair<int, int>, std::unique_ptr<SkeletalModel>> cache;
    auto& slot = cache[{shape, joints}];
    if (!slot) {
        slot = std::make_unique<SkeletalModel>();
        bool ok = false;
        if (shape == kMocap) {
            // The real file where it is at hand; else a clip of its shape.
            ok = slot->loadSkeleton(SKELETON_CMU_BVH);
            if (!ok) {
                skelbench::Motion m = skelbench::cmuShapedMotion();
                ok = slot->loadSkeletonData(std::move(m.data), std::move(m.clip), "cmu-shaped");
            }
        } else {
            ok = slot->loadSkeletonFromText(shape == kHuman
                                                ? skelbench::humanCrowd((joints - 1) / 13)
                                                : skelbench::chain(joints),
                                            "bench.skel");
        }
        if (!ok) {
            std::fprintf(stderr, "bench_transforms: the generated model did not load\n");
            std::exit(1);
        }
    }
    return *slot;
}

SkeletalModel& model(const benchmark::State& state) {
    return model(Shape(state.range(0)), int(state.range(1)));
}

const Joint* root(SkeletalModel& m) {
    return m.rootJoint();
}

void perJoint(benchmark::State& state, double joints) {
    state.counters["ns/joint"] =
        benchmark::Counter(joints * static_cast<double>(state.iterations()) * 1e-9,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The largest difference between two lists of matrices (the baseline must
// compute what the project does).
float maxDifference(const std::vector<glm::mat4>& a, const std::vector<glm::mat4>& b) {
    if (a.size() != b.size()) {
        return INFINITY;
    }
    float most = 0.0f;
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                most = std::max(most, std::abs(a[i][c][r] - b[i][c][r]));
            }
        }
    }
    return most;
}

// --- trees ------------------------------------------------------------------

void ProjectJoints(benchmark::State& state) {
    SkeletalModel& m = model(state);
    MatrixStack stack;  // Kept and reserved, as computeTransforms keeps its stack.
    stack.reserve(static_cast<std::size_t>(m.maxDepth()) + 1);
    for (auto _ : state) {
        m.computeJointTransforms(root(m), stack);
        benchmark::DoNotOptimize(m.jointMatList.data());
    }
    perJoint(state, static_cast<double>(m.jointCount()));
}

void ProjectJointsAndBones(benchmark::State& state) {
    SkeletalModel& m = model(state);
    for (auto _ : state) {
        m.computeTransforms();
        benchmark::DoNotOptimize(m.boneMatList.data());
    }
    perJoint(state, static_cast<double>(m.jointCount()));
}

void BaselineJoints(benchmark::State& state) {
    SkeletalModel& m = model(state);
    TextbookModel t;
    t.copyFrom(m);
    for (auto _ : state) {
        t.jointMatList.clear();
        skelbench::textbookJoints(t.m_rootJoint, VectorStack(), t.jointMatList);
        benchmark::DoNotOptimize(t.jointMatList.data());
    }
    perJoint(state, static_cast<double>(m.jointCount()));
}

void BaselineJointsAndBones(benchmark::State& state) {
    SkeletalModel& m = model(state);
    TextbookModel t;
    t.copyFrom(m);
    for (auto _ : state) {
        t.computeTransforms();
        benchmark::DoNotOptimize(t.boneMatList.data());
    }
    perJoint(state, static_cast<double>(m.jointCount()));
    state.counters["max_diff"] = maxDifference(t.jointMatList, m.jointMatList);
}

// computeJointTransforms as the project writes it, with the textbook's stack.
void vectorStackJoints(const Joint* joint, VectorStack stack, std::vector<glm::mat4>& out) {
    stack.push(joint->transform);
    out[static_cast<std::size_t>(joint->index)] = stack.top();
    for (const Joint* child : joint->children) {
        vectorStackJoints(child, stack, out);
    }
}

void VectorStackJoints(benchmark::State& state) {
    SkeletalModel& m = model(state);
    std::vector<glm::mat4> out(m.jointCount());
    for (auto _ : state) {
        vectorStackJoints(root(m), VectorStack(), out);
        benchmark::DoNotOptimize(out.data());
    }
    perJoint(state, static_cast<double>(m.jointCount()));
}

// --- the clip -----------------------------------------------------------------

void perJointFrame(benchmark::State& state, const SkeletalModel& m) {
    state.counters["ns/joint-frame"] =
        benchmark::Counter(static_cast<double>(m.jointCount()) * m.clip().frameCount *
                               static_cast<double>(state.iterations()) * 1e-9,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void ProjectClip(benchmark::State& state) {
    SkeletalModel& m = model(kMocap, 38);
    for (auto _ : state) {
        for (int f = 0; f < m.clip().frameCount; ++f) {
            m.setFrame(f);
            benchmark::DoNotOptimize(m.boneMatList.data());
        }
    }
    perJointFrame(state, m);
    state.counters["real_file"] = m.sourceName() == SKELETON_CMU_BVH ? 1 : 0;
}

// Joint i's local matrix in frame `row`, as the textbook builds it: the
// offset with the position channels in place, then one glm::rotate per
// rotation channel in the listed order.
glm::mat4 textbookLocal(const Joint& joint, const float* row) {
    static const glm::vec3 kAxes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const float* value = row + joint.firstChannel;
    glm::vec3 translation = joint.offset;
    for (int k = 0; k < joint.channels.count; ++k) {
        const skel::Channel c = joint.channels.list[static_cast<std::size_t>(k)];
        if (!skel::isRotation(c)) {
            translation[skel::channelAxis(c)] = value[k];
        }
    }
    glm::mat4 local = glm::translate(glm::mat4(1.0f), translation);
    for (int k = 0; k < joint.channels.count; ++k) {
        const skel::Channel c = joint.channels.list[static_cast<std::size_t>(k)];
        if (skel::isRotation(c)) {
            local = glm::rotate(local, glm::radians(value[k]),
                                kAxes[static_cast<std::size_t>(skel::channelAxis(c))]);
        }
    }
    return local;
}

void BaselineClip(benchmark::State& state) {
    SkeletalModel& m = model(kMocap, 38);
    TextbookModel t;
    t.copyFrom(m);
    const int frames = m.clip().frameCount;
    for (auto _ : state) {
        for (int f = 0; f < frames; ++f) {
            const float* row = m.clip().frame(f);
            for (std::size_t i = 0; i < m.jointCount(); ++i) {  // The channels, in file order.
                t.m_joints[i]->transform = textbookLocal(m.joint(i), row);
            }
            t.computeTransforms();
            benchmark::DoNotOptimize(t.boneMatList.data());
        }
    }
    perJointFrame(state, m);
    m.setFrame(frames - 1);
    state.counters["max_diff"] = maxDifference(t.jointMatList, m.jointMatList);
}

// The crowds, the motion-capture figure and a chain of 10^3: every benchmark.
void shapes(benchmark::internal::Benchmark* b) {
    b->Args({kMocap, 38})->Args({kHuman, 1000})->Args({kHuman, 100000})->Args({kHuman, 1000000});
    b->Args({kChain, 1000});
    b->ArgNames({"shape", "joints"});
    b->Unit(benchmark::kMicrosecond);
    skelbench::reportMinimum(b);
}

// And the chain of 10^4, for the project only: with a stack copied at every
// call it is quadratic, and one textbook pass took 13.6 s of CPU (once, on
// 2026-12-20), 1.3 ms a joint.
void shapesAndLongChain(benchmark::internal::Benchmark* b) {
    shapes(b);
    b->Args({kChain, 10000});
}

void clip(benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMillisecond);
    skelbench::reportMinimum(b);
}

}  // namespace

BENCHMARK(ProjectJoints)->Apply(shapesAndLongChain);
BENCHMARK(ProjectJointsAndBones)->Apply(shapesAndLongChain);
BENCHMARK(BaselineJoints)->Apply(shapes);
BENCHMARK(BaselineJointsAndBones)->Apply(shapes);
BENCHMARK(VectorStackJoints)->Apply(shapes);
BENCHMARK(ProjectClip)->Apply(clip);
BENCHMARK(BaselineClip)->Apply(clip);
BENCHMARK_MAIN();
