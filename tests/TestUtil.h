// Helpers shared by the test programs.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "GeneratedBvh.h"

namespace skeltest {

inline std::string dataPath(const std::string& name) {
    return std::string(SKELETON_DATA_DIR) + "/" + name;
}

// A folder of the running test's own (ctest runs tests in parallel), made on
// first use inside the test build's tmp folder.
inline std::string tmpDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string dir =
        std::string(SKELETON_TEST_TMP) + "/" +
        (info ? std::string(info->test_suite_name()) + "." + info->name() : std::string("global"));
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::string tmpPath(const std::string& name) {
    return tmpDir() + "/" + name;
}

inline std::string writeTmp(const std::string& name, const std::string& contents) {
    const std::string path = tmpPath(name);
    std::ofstream(path, std::ios::binary) << contents;
    return path;
}

inline std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A BVH file the tests read: one committed in tests/data/bvh/ (its
// SOURCES.md says where each came from), or one of GeneratedBvh.h's, written
// afresh into the running test's tmp folder (so never one an older generator
// left there). Nothing outside the repository is read.
inline std::string bvhPath(const std::string& name) {
    if (!isGeneratedBvh(name)) {
        return std::string(SKELETON_BVH_DIR) + "/" + name;
    }
    return writeTmp(name, generatedBvhText(name));
}

// A glTF file of tests/data/gltf/ (SOURCES.md there says where each came from).
inline std::string gltfPath(const std::string& name) {
    return std::string(SKELETON_GLTF_DIR) + "/" + name;
}

// The names of every BVH file bvhPath knows: each .bvh in tests/data/bvh/
// (sorted), then the generated ones.
inline std::vector<std::string> everyBvhFile() {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(SKELETON_BVH_DIR)) {
        if (entry.path().extension() == ".bvh") {
            names.push_back(entry.path().filename().string());
        }
    }
    std::sort(names.begin(), names.end());
    names.push_back(kGeneratedBow);
    names.push_back(kGeneratedDance);
    return names;
}

inline ::testing::AssertionResult near(const glm::vec3& a, const glm::vec3& b, float tol) {
    const float d = std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
    if (d <= tol) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "(" << a.x << ", " << a.y << ", " << a.z << ") vs ("
                                         << b.x << ", " << b.y << ", " << b.z << "), off by " << d;
}

inline ::testing::AssertionResult near(const glm::mat4& a, const glm::mat4& b, float tol) {
    float d = 0.0f;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            d = std::max(d, std::abs(a[c][r] - b[c][r]));
        }
    }
    if (d <= tol) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "matrices differ by " << d;
}

inline bool allFinite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) {
                return false;
            }
        }
    }
    return true;
}

// Calls read(path) on a pipe that a writer fills with `start`, then with
// `more` for ever, until the reader closes its end; returns the bytes the
// writer got in by then. A reader that stops at an early error keeps it
// small; one that reads to the end would read to its size limit.
template <class Read>
std::size_t bytesWrittenToEndlessPipe(const std::string& start, const std::string& more,
                                      Read read) {
    int ends[2];
    EXPECT_EQ(::pipe(ends), 0);
    const auto oldHandler = std::signal(SIGPIPE, SIG_IGN);
    std::size_t written = 0;
    std::thread writer([w = ends[1], &start, &more, &written] {
        std::string block;
        while (block.size() < 65536) {
            block += more;
        }
        ssize_t n = ::write(w, start.data(), start.size());
        for (; n > 0; n = ::write(w, block.data(), block.size())) {
            written += static_cast<std::size_t>(n);
        }
        ::close(w);
    });
    read("/dev/fd/" + std::to_string(ends[0]));
    ::close(ends[0]);  // The writer's next write fails.
    writer.join();
    std::signal(SIGPIPE, oldHandler);
    return written;
}

}  // namespace skeltest
