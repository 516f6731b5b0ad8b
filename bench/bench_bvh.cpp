// BVH load: the project against a peer a C++ program would otherwise embed,
// and against a floor, on each file named on the command line.
//   Project/NAME  SkeletalModel::loadSkeleton: read, parse, validate, build
//                 the tree and compute the first frame's matrices
//   Assimp/NAME   Assimp::Importer::ReadFile(FILE, 0), as its users call it
//                 (no post-processing): read, parse, and build an aiScene, a
//                 node per joint and an animation with, per joint with
//                 channels and frame, a quaternion key, and a position key
//                 where the joint has position channels. A new Importer each
//                 time (about 0.1 ms of the figure): assimp 5.2's BVH reader
//                 keeps the joints of the last file it read, so a second
//                 ReadFile on one Importer fails.
//   Floor/NAME    read the file and std::from_chars every number once: what
//                 any reader of the text must do, with no tree and no checks
// three.js's BVHLoader is timed by bench/three_bvh.mjs under node.
// Modes outside Google Benchmark, run by bench/run.sh:
//   --write-clip CMU.bvh OUT.bvh  writes a 20,000-frame clip of CMU.bvh's rig
//   --memory FILE                 loads FILE once in this fresh process and
//                                 prints the peak resident memory it added,
//                                 what stays resident, and what its channel
//                                 values take as floats
// Usage: bench_bvh [benchmark flags] FILE...
#include <assimp/scene.h>
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#include <assimp/Importer.hpp>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "Stats.h"
#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/Files.h"
#include "skeleton/model/SkeletalModel.h"

namespace {

constexpr int kClipFrames = 20000;

std::string baseName(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

double fileMB(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? static_cast<double>(st.st_size) / 1e6 : 0.0;
}

void Project(benchmark::State& state, const std::string& path) {
    for (auto _ : state) {
        SkeletalModel model;
        if (!model.loadSkeleton(path.c_str())) {
            state.SkipWithError("load failed");
            break;
        }
        benchmark::DoNotOptimize(model.jointMatList.data());
    }
    state.counters["MB"] = fileMB(path);
}

void AssimpLoad(benchmark::State& state, const std::string& path) {
    for (auto _ : state) {
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path, 0);
        if (!scene || scene->mNumAnimations != 1) {
            state.SkipWithError(importer.GetErrorString());
            break;
        }
        benchmark::DoNotOptimize(scene->mAnimations[0]->mChannels);
    }
    state.counters["MB"] = fileMB(path);
}

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// Reads the whole file into a buffer of its size, left uninitialised.
bool readAll(const std::string& path, std::unique_ptr<char[]>& text, std::size_t& size) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat st {};
    if (fd < 0 || ::fstat(fd, &st) != 0) {
        return false;
    }
    size = static_cast<std::size_t>(st.st_size);
    text.reset(new char[size]);
    std::size_t got = 0;
    while (got < size) {
        const ssize_t n = ::read(fd, text.get() + got, size - got);
        if (n <= 0) {
            break;
        }
        got += static_cast<std::size_t>(n);
    }
    ::close(fd);
    return got == size;
}

void Floor(benchmark::State& state, const std::string& path) {
    std::int64_t numbers = 0;
    for (auto _ : state) {
        std::unique_ptr<char[]> text;
        std::size_t size = 0;
        if (!readAll(path, text, size)) {
            state.SkipWithError("read failed");
            break;
        }
        const char* p = text.get();
        const char* const end = p + size;
        float sum = 0.0f;
        numbers = 0;
        while (p < end) {
            while (p < end && isSpace(*p)) {
                ++p;
            }
            const char* const word = p;
            while (p < end && !isSpace(*p)) {
                ++p;
            }
            if (word < p && (*word == '-' || *word == '.' || (*word >= '0' && *word <= '9'))) {
                float v = 0.0f;
                std::from_chars(word, p, v);
                sum += v;
                ++numbers;
            }
        }
        benchmark::DoNotOptimize(sum);
    }
    state.counters["numbers"] = static_cast<double>(numbers);
}

// The CMU file's hierarchy, verbatim, and 20,000 frames of its motion: its
// 2,752 frames played forwards, backwards and forwards again, so the motion
// has no jumps, each value moved by up to +-0.005 (a fixed pseudo-random
// sequence) so that no frame repeats, written with 4 decimals as the file's
// own are.
int writeClip(const char* cmuPath, const char* outPath) {
    std::string text;
    skel::Diagnostic diag;
    skel::SkelData data;
    skel::Clip clip;
    if (!skel::readFile(cmuPath, skel::kMaxFileBytes, text, diag) ||
        !skel::parseBvh(text, cmuPath, data, clip, diag) || clip.frameCount < 2) {
        std::cerr << "bench_bvh: " << diag.str() << '\n';
        return 1;
    }
    const std::size_t motion = text.find("MOTION");
    std::string out = text.substr(0, motion);
    out += "MOTION\nFrames: " + std::to_string(kClipFrames) + "\nFrame Time: .0083333\n";
    std::uint32_t noise = 12345;
    const int period = 2 * (clip.frameCount - 1);
    char buf[32];
    for (int f = 0; f < kClipFrames; ++f) {
        const int phase = f % period;
        const float* row = clip.frame(phase < clip.frameCount ? phase : period - phase);
        for (int c = 0; c < clip.channelCount; ++c) {
            noise = noise * 1664525u + 1013904223u;
            const float jitter = static_cast<float>(noise >> 8) / 16777216.0f * 0.01f - 0.005f;
            const auto r =
                std::to_chars(buf, buf + sizeof buf, row[c] + jitter, std::chars_format::fixed, 4);
            if (c > 0) {
                out += ' ';
            }
            out.append(buf, r.ptr);
        }
        out += '\n';
    }
    std::ofstream(outPath, std::ios::binary) << out;
    return 0;
}

long peakRssBytes() {
    rusage r{};
    ::getrusage(RUSAGE_SELF, &r);
    return r.ru_maxrss * 1024L;  // Linux reports kilobytes.
}

long residentBytes() {
    long pages = 0, resident = 0;
    if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) {
            resident = 0;
        }
        std::fclose(f);
    }
    return resident * ::sysconf(_SC_PAGESIZE);
}

// Peak and kept resident memory of one load of `file`, against what its
// clip's values take as floats and its joints with their three matrices
// (world, bone, bone local).
int memory(const char* file) {
    const long peakBefore = peakRssBytes();
    const long residentBefore = residentBytes();
    SkeletalModel model;
    if (!model.loadSkeleton(file)) {
        std::cerr << "bench_bvh: " << file << " did not load\n";
        return 1;
    }
    const long peak = peakRssBytes() - peakBefore;
    const long kept = residentBytes() - residentBefore;
    const double values = static_cast<double>(model.clip().values.size() * sizeof(float));
    const double skeleton =
        static_cast<double>(model.jointCount() * (sizeof(Joint) + 3 * sizeof(glm::mat4)));
    std::cout << "{\"frames\": " << model.clip().frameCount
              << ", \"joints\": " << model.jointCount() << ", \"values_bytes\": " << values
              << ", \"skeleton_bytes\": " << skeleton << ", \"file_bytes\": " << fileMB(file) * 1e6
              << ", \"peak_rss_added_bytes\": " << peak << ", \"resident_added_bytes\": " << kept
              << "}\n";
    return 0;
}

void timing(benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMillisecond)->UseRealTime();
    skelbench::reportMinimum(b);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 4 && std::string(argv[1]) == "--write-clip") {
        return writeClip(argv[2], argv[3]);
    }
    if (argc == 3 && std::string(argv[1]) == "--memory") {
        return memory(argv[2]);
    }
    benchmark::Initialize(&argc, argv);
    if (argc < 2) {
        std::cerr << "usage: bench_bvh [benchmark flags] FILE.bvh...\n";
        return 2;
    }
    for (int i = 1; i < argc; ++i) {
        const std::string path = argv[i];
        const std::string name = baseName(path);
        timing(benchmark::RegisterBenchmark(("Project/" + name).c_str(), Project, path));
        timing(benchmark::RegisterBenchmark(("Assimp/" + name).c_str(), AssimpLoad, path));
        timing(benchmark::RegisterBenchmark(("Floor/" + name).c_str(), Floor, path));
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
