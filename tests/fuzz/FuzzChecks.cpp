#include "FuzzChecks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "skeleton/DefaultSkeleton.h"
#include "skeleton/SkeletalModel.h"

namespace skelfuzz {

namespace {

#define FUZZ_CHECK(cond, ...)                                                             \
    do {                                                                                  \
        if (!(cond)) {                                                                    \
            std::fprintf(stderr, "fuzz property violated: %s (%s:%d)\n", #cond, __FILE__, \
                         __LINE__);                                                       \
            std::fprintf(stderr, __VA_ARGS__);                                            \
            std::fprintf(stderr, "\n");                                                   \
            std::abort();                                                                 \
        }                                                                                 \
    } while (0)

bool finite(const std::vector<glm::mat4>& ms) {
    for (const glm::mat4& m : ms) {
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                if (!std::isfinite(m[c][r])) {
                    return false;
                }
            }
        }
    }
    return true;
}

// Joint lines counted the plain way, independently of the parser: lines
// that keep something other than blanks once the BOM and comments are gone.
std::size_t countJointLines(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") {
        text.remove_prefix(3);
    }
    std::size_t count = 0;
    while (!text.empty()) {
        const std::size_t end = std::min(text.find('\n'), text.size());
        std::string_view line = text.substr(0, end);
        line = line.substr(0, line.find('#'));
        if (line.find_first_not_of(" \t\r\v\f") != std::string_view::npos) {
            ++count;
        }
        text.remove_prefix(std::min(end + 1, text.size()));
    }
    return count;
}

std::size_t countLines(std::string_view text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
}

struct Snapshot {
    std::vector<glm::mat4> joints, bones;
    skel::Pose pose;
    std::string source;
    bool operator==(const Snapshot& o) const {
        return joints == o.joints && bones == o.bones && pose == o.pose && source == o.source;
    }
};

Snapshot snapshot(const SkeletalModel& m) {
    return {m.jointMatList, m.boneMatList, m.pose(), m.sourceName()};
}

void checkRejection(const skel::Diagnostic& d, std::string_view name, std::string_view text) {
    FUZZ_CHECK(d.file == name, "file '%s'", d.file.c_str());
    FUZZ_CHECK(!d.message.empty(), "empty message");
    FUZZ_CHECK(d.line >= 0 && static_cast<std::size_t>(d.line) <= countLines(text), "line %d",
               d.line);
    FUZZ_CHECK(d.str().rfind(std::string(name) + (d.line > 0 ? ":" : ": error: "), 0) == 0, "%s",
               d.str().c_str());
}

// A pose round trip: format, parse, compare.
void checkPoseRoundTrip(const SkeletalModel& m) {
    skel::Pose back;
    skel::Diagnostic d;
    FUZZ_CHECK(skel::parsePose(skel::formatPose(m.pose()), "round.pose", m.jointCount(), back, d),
               "%s", d.str().c_str());
    FUZZ_CHECK(back == m.pose(), "pose did not read back identically");
}

}  // namespace

void checkSkelInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    SkeletalModel model;
    FUZZ_CHECK(model.loadSkeletonFromText(skel::defaultSkeletonText(), "before.skel"), "default");
    model.setJointTransform(4, 10, 20, 30);
    const Snapshot before = snapshot(model);

    skel::Diagnostic d;
    if (!model.loadSkeletonFromText(text, "fuzz.skel", &d)) {
        checkRejection(d, "fuzz.skel", text);
        FUZZ_CHECK(snapshot(model) == before, "a failed load changed the model: %s",
                   d.str().c_str());
        return;
    }
    const std::size_t n = countJointLines(text);
    FUZZ_CHECK(model.jointCount() == n, "%zu joints for %zu joint lines", model.jointCount(), n);
    FUZZ_CHECK(model.jointMatList.size() == n, "jointMatList has %zu", model.jointMatList.size());
    FUZZ_CHECK(model.boneMatList.size() == n - 1, "boneMatList has %zu", model.boneMatList.size());
    FUZZ_CHECK(finite(model.jointMatList) && finite(model.boneMatList),
               "non-finite matrix at rest");

    // Pose a few joints with angles made from the input's bytes.
    for (std::size_t k = 0; k < 4 && k < size; ++k) {
        const int joint = static_cast<int>(data[k] % n);
        const float a = static_cast<float>(static_cast<std::int8_t>(data[size - 1 - k])) * 1.7f;
        FUZZ_CHECK(model.setJointTransform(joint, a, -a * 0.5f, a * 0.25f), "valid pose refused");
    }
    FUZZ_CHECK(finite(model.jointMatList) && finite(model.boneMatList), "non-finite matrix posed");
    checkPoseRoundTrip(model);
}

void checkPoseInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    SkeletalModel model;
    FUZZ_CHECK(model.loadSkeletonFromText(skel::defaultSkeletonText(), "human.skel"), "default");
    model.setJointTransform(9, 0, 0, -40);
    const Snapshot before = snapshot(model);

    skel::Diagnostic d;
    if (!model.loadPoseFromText(text, "fuzz.pose", &d)) {
        checkRejection(d, "fuzz.pose", text);
        FUZZ_CHECK(snapshot(model) == before, "a failed pose load changed the model: %s",
                   d.str().c_str());
        return;
    }
    FUZZ_CHECK(finite(model.jointMatList) && finite(model.boneMatList), "non-finite matrix");
    checkPoseRoundTrip(model);
}

}  // namespace skelfuzz
