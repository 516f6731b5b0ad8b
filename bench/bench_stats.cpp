// Stats: `skeleton-cli stats`' computation (skel::computeStats, every number
// of docs/stats.md) on a 20,000-frame clip of the CMU rig, against sampling
// every frame of it with setFrame, which it does once; issue 39 asks for at
// most 2x.
//   Sampling      setFrame(f) for every frame
//   Stats         computeStats: the sampling into positions, then every number
//   StatsRatio    both in each iteration, each timed on the thread's CPU
//                 clock; reports the minimum of each and stats / sampling
// The clip is tests/data/bvh/cmu_01_01_zyx.bvh's hierarchy with its 2,752
// frames played forwards, backwards and forwards again up to 20,000 frames
// (as bench_bvh --write-clip makes it, without the noise).
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "Stats.h"
#include "skeleton/analysis/Stats.h"
#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/Files.h"
#include "skeleton/model/SkeletalModel.h"

namespace {

constexpr int kFrames = 20000;

SkeletalModel& clipModel() {
    static SkeletalModel* model = [] {
        std::string text;
        skel::Diagnostic diag;
        skel::SkelData data;
        skel::Clip cmu;
        if (!skel::readFile(SKELETON_CMU_BVH, skel::kMaxFileBytes, text, diag) ||
            !skel::parseBvh(text, SKELETON_CMU_BVH, data, cmu, diag) || cmu.frameCount < 2) {
            std::fprintf(stderr, "bench_stats: %s\n", diag.str().c_str());
            std::exit(1);
        }
        skel::Clip clip = cmu;
        clip.frameCount = kFrames;
        clip.values.clear();
        const int period = 2 * (cmu.frameCount - 1);
        for (int f = 0; f < kFrames; ++f) {
            const int phase = f % period;
            const float* row = cmu.frame(phase < cmu.frameCount ? phase : period - phase);
            clip.values.insert(clip.values.end(), row, row + cmu.channelCount);
        }
        auto* m = new SkeletalModel;
        if (!m->loadSkeletonData(std::move(data), std::move(clip), "cmu_20000_frames", &diag)) {
            std::fprintf(stderr, "bench_stats: %s\n", diag.str().c_str());
            std::exit(1);
        }
        return m;
    }();
    return *model;
}

void sampleEveryFrame(SkeletalModel& m) {
    for (int f = 0; f < m.clip().frameCount; ++f) {
        m.setFrame(f);
        benchmark::DoNotOptimize(m.jointMatList.data());
    }
}

double threadSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void Sampling(benchmark::State& state) {
    SkeletalModel& m = clipModel();
    for (auto _ : state) {
        sampleEveryFrame(m);
    }
}

void Stats(benchmark::State& state) {
    SkeletalModel& m = clipModel();
    for (auto _ : state) {
        skel::MotionStats s;
        skel::computeStats(m, {}, s);
        benchmark::DoNotOptimize(s.jitter.meanJerk);
    }
}

void StatsRatio(benchmark::State& state) {
    SkeletalModel& m = clipModel();
    double sampling = std::numeric_limits<double>::infinity(), stats = sampling;
    for (auto _ : state) {
        const double t0 = threadSeconds();
        sampleEveryFrame(m);
        const double t1 = threadSeconds();
        skel::MotionStats s;
        skel::computeStats(m, {}, s);
        benchmark::DoNotOptimize(s.jitter.meanJerk);
        const double t2 = threadSeconds();
        sampling = std::min(sampling, t1 - t0);
        stats = std::min(stats, t2 - t1);
    }
    state.counters["sampling_ms"] = sampling * 1e3;
    state.counters["stats_ms"] = stats * 1e3;
    state.counters["ratio"] = stats / sampling;
}

void options(benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMillisecond);
    b->MeasureProcessCPUTime();
    skelbench::reportMinimum(b);
}

}  // namespace

BENCHMARK(Sampling)->Apply(options);
BENCHMARK(Stats)->Apply(options);
BENCHMARK(StatsRatio)->Apply(options);
BENCHMARK_MAIN();
