// Replays every fuzz seed and every input a fuzzer ever crashed on
// (tests/fuzz/regressions/) through the fuzz targets' checks, in the normal
// suite, with whatever compiler and sanitizers the build has. Each input is a
// test of its own, named after its file (Corpus/FuzzInput.Replay/bvh_seed_nan), and
// runs in a child process: a check that aborts fails that input's test, with
// what broke, and the other inputs still run.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "FuzzChecks.h"
#include "TestUtil.h"

namespace fs = std::filesystem;

namespace {

using Check = void (*)(const std::uint8_t*, std::size_t);

struct Folder {
    const char* kind;  // skel, pose, bvh, gltf or limits: the target, and the folder's name.
    const char* set;   // corpus or regressions.
    Check check;
    std::size_t minimum;  // Inputs the folder holds at least.
};

const Folder kFolders[] = {
    {"skel", "corpus", skelfuzz::checkSkelInput, 20},
    {"pose", "corpus", skelfuzz::checkPoseInput, 10},
    {"bvh", "corpus", skelfuzz::checkBvhInput, 20},
    {"gltf", "corpus", skelfuzz::checkGltfInput, 8},
    {"limits", "corpus", skelfuzz::checkLimitsInput, 10},
    {"skel", "regressions", skelfuzz::checkSkelInput, 1},
    {"pose", "regressions", skelfuzz::checkPoseInput, 1},
    {"bvh", "regressions", skelfuzz::checkBvhInput, 1},
    {"gltf", "regressions", skelfuzz::checkGltfInput, 1},
    {"limits", "regressions", skelfuzz::checkLimitsInput, 1},
};

const std::string kFuzzDir = SKELETON_FUZZ_DIR;

std::string folderPath(const Folder& f) {
    return kFuzzDir + "/" + f.set + "/" + f.kind;
}

struct Input {
    const Folder* folder;
    std::string path;
};

// Every regular file of one folder, sorted; none if the folder is missing
// (then the count test below fails).
std::vector<std::string> filesIn(const Folder& f) {
    std::vector<std::string> paths;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(folderPath(f), error)) {
        if (entry.is_regular_file()) {
            paths.push_back(entry.path().string());
        }
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

std::vector<Input> everyInput() {
    std::vector<Input> inputs;
    for (const Folder& f : kFolders) {
        for (const std::string& path : filesIn(f)) {
            inputs.push_back({&f, path});
        }
    }
    return inputs;
}

// What gtest prints for an input: its file under tests/fuzz/.
void PrintTo(const Input& in, std::ostream* os) {
    *os << in.folder->set << "/" << in.folder->kind << "/" << fs::path(in.path).filename().string();
}

// "bvh_seed_nan" for corpus/bvh/nan.bvh: letters and digits kept, the rest _.
std::string testName(const Input& in) {
    std::string name = std::string(in.folder->kind) + "_" +
                       (std::string(in.folder->set) == "corpus" ? "seed" : "regression") + "_" +
                       fs::path(in.path).stem().string();
    for (char& c : name) {
        c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    }
    return name;
}

}  // namespace

class FuzzInput : public ::testing::TestWithParam<Input> {};

TEST_P(FuzzInput, Replay) {
    const Input& in = GetParam();
    const std::string bytes = skeltest::readAll(in.path);
    const Check check = in.folder->check;
    // The checks abort on a broken property, so each runs in a child; it
    // exits 0 only when every property held.
    EXPECT_EXIT(
        {
            check(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
            std::exit(0);
        },
        ::testing::ExitedWithCode(0), "")
        << in.path;
}

INSTANTIATE_TEST_SUITE_P(Corpus, FuzzInput, ::testing::ValuesIn(everyInput()),
                         [](const ::testing::TestParamInfo<Input>& param) {
                             return testName(param.param);
                         });

TEST(FuzzCorpus, EachFolderHoldsItsInputs) {
    for (const Folder& f : kFolders) {
        EXPECT_GE(filesIn(f).size(), f.minimum) << folderPath(f);
    }
}

TEST(FuzzCorpus, EmptyInputs) {
    for (const Folder& f : kFolders) {
        if (std::string(f.set) != "corpus") {
            continue;  // The same check as a corpus folder's.
        }
        EXPECT_EXIT(
            {
                f.check(nullptr, 0);
                std::exit(0);
            },
            ::testing::ExitedWithCode(0), "")
            << f.kind;
    }
}
