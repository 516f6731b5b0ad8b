// Load: SkeletalModel::loadSkeleton of a .skel file (read, parse, validate,
// build the tree, compute every matrix) against the textbook loader
// (bench/Textbook.h: ifstream >>, new Joint, push_back, then the by-value
// recursions for joints and bones), on crowds of 10^5 and 10^6 joints
// written to a temporary file.
//   Project, Baseline  each also reports fault_MB: the fresh memory one load
//                      touches (minor page faults times the page size)
//   FirstTouch         what first touching 256 MB of fresh memory costs on
//                      this machine, per MB: with fault_MB, the share of a
//                      load that is page faults
// Modes outside Google Benchmark, each run in a fresh process by run.sh:
//   --memory project|baseline FILE  loads FILE once and prints the peak
//                                   resident memory it added, per joint
//   --write FILE                    writes the 10^6-joint file
#include <benchmark/benchmark.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "BenchModels.h"
#include "Stats.h"
#include "Textbook.h"
#include "skeleton/model/SkeletalModel.h"

namespace {

int figuresFor(std::int64_t joints) {
    return static_cast<int>((joints - 1) / 13);
}

std::string fileFor(std::int64_t joints) {
    const std::string path = "/tmp/skeleton-bench-" + std::to_string(::getpid()) + "-" +
                             std::to_string(joints) + ".skel";
    std::ifstream probe(path);
    if (!probe) {
        std::ofstream(path) << skelbench::humanCrowd(figuresFor(joints));
    }
    return path;
}

long minorFaults() {
    rusage r{};
    ::getrusage(RUSAGE_SELF, &r);
    return r.ru_minflt;
}

void setCounters(benchmark::State& state, std::int64_t joints, long faults) {
    const double runs = static_cast<double>(state.iterations());
    state.counters["ns/joint"] =
        benchmark::Counter(static_cast<double>(joints) * runs * 1e-9,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["fault_MB"] =
        static_cast<double>(faults) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / runs / 1e6;
}

void Project(benchmark::State& state) {
    const std::int64_t joints = skelbench::crowdJoints(figuresFor(state.range(0)));
    const std::string path = fileFor(joints);
    const long before = minorFaults();
    for (auto _ : state) {
        SkeletalModel model;
        if (!model.loadSkeleton(path.c_str())) {
            state.SkipWithError("load failed");
            break;
        }
        benchmark::DoNotOptimize(model.boneMatList.data());
    }
    setCounters(state, joints, minorFaults() - before);
}

void Baseline(benchmark::State& state) {
    const std::int64_t joints = skelbench::crowdJoints(figuresFor(state.range(0)));
    const std::string path = fileFor(joints);
    const long before = minorFaults();
    for (auto _ : state) {
        skelbench::TextbookModel model;
        model.loadSkeleton(path.c_str());
        model.computeTransforms();
        benchmark::DoNotOptimize(model.boneMatList.data());
    }
    setCounters(state, joints, minorFaults() - before);
}

// Maps 256 MB, writes one byte of each page, unmaps.
void FirstTouch(benchmark::State& state) {
    constexpr std::size_t kBytes = std::size_t{256} << 20;
    const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    for (auto _ : state) {
        void* p =
            ::mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) {
            state.SkipWithError("mmap failed");
            break;
        }
        char* bytes = static_cast<char*>(p);
        for (std::size_t i = 0; i < kBytes; i += page) {
            bytes[i] = 1;
        }
        benchmark::ClobberMemory();
        ::munmap(p, kBytes);
    }
    state.counters["MB"] = static_cast<double>(kBytes) / 1e6;
}

void cleanUp() {
    for (const std::int64_t n : {100000, 1000000}) {
        std::remove(fileFor(skelbench::crowdJoints(figuresFor(n))).c_str());
    }
}

void sizes(benchmark::internal::Benchmark* b) {
    b->Arg(100000)->Arg(1000000);
    b->Unit(benchmark::kMillisecond)->UseRealTime();
    skelbench::reportMinimum(b);
}

long peakRssBytes() {
    rusage r{};
    ::getrusage(RUSAGE_SELF, &r);
    return r.ru_maxrss * 1024L;  // Linux reports kilobytes.
}

// The peak resident memory one load of `file` adds to this fresh process.
int memory(const std::string& which, const char* file) {
    const long before = peakRssBytes();
    std::size_t joints = 0;
    if (which == "project") {
        SkeletalModel model;
        if (!model.loadSkeleton(file)) {
            std::cerr << "bench_load: " << file << " did not load\n";
            return 1;
        }
        joints = model.jointCount();
    } else {
        skelbench::TextbookModel model;
        model.loadSkeleton(file);
        model.computeTransforms();
        joints = model.m_joints.size();
    }
    const long added = peakRssBytes() - before;
    std::cout << "{\"joints\": " << joints << ", \"peak_rss_bytes_per_joint\": "
              << static_cast<double>(added) / static_cast<double>(joints) << "}\n";
    return 0;
}

}  // namespace

BENCHMARK(Project)->Apply(sizes);
BENCHMARK(Baseline)->Apply(sizes);
BENCHMARK(FirstTouch)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Apply(skelbench::reportMinimum);

int main(int argc, char** argv) {
    if (argc == 4 && std::string(argv[1]) == "--memory") {
        return memory(argv[2], argv[3]);
    }
    if (argc == 3 && std::string(argv[1]) == "--write") {
        std::ofstream(argv[2]) << skelbench::humanCrowd(figuresFor(1000000));
        return 0;
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    cleanUp();
    return 0;
}
