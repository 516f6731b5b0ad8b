// Writing glTF: `skeleton-cli convert cmu_01_01_zyx.bvh -o walk.glb` without
// the process, on the CMU clip the tests carry (38 joints, 2,752 frames);
// issue 40 asks for under 50 ms.
//   FormatGlb     skel::formatGltf: the asset built and serialised by
//                 tinygltf into bytes in memory
//   WriteGlb      that, then the bytes written atomically (writeFileAtomically)
//                 into a temporary file, as convert does
//   FormatGltf    the .gltf form, its buffer as a base64 data URI
// Real time, as the loads are (bench/NOTES.md, "Clocks").
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "Stats.h"
#include "skeleton/formats/Files.h"
#include "skeleton/formats/GltfExport.h"
#include "skeleton/model/SkeletalModel.h"

namespace {

const SkeletalModel& cmu() {
    static SkeletalModel* model = [] {
        auto* m = new SkeletalModel;
        skel::Diagnostic diag;
        if (!m->loadSkeleton(SKELETON_CMU_BVH, &diag)) {
            std::fprintf(stderr, "bench_gltf_write: %s\n", diag.str().c_str());
            std::exit(1);
        }
        return m;
    }();
    return *model;
}

std::string format(skel::GltfContainer container) {
    std::string bytes;
    skel::Diagnostic diag;
    if (!skel::formatGltf(cmu(), skel::ExportMotion::kAsLoaded, container, "walk.glb", bytes,
                          diag)) {
        std::fprintf(stderr, "bench_gltf_write: %s\n", diag.str().c_str());
        std::exit(1);
    }
    return bytes;
}

void FormatGlb(benchmark::State& state) {
    std::size_t size = 0;
    for (auto _ : state) {
        const std::string bytes = format(skel::GltfContainer::kBinary);
        size = bytes.size();
        benchmark::DoNotOptimize(bytes.data());
    }
    state.counters["bytes"] = static_cast<double>(size);
    state.counters["frames"] = cmu().clip().frameCount;
}

void WriteGlb(benchmark::State& state) {
    const std::string path = "/tmp/bench_gltf_write_" + std::to_string(::getpid()) + ".glb";
    for (auto _ : state) {
        skel::Diagnostic diag;
        if (!skel::writeFileAtomically(path, format(skel::GltfContainer::kBinary), diag)) {
            state.SkipWithError(diag.str().c_str());
            break;
        }
    }
    std::remove(path.c_str());
}

void FormatGltf(benchmark::State& state) {
    for (auto _ : state) {
        const std::string bytes = format(skel::GltfContainer::kText);
        benchmark::DoNotOptimize(bytes.data());
    }
}

}  // namespace

BENCHMARK(FormatGlb)->Unit(benchmark::kMillisecond)->UseRealTime()->Apply(skelbench::reportMinimum);
BENCHMARK(WriteGlb)->Unit(benchmark::kMillisecond)->UseRealTime()->Apply(skelbench::reportMinimum);
BENCHMARK(FormatGltf)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Apply(skelbench::reportMinimum);
BENCHMARK_MAIN();
