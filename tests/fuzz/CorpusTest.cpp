// Replays every fuzz seed and every input a fuzzer ever crashed on
// (tests/fuzz/regressions/) through the fuzz targets' checks, in the normal
// suite, with whatever compiler and sanitizers the build has.
#include <filesystem>

#include "FuzzChecks.h"
#include "TestUtil.h"

namespace fs = std::filesystem;

namespace {

void replay(const std::string& folder, void (*check)(const std::uint8_t*, std::size_t),
            std::size_t minimum) {
    std::size_t count = 0;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (!entry.is_regular_file()) {
            continue;
        }
        SCOPED_TRACE(entry.path().string());
        const std::string bytes = skeltest::readAll(entry.path().string());
        check(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        ++count;
    }
    EXPECT_GE(count, minimum) << folder;
}

const std::string kFuzzDir = SKELETON_FUZZ_DIR;

}  // namespace

TEST(FuzzCorpus, SkelSeeds) {
    replay(kFuzzDir + "/corpus/skel", skelfuzz::checkSkelInput, 20);
}

TEST(FuzzCorpus, PoseSeeds) {
    replay(kFuzzDir + "/corpus/pose", skelfuzz::checkPoseInput, 10);
}

TEST(FuzzCorpus, SkelRegressions) {
    replay(kFuzzDir + "/regressions/skel", skelfuzz::checkSkelInput, 1);
}

TEST(FuzzCorpus, PoseRegressions) {
    replay(kFuzzDir + "/regressions/pose", skelfuzz::checkPoseInput, 1);
}

TEST(FuzzCorpus, BvhSeeds) {
    replay(kFuzzDir + "/corpus/bvh", skelfuzz::checkBvhInput, 20);
}

TEST(FuzzCorpus, BvhRegressions) {
    replay(kFuzzDir + "/regressions/bvh", skelfuzz::checkBvhInput, 1);
}

TEST(FuzzCorpus, EmptyInputs) {
    skelfuzz::checkSkelInput(nullptr, 0);
    skelfuzz::checkPoseInput(nullptr, 0);
    skelfuzz::checkBvhInput(nullptr, 0);
}
