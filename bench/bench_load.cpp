// Load: the project's loadSkeleton against the textbook loader and a parsing
// floor, on files of 10^3, 10^5 and 10^6 joints written to a temporary file.
//   (a) SkeletalModel::loadSkeleton (parse, validate, build the tree and the
//       bones' axes; no matrices, as the assignment's loadSkeleton), and,
//       for the time to a model that can be drawn, loadSkeleton followed by
//       computeTransforms
//   (b) textbook: ifstream >> tx >> ty >> tz >> parent, new Joint,
//       m_joints[parent]->children.push_back - no validation, no transforms
//   (c) floor: read the file into memory and std::from_chars over it
//   (d) reference, not the design: the floor plus the least the assignment
//       asks of a loader - one `new Joint` per line, m_joints, and each
//       parent's children.push_back - with no checks and no matrices
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <unistd.h>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>
#include <string>

#include "BenchModels.h"
#include "Stats.h"
#include "skeleton/SkeletalModel.h"

namespace {

std::string fileFor(int joints) {
    const std::string path = "/tmp/skeleton-bench-" + std::to_string(::getpid()) + "-" +
                             std::to_string(joints) + ".skel";
    std::ifstream probe(path);
    if (!probe) {
        std::ofstream(path) << skelbench::humanCrowd((joints - 1) / 13);
    }
    return path;
}

int figuresFor(std::int64_t joints) {
    return static_cast<int>((joints - 1) / 13);
}

void setCounters(benchmark::State& state, const std::string& path, std::int64_t joints) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const auto bytes = static_cast<double>(in.tellg());
    state.counters["MB/s"] = benchmark::Counter(
        bytes * static_cast<double>(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
    // The file size: the table divides it by the fastest run's time, since
    // the minimum of a rate over repetitions would be the slowest run.
    state.counters["MB"] = bytes / 1e6;
    state.counters["ns/joint"] = benchmark::Counter(
        static_cast<double>(joints) * static_cast<double>(state.iterations()) * 1e-9,
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The project's load of the file; with `compute`, and its first
// computeTransforms, as a viewer does before its first frame. Until
// 2026-12-16 loadSkeleton computed every matrix itself, so the second is
// what the first measured then.
void projectLoad(benchmark::State& state, bool compute) {
    const std::int64_t joints = skelbench::crowdJoints(figuresFor(state.range(0)));
    const std::string path = fileFor(static_cast<int>(joints));
    for (auto _ : state) {
        SkeletalModel model;
        if (!model.loadSkeleton(path.c_str())) {
            state.SkipWithError("load failed");
        }
        if (compute) {
            model.computeTransforms();
        }
        benchmark::DoNotOptimize(model.jointMatList.data());
        benchmark::DoNotOptimize(model.rootJoint());
    }
    setCounters(state, path, joints);
}

void Project(benchmark::State& state) {
    projectLoad(state, false);
}

void ProjectThenCompute(benchmark::State& state) {
    projectLoad(state, true);
}

// The textbook loader, as a course solution writes it.
struct TextbookModel {
    std::vector<Joint*> m_joints;
    Joint* m_rootJoint = nullptr;
    ~TextbookModel() {
        for (Joint* j : m_joints) {
            delete j;
        }
    }
    void loadSkeleton(const char* filename) {
        std::ifstream in(filename);
        float tx, ty, tz;
        int parent;
        while (in >> tx >> ty >> tz >> parent) {
            Joint* joint = new Joint;
            joint->transform = glm::translate(glm::mat4(1.0f), glm::vec3(tx, ty, tz));
            m_joints.push_back(joint);
            if (parent == -1) {
                m_rootJoint = joint;
            } else {
                m_joints[parent]->children.push_back(joint);
            }
        }
    }
};

void Baseline(benchmark::State& state) {
    const std::int64_t joints = skelbench::crowdJoints(figuresFor(state.range(0)));
    const std::string path = fileFor(static_cast<int>(joints));
    for (auto _ : state) {
        TextbookModel model;
        model.loadSkeleton(path.c_str());
        benchmark::DoNotOptimize(model.m_rootJoint);
    }
    setCounters(state, path, joints);
}

std::string readWhole(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    std::fseek(f, 0, SEEK_END);
    std::string text(static_cast<std::size_t>(std::ftell(f)), '\0');
    std::fseek(f, 0, SEEK_SET);
    text.resize(std::fread(text.data(), 1, text.size(), f));
    std::fclose(f);
    return text;
}

const char* skipSpace(const char* p, const char* end) {
    while (p < end && (*p == ' ' || *p == '\n')) {
        ++p;
    }
    return p;
}

void Floor(benchmark::State& state) {
    const std::int64_t joints = skelbench::crowdJoints(figuresFor(state.range(0)));
    const std::string path = fileFor(static_cast<int>(joints));
    for (auto _ : state) {
        const std::string text = readWhole(path);
        const char* p = text.data();
        const char* end = p + text.size();
        float sum = 0;
        while ((p = skipSpace(p, end)) < end) {
            float v = 0;
            const auto r = std::from_chars(p, end, v);
            sum += v;
            p = r.ptr == p ? p + 1 : r.ptr;
        }
        benchmark::DoNotOptimize(sum);
    }
    setCounters(state, path, joints);
}

// The floor's parsing, building the assignment's tree from the generated
// file. It trusts the file to name each parent before its children; a field
// that does not parse stops the benchmark with an error.
void TreeOnly(benchmark::State& state) {
    const std::int64_t joints = skelbench::crowdJoints(figuresFor(state.range(0)));
    const std::string path = fileFor(static_cast<int>(joints));
    for (auto _ : state) {
        const std::string text = readWhole(path);
        const char* p = text.data();
        const char* end = p + text.size();
        TextbookModel model;
        while ((p = skipSpace(p, end)) < end) {
            glm::vec3 t;
            bool ok = true;
            for (int k = 0; k < 3; ++k) {
                const auto r = std::from_chars(skipSpace(p, end), end, t[k]);
                ok = ok && r.ec == std::errc();
                p = r.ptr;
            }
            int parent = 0;
            const auto r = std::from_chars(skipSpace(p, end), end, parent);
            p = r.ptr;
            if (!ok || r.ec != std::errc()) {
                state.SkipWithError("the generated file did not parse");
                break;
            }
            Joint* joint = new Joint;
            joint->transform[3] = glm::vec4(t, 1.0f);
            model.m_joints.push_back(joint);
            if (parent == -1) {
                model.m_rootJoint = joint;
            } else {
                model.m_joints[static_cast<std::size_t>(parent)]->children.push_back(joint);
            }
        }
        benchmark::DoNotOptimize(model.m_rootJoint);
    }
    setCounters(state, path, joints);
}

void cleanUp() {
    for (const int n : {1000, 100000, 1000000}) {
        std::remove(fileFor(skelbench::crowdJoints(figuresFor(n))).c_str());
    }
}

// The three file sizes, in milliseconds of real time, with the minimum.
void sizes(benchmark::internal::Benchmark* b) {
    b->Arg(1000)->Arg(100000)->Arg(1000000);
    b->Unit(benchmark::kMillisecond)->UseRealTime();
    skelbench::reportMinimum(b);
}

}  // namespace

BENCHMARK(Project)->Apply(sizes);
BENCHMARK(ProjectThenCompute)->Apply(sizes);
BENCHMARK(Baseline)->Apply(sizes);
BENCHMARK(Floor)->Apply(sizes);
BENCHMARK(TreeOnly)->Apply(sizes);

int main(int argc, char** argv) {
    // --memory: load and compute a 10^6-joint model once and print the peak
    // resident memory per joint (the benchmark runs in its own process).
    if (argc > 1 && std::string(argv[1]) == "--memory") {
        const std::string text = skelbench::humanCrowd(figuresFor(1000000));
        rusage before{};
        ::getrusage(RUSAGE_SELF, &before);
        SkeletalModel model;
        model.loadSkeletonFromText(text, "memory.skel");
        model.computeTransforms();
        rusage after{};
        ::getrusage(RUSAGE_SELF, &after);
        const double bytes = static_cast<double>(after.ru_maxrss - before.ru_maxrss) * 1024.0;
        std::cout << "{\"peak_rss_bytes_per_joint\": "
                  << bytes / static_cast<double>(model.jointCount()) << "}\n";
        return 0;
    }
    // --write PATH: write the 10^6-joint benchmark file to PATH (for timing
    // whole runs of skeleton-cli on it).
    if (argc > 2 && std::string(argv[1]) == "--write") {
        std::ofstream(argv[2]) << skelbench::humanCrowd(figuresFor(1000000));
        return 0;
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    cleanUp();
    return 0;
}
