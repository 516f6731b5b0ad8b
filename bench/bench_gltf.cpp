// glTF load (issue 40): the project against assimp 5.2's ReadFile of the same
// GLB, a file this program writes first with tinygltf's writer:
// 1,000 joints (a binary tree) of one skin, one animation of 1,000 evenly
// spaced LINEAR keys a joint (a rotation sampler each, and the root's
// translation), so the project resamples it at the keys' own rate into
// 1,000 frames.
//   Project/gltf  SkeletalModel::loadSkeleton: read, parse (tinygltf), check
//                 every accessor, sample every joint at every frame in double
//                 precision, build the tree and the first frame's matrices
//   Assimp/gltf   Assimp::Importer::ReadFile(FILE, 0): read, parse, and build
//                 an aiScene with an aiAnimation of every key (no sampling)
// three.js's GLTFLoader.parse of the same file is bench/three_gltf.mjs.
// Usage: bench_gltf [benchmark flags] [OUT.glb]   (default /tmp/bench-1000.glb)
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "GltfBuilder.h"
#include "Stats.h"
#include "skeleton/model/SkeletalModel.h"

namespace {

std::string g_file = "/tmp/bench-1000.glb";

constexpr int kJoints = 1000;
constexpr int kKeys = 1000;

void writeFile(const std::string& path) {
    skeltest::GltfBuilder b;
    std::vector<int> joints;
    for (int j = 0; j < kJoints; ++j) {
        const int parent = j == 0 ? -1 : (j - 1) / 2;
        joints.push_back(
            b.node("joint" + std::to_string(j), {0.0, j == 0 ? 0.0 : 0.1, 0.0}, parent));
    }
    b.skin(joints);
    const int anim = b.animation("wave");
    std::vector<float> times(kKeys);
    for (int k = 0; k < kKeys; ++k) {
        times[static_cast<std::size_t>(k)] = static_cast<float>(k) / 30.0f;
    }
    for (int j = 0; j < kJoints; ++j) {
        std::vector<float> q;
        for (int k = 0; k < kKeys; ++k) {
            const double a = 0.3 * std::sin(0.05 * k + j);
            q.insert(q.end(), {static_cast<float>(std::sin(a / 2)), 0.0f, 0.0f,
                               static_cast<float>(std::cos(a / 2))});
        }
        b.channel(anim, j, "rotation", "LINEAR", times, q);
    }
    std::vector<float> t;
    for (int k = 0; k < kKeys; ++k) {
        t.insert(t.end(), {0.01f * static_cast<float>(k), 0.0f, 0.0f});
    }
    b.channel(anim, 0, "translation", "LINEAR", times, t);
    std::ofstream(path, std::ios::binary) << b.write(true);
}

void Project(benchmark::State& state) {
    for (auto _ : state) {
        SkeletalModel model;
        skel::Diagnostic diag;
        if (!model.loadSkeleton(g_file.c_str(), &diag)) {
            state.SkipWithError(diag.str().c_str());
            return;
        }
        benchmark::DoNotOptimize(model.jointMatList.data());
    }
}

void AssimpLoad(benchmark::State& state) {
    for (auto _ : state) {
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(g_file, 0);
        if (!scene || scene->mNumAnimations != 1) {
            state.SkipWithError(importer.GetErrorString());
            return;
        }
        benchmark::DoNotOptimize(scene);
    }
}

}  // namespace

BENCHMARK(Project)
    ->Name("Project/gltf")
    ->Unit(benchmark::kMillisecond)
    ->Apply(skelbench::reportMinimum);
BENCHMARK(AssimpLoad)
    ->Name("Assimp/gltf")
    ->Unit(benchmark::kMillisecond)
    ->Apply(skelbench::reportMinimum);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (argc > 1) {
        g_file = argv[1];
    }
    writeFile(g_file);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
