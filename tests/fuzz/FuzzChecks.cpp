#include "FuzzChecks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/DefaultSkeleton.h"
#include "skeleton/formats/Export.h"
#include "skeleton/formats/GltfFile.h"
#include "skeleton/formats/SkelFile.h"
#include "skeleton/model/SkeletalModel.h"
#include "skeleton/posing/Ik.h"
#include "skeleton/posing/Limits.h"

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

// SkelParser fed `text` in pieces, as a file is read, says what parseSkel
// says of the whole text.
void checkSkelPieces(std::string_view text) {
    skel::SkelData whole;
    skel::Diagnostic wholeDiag;
    const bool ok = skel::parseSkel(text, "fuzz.skel", whole, wholeDiag);
    const std::size_t size = text.empty() ? 1 : 1 + static_cast<unsigned char>(text.back()) % 64;
    skel::SkelParser parser("fuzz.skel");
    skel::SkelData pieces;
    skel::Diagnostic diag;
    bool fed = true;
    for (std::size_t at = 0; fed && at < text.size(); at += size) {
        fed = parser.feed(text.substr(at, size), diag);
    }
    FUZZ_CHECK((fed && parser.finish(pieces, diag)) == ok && diag.str() == wholeDiag.str(),
               "in pieces of %zu: '%s', whole: '%s'", size, diag.str().c_str(),
               wholeDiag.str().c_str());
    FUZZ_CHECK(!ok || (pieces.parents == whole.parents && pieces.offsets == whole.offsets &&
                       pieces.lines == whole.lines && pieces.depths == whole.depths),
               "in pieces of %zu: other records", size);
}

// PoseParser fed `text` in pieces says what parsePose says of the whole text.
void checkPosePieces(std::string_view text) {
    std::vector<std::string> names(13);
    std::vector<skel::PoseJoint> joints(13);
    for (std::size_t i = 0; i < joints.size(); ++i) {
        names[i] = "joint" + std::to_string(i);
        joints[i].name = names[i];
    }
    skel::Pose whole;
    skel::Diagnostic wholeDiag;
    const bool ok = skel::parsePose(text, "fuzz.pose", joints, whole, wholeDiag);
    const std::size_t size = text.empty() ? 1 : 1 + static_cast<unsigned char>(text.back()) % 64;
    skel::PoseParser parser("fuzz.pose", joints);
    skel::Pose pieces;
    skel::Diagnostic diag;
    bool fed = true;
    for (std::size_t at = 0; fed && at < text.size(); at += size) {
        fed = parser.feed(text.substr(at, size), diag);
    }
    FUZZ_CHECK((fed && parser.finish(pieces, diag)) == ok && diag.str() == wholeDiag.str(),
               "pose in pieces of %zu: '%s', whole: '%s'", size, diag.str().c_str(),
               wholeDiag.str().c_str());
    FUZZ_CHECK(!ok || pieces == whole, "pose in pieces of %zu: another pose", size);
}

}  // namespace

void checkSkelInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    checkSkelPieces(text);
    if (skel::isBvhText(text)) {
        // The loaders read it as BVH (it starts with HIERARCHY): BVH's properties.
        checkBvhInput(data, size);
        return;
    }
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
    checkPosePieces(text);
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

namespace {

// Lines as BVH counts them: LF, CRLF and a lone CR each end one.
std::size_t countBvhLines(std::string_view text) {
    std::size_t lines = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) {
            ++lines;
        }
    }
    return lines;
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool sameRecords(const skel::SkelData& a, const skel::Clip& ac, const skel::SkelData& b,
                 const skel::Clip& bc, bool compareLines) {
    return sameBytes(a.offsets, b.offsets) && a.parents == b.parents &&
           (!compareLines || a.lines == b.lines) && a.depths == b.depths && a.root == b.root &&
           a.maxDepth == b.maxDepth && a.names == b.names && a.channels == b.channels &&
           a.endSites == b.endSites && std::memcmp(&ac.frameTime, &bc.frameTime, 8) == 0 &&
           ac.frameCount == bc.frameCount && ac.channelCount == bc.channelCount &&
           sameBytes(ac.values, bc.values);
}

// Joint indices, depths, End Sites and the clip's sizes agree.
void checkBvhRecords(const skel::SkelData& d, const skel::Clip& c) {
    const std::size_t n = d.size();
    FUZZ_CHECK(n >= 1 && d.offsets.size() == n && d.lines.size() == n && d.depths.size() == n &&
                   d.names.size() == n && d.channels.size() == n && d.endSites.size() == n,
               "record sizes differ (%zu joints)", n);
    FUZZ_CHECK(d.root == 0 && d.parents[0] == -1 && d.depths[0] == 0 && !d.endSites[0], "bad root");
    int maxDepth = 0, channels = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const int p = d.parents[i];
        FUZZ_CHECK(i == 0 || (p >= 0 && static_cast<std::size_t>(p) < i), "parent %d of %zu", p, i);
        FUZZ_CHECK(i == 0 || (d.depths[i] == d.depths[p] + 1 && !d.endSites[p]),
                   "depth or End Site parent of %zu", i);
        FUZZ_CHECK(!d.endSites[i] || d.channels[i].count == 0, "End Site %zu with channels", i);
        FUZZ_CHECK(!d.names[i].empty(), "joint %zu has no name", i);
        FUZZ_CHECK(d.channels[i].count <= skel::kMaxChannels, "channel count of %zu", i);
        for (int k = 0; k < 3; ++k) {
            FUZZ_CHECK(
                std::isfinite(d.offsets[i][k]) && std::abs(d.offsets[i][k]) <= skel::kMaxCoordinate,
                "offset of %zu", i);
        }
        maxDepth = std::max(maxDepth, d.depths[i]);
        channels += d.channels[i].count;
    }
    FUZZ_CHECK(d.maxDepth == maxDepth && maxDepth <= skel::kMaxDepth, "maxDepth %d", d.maxDepth);
    FUZZ_CHECK(c.channelCount == channels, "channelCount %d for %d channels", c.channelCount,
               channels);
    FUZZ_CHECK(c.frameCount >= 0 && c.frameCount <= skel::kMaxFrames &&
                   c.values.size() == static_cast<std::size_t>(c.frameCount) *
                                          static_cast<std::size_t>(c.channelCount),
               "%zu values for %d frames", c.values.size(), c.frameCount);
    FUZZ_CHECK(std::isfinite(c.frameTime) && c.frameTime > 0.0, "frame time %g", c.frameTime);
    FUZZ_CHECK(
        std::all_of(c.values.begin(), c.values.end(), [](float v) { return std::isfinite(v); }),
        "a non-finite value");
}

// BvhParser fed `text` in pieces, as a file is read, says what parseBvh
// says of the whole text: the same records, warnings or message.
void checkBvhPieces(std::string_view text) {
    skel::SkelData whole, pieces;
    skel::Clip wholeClip, piecesClip;
    std::vector<std::string> wholeWarnings, piecesWarnings;
    skel::Diagnostic wholeDiag, diag;
    const bool ok = skel::parseBvh(text, "fuzz.bvh", whole, wholeClip, wholeDiag, &wholeWarnings);
    const std::size_t size = text.empty() ? 1 : 1 + static_cast<unsigned char>(text.back()) % 64;
    skel::BvhParser parser("fuzz.bvh", text.size());
    bool fed = true;
    for (std::size_t at = 0; fed && at < text.size(); at += size) {
        fed = parser.feed(text.substr(at, size), diag);
    }
    FUZZ_CHECK((fed && parser.finish(pieces, piecesClip, diag, &piecesWarnings)) == ok &&
                   (ok || diag.str() == wholeDiag.str()),
               "in pieces of %zu: '%s', whole: '%s'", size, diag.str().c_str(),
               wholeDiag.str().c_str());
    FUZZ_CHECK(!ok || (sameRecords(pieces, piecesClip, whole, wholeClip, true) &&
                       piecesWarnings == wholeWarnings),
               "in pieces of %zu: other records or warnings", size);
}

}  // namespace

void checkBvhInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    checkBvhPieces(text);
    // Outputs already holding a model, which a rejection must leave alone.
    static const std::string kBefore =
        "HIERARCHY\nROOT Hips\n{\nOFFSET 1 2 3\nCHANNELS 2 Zrotation Xposition\nEnd Site\n{\n"
        "OFFSET 0 1 0\n}\n}\nMOTION\nFrames: 2\nFrame Time: 0.5\n10 20\n30 40\n";
    skel::SkelData before, out;
    skel::Clip beforeClip, clip;
    skel::Diagnostic d;
    FUZZ_CHECK(skel::parseBvh(kBefore, "before.bvh", before, beforeClip, d), "%s", d.str().c_str());
    out = before;
    clip = beforeClip;
    std::vector<std::string> warnings{"kept"};

    if (!skel::parseBvh(text, "fuzz.bvh", out, clip, d, &warnings)) {
        FUZZ_CHECK(d.file == "fuzz.bvh" && !d.message.empty(), "%s", d.str().c_str());
        FUZZ_CHECK(
            d.line >= 1 && static_cast<std::size_t>(d.line) <= countBvhLines(text) && d.column >= 0,
            "line %d, column %d: %s", d.line, d.column, d.str().c_str());
        FUZZ_CHECK(sameRecords(out, clip, before, beforeClip, true) && warnings.size() == 1,
                   "a failed parse changed its outputs: %s", d.str().c_str());
        return;
    }
    FUZZ_CHECK(!warnings.empty() && warnings[0] == "kept", "warnings replaced");
    for (std::size_t i = 1; i < warnings.size(); ++i) {
        FUZZ_CHECK(warnings[i].rfind("fuzz.bvh:", 0) == 0 &&
                       warnings[i].find(": warning: ") != std::string::npos,
                   "warning '%s'", warnings[i].c_str());
    }
    checkBvhRecords(out, clip);

    const std::string written = skel::formatBvh(out, clip);
    skel::SkelData back;
    skel::Clip backClip;
    std::vector<std::string> backWarnings;
    FUZZ_CHECK(skel::parseBvh(written, "written.bvh", back, backClip, d, &backWarnings),
               "formatBvh wrote what parseBvh rejects: %s", d.str().c_str());
    FUZZ_CHECK(backWarnings.empty(), "%s", backWarnings[0].c_str());
    FUZZ_CHECK(sameRecords(out, clip, back, backClip, false),
               "formatBvh -> parseBvh changed the records");

    // Through the model: a rejected text leaves a loaded model as it was;
    // an accepted one has finite matrices in every frame (the first 64, to
    // stay fast), and convert -> load gives the same matrices.
    SkeletalModel model;
    FUZZ_CHECK(model.loadSkeletonFromText(kBefore, "before.bvh", &d), "%s", d.str().c_str());
    if (!model.loadSkeletonFromText(text, "fuzz.bvh", &d)) {
        return;  // A limit of the model's own (parseBvh accepted it); nothing changed.
    }
    skel::SkelData exported;
    skel::Clip exportedClip;
    skel::exportRecords(model, skel::ExportMotion::kAsLoaded, exported, exportedClip);
    SkeletalModel converted;
    FUZZ_CHECK(converted.loadSkeletonFromText(skel::formatBvh(exported, exportedClip),
                                              "converted.bvh", &d),
               "convert wrote what load rejects: %s", d.str().c_str());
    const int frames = std::min(model.clip().frameCount, 64);
    for (int f = 0; f < std::max(frames, 1); ++f) {
        if (frames > 0) {
            FUZZ_CHECK(model.setFrame(f) && converted.setFrame(f), "frame %d", f);
        }
        FUZZ_CHECK(finite(model.jointMatList) && finite(model.boneMatList),
                   "non-finite matrix in frame %d", f);
        FUZZ_CHECK(model.jointMatList == converted.jointMatList &&
                       model.boneMatList == converted.boneMatList,
                   "convert -> load changed frame %d", f);
    }
}

void checkGltfInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    skel::SkelData out;
    skel::Clip clip;
    out.names = {"kept"};
    clip.frameCount = 7;
    skel::Diagnostic d;
    // A folder that does not exist: URIs of files read nothing.
    if (!skel::parseGltf(bytes, "fuzz.gltf", "/nonexistent-fuzz-folder/", skel::GltfOptions{}, out,
                         clip, d)) {
        FUZZ_CHECK(d.file == "fuzz.gltf" && d.line == 0 && !d.message.empty(), "%s",
                   d.str().c_str());
        FUZZ_CHECK(out.names.size() == 1 && out.names[0] == "kept" && clip.frameCount == 7,
                   "a rejection changed the records: %s", d.str().c_str());
        return;
    }
    const std::size_t n = out.size();
    FUZZ_CHECK(n > 0 && out.names.size() == n && out.offsets.size() == n &&
                   out.channels.size() == n && out.root == 0,
               "inconsistent records for %zu joints", n);
    for (std::size_t j = 1; j < n; ++j) {
        FUZZ_CHECK(out.parents[j] >= 0 && static_cast<std::size_t>(out.parents[j]) < j,
                   "joint %zu's parent %d is not before it", j, out.parents[j]);
    }
    FUZZ_CHECK(clip.channelCount == static_cast<int>(6 * n) && clip.frameCount >= 1 &&
                   clip.values.size() == static_cast<std::size_t>(clip.frameCount) * 6 * n,
               "a clip of %d frames of %d channels for %zu joints", clip.frameCount,
               clip.channelCount, n);
    FUZZ_CHECK(std::all_of(clip.values.begin(), clip.values.end(),
                           [](float v) { return std::isfinite(v); }),
               "non-finite clip value");
    const double duration = clip.duration();
    SkeletalModel model;
    FUZZ_CHECK(model.loadSkeletonData(std::move(out), std::move(clip), "fuzz.gltf", &d), "%s",
               d.str().c_str());
    model.setTime(duration * 0.37);
    FUZZ_CHECK(finite(model.jointMatList) && finite(model.boneMatList), "non-finite matrix");
}

void checkLimitsInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    SkeletalModel model;
    FUZZ_CHECK(model.loadSkeletonFromText(skel::defaultSkeletonText(), "human.skel"), "default");
    std::vector<std::string> names;
    std::vector<skel::PoseJoint> joints;
    for (std::size_t i = 0; i < model.jointCount(); ++i) {
        names.push_back(model.joint(i).name);
    }
    for (std::size_t i = 0; i < model.jointCount(); ++i) {
        joints.push_back({names[i], model.joint(i).channels, model.joint(i).endSite});
    }
    skel::JointLimits limits;
    limits.min.assign(2, glm::vec3(7.0f));
    skel::Diagnostic d;
    if (!skel::parseLimits(text, "fuzz.limits", joints, limits, d)) {
        checkRejection(d, "fuzz.limits", text);
        // Every error names a line, and a column but for a line over the length limit.
        FUZZ_CHECK(d.line > 0 && (d.column > 0 || d.message.find("longer") != std::string::npos),
                   "no line and column: %s", d.str().c_str());
        FUZZ_CHECK(limits.min.size() == 2 && limits.max.empty() && limits.min[0] == glm::vec3(7.0f),
                   "a failed parse changed the limits: %s", d.str().c_str());
        return;
    }
    FUZZ_CHECK(limits.min.size() == model.jointCount() && limits.max.size() == model.jointCount(),
               "%zu limits for %zu joints", limits.min.size(), model.jointCount());
    for (std::size_t j = 0; j < limits.min.size(); ++j) {
        for (int a = 0; a < 3; ++a) {
            const float lo = limits.min[j][a], hi = limits.max[j][a];
            FUZZ_CHECK(lo <= hi, "joint %zu axis %d: [%g, %g]", j, a, lo, hi);
            FUZZ_CHECK((lo >= -360.0f && lo <= 360.0f) || lo == -INFINITY, "min %g", lo);
            FUZZ_CHECK((hi >= -360.0f && hi <= 360.0f) || hi == INFINITY, "max %g", hi);
        }
    }
    skel::IkOptions options;
    options.limits = &limits;
    skel::IkResult r;
    const std::vector<int> arm = skel::defaultIkChain(model, 10);
    FUZZ_CHECK(skel::solveIk(model, arm, glm::vec3(-0.3f, 0.4f, 0.2f), options, r), "solve");
    for (std::size_t k = 0; k + 1 < arm.size(); ++k) {
        const glm::vec3 a = r.pose.angles[arm[k]];
        FUZZ_CHECK(limits.clamp(arm[k], a) == a, "joint %d outside its limits", arm[k]);
    }
}

}  // namespace skelfuzz
