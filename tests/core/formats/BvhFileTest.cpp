// The BVH format: every test file (tests/data/bvh/) loads as SOURCES.md says,
// everything read writes back bit for bit, each forgiving rule accepts what it
// should, and each strict rule rejects with the exact line, column and words.
#include "skeleton/formats/BvhFile.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <iterator>
#include <random>
#include <sstream>

#include "TestUtil.h"

using skel::Channel;
using skel::ChannelList;
using skel::Clip;
using skel::Diagnostic;
using skel::SkelData;

namespace {

struct Parsed {
    SkelData data;
    Clip clip;
    std::vector<std::string> warnings;
};

Parsed parseOk(const std::string& text, const std::string& name = "t.bvh") {
    Parsed p;
    Diagnostic d;
    EXPECT_TRUE(skel::parseBvh(text, name, p.data, p.clip, d, &p.warnings)) << d.str();
    return p;
}

// The rejection's full text, "t.bvh:LINE:COL: error: WHAT".
std::string parseError(const std::string& text) {
    SkelData data;
    Clip clip;
    Diagnostic d;
    EXPECT_FALSE(skel::parseBvh(text, "t.bvh", data, clip, d)) << "accepted:\n" << text;
    EXPECT_EQ(d.file, "t.bvh");
    return d.str();
}

// A three-joint skeleton (Hips, Spine, its End Site) with 9 channels, and a
// MOTION section made of `motion` (the text after line 15).
std::string small(const std::string& motion =
                      "Frames: 2\nFrame Time: 0.5\n"
                      "1 2 3 4 5 6 7 8 9\n"
                      "-1 -2 -3 -4 -5 -6 -7 -8 -9\n") {
    return "HIERARCHY\n"                                                                 // 1
           "ROOT Hips\n"                                                                 // 2
           "{\n"                                                                         // 3
           "  OFFSET 0 0 0\n"                                                            // 4
           "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"  // 5
           "  JOINT Spine\n"                                                             // 6
           "  {\n"                                                                       // 7
           "    OFFSET 0 1 0\n"                                                          // 8
           "    CHANNELS 3 Zrotation Xrotation Yrotation\n"                              // 9
           "    End Site\n"                                                              // 10
           "    {\n"                                                                     // 11
           "      OFFSET 0 2 0\n"                                                        // 12
           "    }\n"                                                                     // 13
           "  }\n"                                                                       // 14
           "}\n"                                                                         // 15
           "MOTION\n" +                                                                  // 16
           motion;
}

// A one-joint file whose ROOT block is `body` (lines 3 on), then `rest`.
std::string root(const std::string& body, const std::string& rest = "") {
    return "HIERARCHY\nROOT R\n{\n" + body + "}\n" + rest;
}

ChannelList channels(std::initializer_list<Channel> list) {
    ChannelList c;
    for (const Channel ch : list) {
        c.list[c.count++] = ch;
    }
    return c;
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0);
}

void expectSameRecords(const Parsed& a, const Parsed& b) {
    EXPECT_TRUE(sameBits(a.data.offsets, b.data.offsets));
    EXPECT_EQ(a.data.parents, b.data.parents);
    EXPECT_EQ(a.data.depths, b.data.depths);
    EXPECT_EQ(a.data.root, b.data.root);
    EXPECT_EQ(a.data.maxDepth, b.data.maxDepth);
    EXPECT_EQ(a.data.names, b.data.names);
    EXPECT_EQ(a.data.channels, b.data.channels);
    EXPECT_EQ(a.data.endSites, b.data.endSites);
    EXPECT_EQ(a.clip.frameCount, b.clip.frameCount);
    EXPECT_EQ(a.clip.channelCount, b.clip.channelCount);
    EXPECT_EQ(std::memcmp(&a.clip.frameTime, &b.clip.frameTime, sizeof(double)), 0)
        << a.clip.frameTime << " vs " << b.clip.frameTime;
    EXPECT_TRUE(sameBits(a.clip.values, b.clip.values));
}

// ---------------------------------------------------------------------------
// The real files

struct RealFile {
    const char* name;
    int joints;  // ROOT and JOINT blocks.
    int endSites;
    int channels;
    int frames;
    double frameTime;
    const char* rootOrder;   // The root's rotation order.
    const char* otherOrder;  // Every other joint's.
};

const RealFile kRealFiles[] = {
    {"cmu_01_01_zyx.bvh", 31, 7, 96, 2752, .0083333, "ZYX", "ZYX"},
    {"pfnn_rest_crlf_zyx.bvh", 31, 7, 96, 60, 0.0333333, "ZYX", "ZYX"},
    {"mocapbank_crlf_zxy.bvh", 19, 5, 60, 455, 0.033333, "ZXY", "ZXY"},
    {"mixamo_colon_names_zyx.bvh", 55, 15, 168, 69, 0.0333333, "ZYX", "ZYX"},
    {"walk01_zxy.bvh", 19, 5, 60, 101, 0.0416667, "ZXY", "ZXY"},
    {skeltest::kGeneratedBow, 22, 5, 132, 128, 0.0333333, "ZXY", "ZXY"},
    {skeltest::kGeneratedDance, 22, 5, 132, 1901, 0.0333333, "ZXY", "ZXY"},
    {"pymo_walk_xyz_rootoffset.bvh", 23, 7, 72, 1064, 0.008333, "XYZ", "XYZ"},
    {"sinusoidal_tiny_xyz.bvh", 4, 0, 15, 120, 0.016666666666666666, "XYZ", "XYZ"},
};

std::string readBvh(const std::string& name) {
    const std::string text = skeltest::readAll(skeltest::bvhPath(name));
    EXPECT_FALSE(text.empty()) << skeltest::bvhPath(name) << " is missing or empty";
    return text;
}

// The last line of the text that holds something, split the plain way.
std::vector<float> lastRow(const std::string& text) {
    std::size_t end = text.find_last_not_of(" \t\r\n");
    const std::size_t start = text.find_last_of("\r\n", end) + 1;
    std::istringstream in(text.substr(start, end + 1 - start));
    std::vector<float> row;
    for (std::string field; in >> field;) {
        row.push_back(std::strtof(field.c_str(), nullptr));
    }
    return row;
}

}  // namespace

// Every file in tests/data/bvh/ has its row in SOURCES.md's table (origin,
// a 40-digit commit, a blob id, a licence), and every row names a file there.
TEST(BvhFile, EveryCommittedFileHasItsSourcesRow) {
    namespace fs = std::filesystem;
    const std::string dir = SKELETON_BVH_DIR;
    std::istringstream sources(skeltest::readAll(dir + "/SOURCES.md"));
    std::vector<std::string> rows;
    for (std::string line; std::getline(sources, line);) {
        std::vector<std::string> cells;  // Between the bars, trimmed.
        for (std::size_t at = line.find('|'); at != std::string::npos;) {
            const std::size_t next = line.find('|', at + 1);
            if (next == std::string::npos) {
                break;
            }
            const std::string cell = line.substr(at + 1, next - at - 1);
            const std::size_t first = cell.find_first_not_of(' ');
            cells.push_back(first == std::string::npos
                                ? ""
                                : cell.substr(first, cell.find_last_not_of(' ') + 1 - first));
            at = next;
        }
        const auto hex = [](const std::string& t) {
            return t.find_first_not_of("0123456789abcdef") == std::string::npos;
        };
        if (cells.size() == 5 && cells[2].size() == 40 && hex(cells[2])) {
            EXPECT_TRUE(cells[3].size() >= 8 && hex(cells[3])) << line;
            EXPECT_FALSE(cells[4].empty()) << line;
            EXPECT_TRUE(fs::is_regular_file(dir + "/" + cells[0])) << line;
            rows.push_back(cells[0]);
        }
    }
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name != "SOURCES.md" && name[0] != '.') {
            ++files;
            EXPECT_EQ(std::count(rows.begin(), rows.end(), name), 1) << name;
        }
    }
    EXPECT_EQ(rows.size(), files);
    EXPECT_GE(files, 8u);
}

TEST(BvhFile, EveryRealFileLoadsAsSourcesMdSays) {
    for (const RealFile& f : kRealFiles) {
        SCOPED_TRACE(f.name);
        const std::string text = readBvh(f.name);
        EXPECT_TRUE(skel::isBvhText(text));
        const Parsed p = parseOk(text, f.name);
        const SkelData& d = p.data;
        const std::size_t n = d.size();
        ASSERT_EQ(n, static_cast<std::size_t>(f.joints + f.endSites));
        EXPECT_EQ(d.offsets.size(), n);
        EXPECT_EQ(d.lines.size(), n);
        EXPECT_EQ(d.depths.size(), n);
        EXPECT_EQ(d.names.size(), n);
        EXPECT_EQ(d.channels.size(), n);
        ASSERT_EQ(d.endSites.size(), n);
        EXPECT_EQ(std::count(d.endSites.begin(), d.endSites.end(), 1), f.endSites);
        EXPECT_EQ(d.root, 0);
        EXPECT_EQ(d.parents[0], -1);
        int channelSum = 0, maxDepth = 0;
        for (std::size_t i = 0; i < n; ++i) {
            channelSum += d.channels[i].count;
            maxDepth = std::max(maxDepth, d.depths[i]);
            if (i > 0) {
                ASSERT_GE(d.parents[i], 0);
                ASSERT_LT(d.parents[i], static_cast<int>(i));  // Pre-order: parents first.
                EXPECT_EQ(d.depths[i], d.depths[d.parents[i]] + 1);
                EXPECT_GT(d.lines[i], d.lines[i - 1]);
                EXPECT_EQ(d.endSites[d.parents[i]], 0);
                if (!d.endSites[i]) {
                    EXPECT_EQ(d.channels[i].rotationOrder(), f.otherOrder) << d.names[i];
                }
            }
            if (d.endSites[i]) {
                EXPECT_EQ(d.channels[i].count, 0);
                EXPECT_EQ(d.names[i], d.names[d.parents[i]] + "_End");
            }
        }
        EXPECT_EQ(d.channels[0].rotationOrder(), f.rootOrder);
        EXPECT_EQ(d.maxDepth, maxDepth);
        EXPECT_EQ(channelSum, f.channels);
        EXPECT_EQ(p.clip.channelCount, f.channels);
        EXPECT_EQ(p.clip.frameCount, f.frames);
        EXPECT_EQ(p.clip.frameTime, f.frameTime);
        EXPECT_EQ(p.clip.values.size(), static_cast<std::size_t>(f.frames) * f.channels);
        EXPECT_TRUE(p.warnings.empty()) << p.warnings.front();
        // The last row is read, with or without a final newline.
        const std::vector<float> last = lastRow(text);
        ASSERT_EQ(last.size(), static_cast<std::size_t>(f.channels));
        EXPECT_TRUE(std::equal(last.begin(), last.end(), p.clip.frame(f.frames - 1)));
    }
}

TEST(BvhFile, RealFilesDetails) {
    const Parsed cmu = parseOk(readBvh("cmu_01_01_zyx.bvh"));
    EXPECT_EQ(cmu.data.names[0], "Hips");
    EXPECT_EQ(cmu.data.lines[0], 2);
    EXPECT_EQ(cmu.data.lines[6], 26);  // The first End Site.
    EXPECT_EQ(cmu.data.names[6], "LeftToeBase_End");
    EXPECT_EQ(cmu.data.channels[0],
              channels({Channel::kXposition, Channel::kYposition, Channel::kZposition,
                        Channel::kZrotation, Channel::kYrotation, Channel::kXrotation}));

    const Parsed mixamo = parseOk(readBvh("mixamo_colon_names_zyx.bvh"));
    EXPECT_EQ(mixamo.data.names[0], "mixamorig:Hips");
    EXPECT_NE(std::find(mixamo.data.names.begin(), mixamo.data.names.end(), "mixamorig:LeftHand"),
              mixamo.data.names.end());

    // Positions replace OFFSET: walk01's root OFFSET is its Yposition.
    const Parsed walk = parseOk(readBvh("walk01_zxy.bvh"));
    EXPECT_EQ(walk.data.offsets[0], glm::vec3(0, 103.511f, 0));

    // The stand-in for Bandai-Namco's bow has their traits: the hips' OFFSET
    // far from their position channels, and a rest pose lying along x.
    const Parsed bow = parseOk(readBvh(skeltest::kGeneratedBow));
    EXPECT_EQ(bow.data.names[0], "joint_Root");
    EXPECT_EQ(bow.data.names[1], "Hips");
    EXPECT_EQ(bow.data.offsets[1], glm::vec3(0.85f, 93.98f, -452.2f));
    const float* hips = bow.clip.frame(0) + 6;
    EXPECT_GT(glm::distance(bow.data.offsets[1], glm::vec3(hips[0], hips[1], hips[2])), 400.0f);
    std::vector<glm::vec3> rest(bow.data.size(), glm::vec3(0.0f));  // From the hips.
    glm::vec3 lo(0.0f), hi(0.0f);
    for (std::size_t i = 2; i < bow.data.size(); ++i) {
        rest[i] = rest[bow.data.parents[i]] + bow.data.offsets[i];
        lo = glm::min(lo, rest[i]);
        hi = glm::max(hi, rest[i]);
    }
    EXPECT_GT(hi.x - lo.x, 5 * std::max(hi.y - lo.y, hi.z - lo.z));

    const Parsed pymo = parseOk(readBvh("pymo_walk_xyz_rootoffset.bvh"));
    EXPECT_EQ(pymo.data.offsets[0], glm::vec3(11.2666f, 35.4190f, -54.3259f));

    // Leaf joints without an End Site stay plain joints.
    const Parsed sine = parseOk(readBvh("sinusoidal_tiny_xyz.bvh"));
    EXPECT_EQ(sine.data.parents, (std::vector<int>{-1, 0, 1, 2}));
    EXPECT_EQ(sine.clip.frame(0)[9], -90.0f);
    EXPECT_EQ(sine.clip.frame(119)[9], -61.0f);

    // CRLF, and the rest pose of pfnn in metres.
    const Parsed pfnn = parseOk(readBvh("pfnn_rest_crlf_zyx.bvh"));
    EXPECT_EQ(pfnn.data.lines[6], 26);
}

TEST(BvhFile, TheLargeCmuFileParsesInAFewMilliseconds) {
    const std::string text = readBvh("cmu_01_01_zyx.bvh");
    SkelData d;
    Clip c;
    Diagnostic diag;
    // The best of a few runs, so a busy machine does not fail the test; the
    // bound is loose (a sanitizer build is many times slower than release).
    double best = 1e9;
    for (int run = 0; run < 3; ++run) {
        const auto start = std::chrono::steady_clock::now();
        ASSERT_TRUE(skel::parseBvh(text, "cmu.bvh", d, c, diag)) << diag.str();
        best = std::min(best, std::chrono::duration<double, std::milli>(
                                  std::chrono::steady_clock::now() - start)
                                  .count());
    }
    RecordProperty("best_ms", std::to_string(best));
    EXPECT_LT(best, 500.0);
}

TEST(BvhFile, EveryRealFileRoundTripsBitForBit) {
    for (const RealFile& f : kRealFiles) {
        SCOPED_TRACE(f.name);
        const Parsed a = parseOk(readBvh(f.name));
        const std::string written = skel::formatBvh(a.data, a.clip);
        const Parsed b = parseOk(written, "written.bvh");
        expectSameRecords(a, b);
        EXPECT_TRUE(b.warnings.empty());
        // Writing is a fixed point.
        EXPECT_EQ(skel::formatBvh(b.data, b.clip), written);
    }
}

// ---------------------------------------------------------------------------
// The writer

TEST(BvhFile, WritesTabIndentedBlocksEndSitesAndShortestNumbers) {
    const Parsed p = parseOk(small("Frames: 1\nFrame Time: 0.1\n0.1 2 -0 1e-7 5 6 7 8 1e+30\n"));
    EXPECT_EQ(skel::formatBvh(p.data, p.clip),
              "HIERARCHY\n"
              "ROOT Hips\n"
              "{\n"
              "\tOFFSET 0 0 0\n"
              "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
              "\tJOINT Spine\n"
              "\t{\n"
              "\t\tOFFSET 0 1 0\n"
              "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
              "\t\tEnd Site\n"
              "\t\t{\n"
              "\t\t\tOFFSET 0 2 0\n"
              "\t\t}\n"
              "\t}\n"
              "}\n"
              "MOTION\n"
              "Frames: 1\n"
              "Frame Time: 0.1\n"
              "0.1 2 -0 1e-07 5 6 7 8 1e+30\n");
}

TEST(BvhFile, WritesANamedEndSiteAndAJointWithoutChannels) {
    const Parsed p =
        parseOk(root("OFFSET 1 2 3\nJOINT J\n{\nOFFSET 0 0 0\nEnd Site Tip\n{\n"
                     "OFFSET 0 0 1\n}\n}\n"));
    const std::string s = skel::formatBvh(p.data, p.clip);
    EXPECT_NE(s.find("\t\tEnd Site Tip\n"), std::string::npos) << s;
    EXPECT_NE(s.find("\tJOINT J\n\t{\n\t\tOFFSET 0 0 0\n\t\tCHANNELS 0\n"), std::string::npos) << s;
    EXPECT_NE(s.find("MOTION\nFrames: 0\nFrame Time: 0.03333333333333333\n"), std::string::npos)
        << s;
    expectSameRecords(p, parseOk(s));
}

TEST(BvhFile, WritesASkelModelInDepthFirstOrderWithItsValues) {
    // A .skel model whose root is not first: joint 1 is the root, 0 and 2 its
    // children. The caller filled names and channels.
    SkelData d;
    d.offsets = {glm::vec3(1, 0, 0), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0)};
    d.parents = {1, -1, 1};
    d.lines = {1, 2, 3};
    d.depths = {1, 0, 1};
    d.root = 1;
    d.maxDepth = 1;
    d.names = {"a", "root", "b"};
    const ChannelList zyx = skel::skelChannels();
    d.channels = {zyx, zyx, zyx};
    Clip c;
    c.frameCount = 1;
    c.channelCount = 9;
    c.values = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    const Parsed p = parseOk(skel::formatBvh(d, c));
    EXPECT_EQ(p.data.names, (std::vector<std::string>{"root", "a", "b"}));
    EXPECT_EQ(p.data.parents, (std::vector<int>{-1, 0, 0}));
    EXPECT_EQ(p.data.offsets[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(p.clip.values, (std::vector<float>{4, 5, 6, 1, 2, 3, 7, 8, 9}));

    // Without names, joints are joint0, joint1, ...; without channels, none.
    d.names.clear();
    d.channels.clear();
    const Parsed bare = parseOk(skel::formatBvh(d, Clip{}));
    EXPECT_EQ(bare.data.names, (std::vector<std::string>{"joint1", "joint0", "joint2"}));
    EXPECT_EQ(bare.clip.channelCount, 0);
}

TEST(BvhFile, AClipThatDoesNotMatchIsWrittenAsFramesZero) {
    Parsed p = parseOk(small());
    p.clip.values.pop_back();
    const Parsed back = parseOk(skel::formatBvh(p.data, p.clip));
    EXPECT_EQ(back.clip.frameCount, 0);
    EXPECT_EQ(back.clip.channelCount, 9);
}

namespace {

// A random finite float from random bits: any exponent, subnormals, -0.
float randomFloat(std::mt19937& rng, float limit) {
    for (;;) {
        const auto bits = static_cast<std::uint32_t>(rng());
        float v;
        std::memcpy(&v, &bits, sizeof v);
        if (std::isfinite(v) && std::abs(v) <= limit) {
            return v;
        }
    }
}

std::string randomName(std::mt19937& rng) {
    static const char* const kParts[] = {"Hips", "mixamorig:Spine", "L.Arm",  "r-leg", "Left Hand",
                                         "x",    "Joint_07",        "a:b.c-d"};
    std::string s = kParts[rng() % 8];
    if (rng() % 3 == 0) {
        s += std::string(" ") + kParts[rng() % 8];
    }
    return s;
}

}  // namespace

TEST(BvhFile, RandomSkeletonsAndClipsRoundTripBitForBit) {
    std::mt19937 rng(29);
    for (int trial = 0; trial < 200; ++trial) {
        SCOPED_TRACE(trial);
        SkelData d;
        const int n = 1 + static_cast<int>(rng() % 40);
        int channelSum = 0;
        for (int j = 0; j < n; ++j) {
            // Pre-order: a parent is any joint on the path from the root to
            // the joint written last, and not an End Site.
            int parent = -1;
            if (j > 0) {
                std::vector<int> path;
                for (int a = j - 1; a >= 0; a = d.parents[a]) {
                    if (!d.endSites[a]) {
                        path.push_back(a);
                    }
                }
                if (path.empty()) {
                    break;  // Every open joint is an End Site: the tree is done.
                }
                parent = path[rng() % path.size()];
            }
            const bool endSite = j > 0 && rng() % 4 == 0;
            d.parents.push_back(parent);
            d.depths.push_back(parent < 0 ? 0 : d.depths[parent] + 1);
            d.maxDepth = std::max(d.maxDepth, d.depths.back());
            d.offsets.emplace_back(randomFloat(rng, skel::kMaxCoordinate),
                                   randomFloat(rng, skel::kMaxCoordinate),
                                   randomFloat(rng, skel::kMaxCoordinate));
            d.endSites.push_back(endSite ? 1 : 0);
            d.names.push_back(endSite && rng() % 2 ? d.names[parent] + "_End" : randomName(rng));
            ChannelList list;
            if (!endSite) {
                std::array<int, 6> all{0, 1, 2, 3, 4, 5};
                std::shuffle(all.begin(), all.end(), rng);
                list.count = static_cast<std::uint8_t>(rng() % 7);
                for (int k = 0; k < list.count; ++k) {
                    list.list[k] = static_cast<Channel>(all[k]);
                }
            }
            d.channels.push_back(list);
            channelSum += list.count;
        }
        d.root = 0;
        Clip c;
        c.frameCount = static_cast<int>(rng() % 5);
        c.channelCount = channelSum;
        c.frameTime = rng() % 2 ? 1.0 / static_cast<double>(1 + rng() % 120)
                                : std::ldexp(1.0 + static_cast<double>(rng()), -40);
        for (int f = 0; f < c.frameCount; ++f) {
            for (std::size_t j = 0; j < d.size(); ++j) {
                for (const Channel ch : d.channels[j]) {
                    c.values.push_back(randomFloat(rng, skel::isRotation(ch)
                                                            ? std::numeric_limits<float>::max()
                                                            : skel::kMaxCoordinate));
                }
            }
        }
        const std::string written = skel::formatBvh(d, c);
        const Parsed p = parseOk(written);
        expectSameRecords({d, c, {}}, p);
        if (::testing::Test::HasFailure()) {
            ADD_FAILURE() << written;
            break;
        }
    }
}

// ---------------------------------------------------------------------------
// Forgiving where real files differ

TEST(BvhFile, ReadsTheSmallFile) {
    const Parsed p = parseOk(small());
    EXPECT_EQ(p.data.names, (std::vector<std::string>{"Hips", "Spine", "Spine_End"}));
    EXPECT_EQ(p.data.parents, (std::vector<int>{-1, 0, 1}));
    EXPECT_EQ(p.data.depths, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(p.data.lines, (std::vector<int>{2, 6, 10}));
    EXPECT_EQ(p.data.endSites, (std::vector<std::uint8_t>{0, 0, 1}));
    EXPECT_EQ(p.data.maxDepth, 2);
    EXPECT_EQ(p.data.offsets[2], glm::vec3(0, 2, 0));
    EXPECT_EQ(p.data.channels[1],
              channels({Channel::kZrotation, Channel::kXrotation, Channel::kYrotation}));
    EXPECT_EQ(p.clip.frameCount, 2);
    EXPECT_EQ(p.clip.channelCount, 9);
    EXPECT_EQ(p.clip.frameTime, 0.5);
    EXPECT_EQ(p.clip.values,
              (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, 9, -1, -2, -3, -4, -5, -6, -7, -8, -9}));
    EXPECT_TRUE(p.warnings.empty());
}

TEST(BvhFile, KeywordsInAnyCase) {
    const Parsed p = parseOk(
        "hierarchy\nroot A\n{\noffset 0 0 0\nchannels 2 XROTATION yRotation\n"
        "end site\n{\nOffset 0 1 0\n}\n}\nmotion\nFRAMES: 1\nframe time: 1\n3 4\n");
    EXPECT_EQ(p.data.size(), 2u);
    EXPECT_EQ(p.data.channels[0], channels({Channel::kXrotation, Channel::kYrotation}));
    EXPECT_EQ(p.clip.values, (std::vector<float>{3, 4}));
}

TEST(BvhFile, AnyLineEndTabsBomAndBlankLinesFirst) {
    const Parsed lf = parseOk(small());
    std::string crlf, cr;
    for (const char c : small()) {
        crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        cr += c == '\n' ? '\r' : c;
    }
    std::string tabs = small();
    std::replace(tabs.begin(), tabs.end(), ' ', '\t');
    for (const std::string& text :
         {crlf, cr, tabs, "\xEF\xBB\xBF" + small(), "\n\r\n  \t\n" + small()}) {
        const Parsed p = parseOk(text);
        expectSameRecords(lf, p);
    }
    // Lines are counted the same whatever ends them.
    EXPECT_EQ(parseOk(cr).data.lines, (std::vector<int>{2, 6, 10}));
    EXPECT_EQ(parseOk(crlf).data.lines, (std::vector<int>{2, 6, 10}));
}

TEST(BvhFile, BraceOnTheJointLineAndANameAfterEndSite) {
    const Parsed p = parseOk(
        "HIERARCHY\nROOT Hips {\nOFFSET 0 0 0\nJOINT Spine\t{\nOFFSET 0 0 0\n}\n"
        "JOINT Arm {\nOFFSET 0 0 0\nEnd Site  Arm tip  {\nOFFSET 0 0 0\n}\n}\n}\n");
    EXPECT_EQ(p.data.names, (std::vector<std::string>{"Hips", "Spine", "Arm", "Arm tip"}));
}

TEST(BvhFile, NamesWithSpacesColonsDotsAndDashes) {
    const Parsed p = parseOk(
        "HIERARCHY\nROOT mixamorig:Hips\n{\nOFFSET 0 0 0\nJOINT  Left \t Up  Leg \n{\n"
        "OFFSET 0 0 0\n}\nJOINT Bip01.R-Foot_2\n{\nOFFSET 0 0 0\n}\n}\n");
    EXPECT_EQ(p.data.names,
              (std::vector<std::string>{"mixamorig:Hips", "Left Up Leg", "Bip01.R-Foot_2"}));
}

TEST(BvhFile, NumbersInAnyCFloatSyntax) {
    const Parsed p =
        parseOk(root("OFFSET +1 .5 1.\nCHANNELS 6 Xrotation Yrotation Zrotation "
                     "Xposition Yposition Zposition\n",
                     "MOTION\nFrames: 1\nFrame Time: .0083333\n"
                     "1e-007 -2.5E+2 +.25 -0 1e-50 00012\n"));
    EXPECT_EQ(p.data.offsets[0], glm::vec3(1, 0.5f, 1));
    EXPECT_EQ(p.clip.frameTime, 0.0083333);
    const std::vector<float> expected{1e-7f, -250.0f, 0.25f, -0.0f, 0.0f, 12.0f};
    EXPECT_EQ(p.clip.values, expected);
    EXPECT_TRUE(std::signbit(p.clip.values[3]));
}

TEST(BvhFile, NoFinalNewline) {
    std::string text = small();
    text.pop_back();
    EXPECT_EQ(parseOk(text).clip.values.back(), -9.0f);
    EXPECT_EQ(parseOk(root("OFFSET 0 0 0\n")).data.size(), 1u);
    EXPECT_EQ(parseOk("HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\n}").data.size(), 1u);
}

TEST(BvhFile, FrameTimeZeroIsAThirtiethWithAWarning) {
    const Parsed p = parseOk(small("Frames: 1\nFrame Time: 0\n1 2 3 4 5 6 7 8 9\n"));
    EXPECT_EQ(p.clip.frameTime, 1.0 / 30.0);
    EXPECT_EQ(p.warnings, (std::vector<std::string>{"t.bvh:18: warning: Frame Time is 0; using "
                                                    "1/30 s"}));
}

TEST(BvhFile, FramesZeroOrNoMotionIsASkeletonAtRest) {
    for (const std::string& text :
         {small("Frames: 0\nFrame Time: 0.25\n"), small("Frames: 0\nFrame Time: 0.25")}) {
        const Parsed p = parseOk(text);
        EXPECT_EQ(p.clip.frameCount, 0);
        EXPECT_EQ(p.clip.channelCount, 9);
        EXPECT_TRUE(p.clip.values.empty());
        EXPECT_EQ(p.clip.frameTime, 0.25);
    }
    std::string noMotion = small();
    noMotion.resize(noMotion.find("MOTION"));
    const Parsed rest = parseOk(noMotion);
    EXPECT_EQ(rest.data.size(), 3u);
    EXPECT_EQ(rest.clip.frameCount, 0);
    EXPECT_EQ(rest.clip.channelCount, 9);
    EXPECT_EQ(rest.clip.frameTime, 1.0 / 30.0);
}

TEST(BvhFile, BlankLinesBetweenAndAfterRows) {
    const Parsed p =
        parseOk(small("Frames: 2\nFrame Time: 0.5\n\n1 2 3 4 5 6 7 8 9\n \t\n"
                      "1 2 3 4 5 6 7 8 9 \n\n\r\n  \n"));
    EXPECT_EQ(p.clip.frameCount, 2);
    EXPECT_TRUE(p.warnings.empty());
}

TEST(BvhFile, FramesAndFrameTimeLabelsWithOrWithoutBlanks) {
    for (const std::string labels :
         {"Frames:\t2\nFrame Time:\t0.5\n", "Frames:2\nFrame Time:0.5\n",
          "Frames : 2\nFrame  Time : 0.5\n", "  Frames: 2  \n\tFrame Time: 0.5\t\n"}) {
        const Parsed p = parseOk(small(labels + "1 2 3 4 5 6 7 8 9\n-1 -2 -3 -4 -5 -6 -7 -8 -9\n"));
        EXPECT_EQ(p.clip.frameCount, 2) << labels;
        EXPECT_EQ(p.clip.frameTime, 0.5) << labels;
    }
}

TEST(BvhFile, RowsAfterTheCountAreIgnoredWithAWarning) {
    // Decided: exporters write off-by-one counts, and three.js's loader
    // reads `Frames:` rows too; the extra lines are not read at all.
    const Parsed p =
        parseOk(small("Frames: 1\nFrame Time: 0.5\n1 2 3 4 5 6 7 8 9\n"
                      "-1 -2 -3 -4 -5 -6 -7 -8 -9\n\nnot even numbers\n"));
    EXPECT_EQ(p.clip.frameCount, 1);
    EXPECT_EQ(p.clip.values.size(), 9u);
    EXPECT_EQ(p.warnings, (std::vector<std::string>{"t.bvh:20: warning: 2 lines after the 1 row "
                                                    "that Frames: says are ignored"}));
}

TEST(BvhFile, CountsMayHaveAPlusSign) {
    const Parsed p = parseOk(
        root("OFFSET 0 0 0\nCHANNELS +1 Xrotation\n", "MOTION\nFrames: +1\nFrame Time: +1\n+5\n"));
    EXPECT_EQ(p.clip.values, (std::vector<float>{5}));
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  CHANNELS +-1\n")),
              "t.bvh:5:12: error: expected the number of channels (0 to 6) after CHANNELS, found "
              "'+-1'");
}

TEST(BvhFile, LeafJointsAndJointsWithoutChannels) {
    const Parsed p = parseOk(
        root("OFFSET 0 0 0\nCHANNELS 0\nJOINT Leaf\n{\nOFFSET 1 0 0\nCHANNELS 1 Zrotation\n}\n",
             "MOTION\nFrames: 2\nFrame Time: 1\n10\n20\n"));
    EXPECT_EQ(p.data.endSites, (std::vector<std::uint8_t>{0, 0}));
    EXPECT_EQ(p.data.channels[0].count, 0);
    EXPECT_EQ(p.clip.values, (std::vector<float>{10, 20}));
}

TEST(BvhFile, FramesOfNoChannelsNeedNoRows) {
    const Parsed p = parseOk(root("OFFSET 0 0 0\n", "MOTION\nFrames: 3\nFrame Time: 1\n"));
    EXPECT_EQ(p.clip.frameCount, 3);
    EXPECT_EQ(p.clip.channelCount, 0);
    expectSameRecords(p, parseOk(skel::formatBvh(p.data, p.clip)));
}

TEST(BvhFile, TellsBvhFromSkelText) {
    EXPECT_TRUE(skel::isBvhText("HIERARCHY\n"));
    EXPECT_TRUE(skel::isBvhText("\xEF\xBB\xBF\r\n \t\n  hierarchy"));
    EXPECT_TRUE(skel::isBvhText("\rHierarchy\r"));
    EXPECT_FALSE(skel::isBvhText(""));
    EXPECT_FALSE(skel::isBvhText("0 0 0 -1\n"));
    EXPECT_FALSE(skel::isBvhText("# HIERARCHY\n"));
    EXPECT_FALSE(skel::isBvhText("HIERARCHYX\n"));
    EXPECT_FALSE(skel::isBvhText("MOTION\n"));
}

// ---------------------------------------------------------------------------
// Strict where files are broken

TEST(BvhFile, AFailedParseLeavesItsOutputsAlone) {
    Parsed before = parseOk(small());
    Parsed p = before;
    p.warnings = {"kept"};
    Diagnostic d;
    EXPECT_FALSE(skel::parseBvh(small("Frames: 5\nFrame Time: 0\n1 2 3\n"), "x.bvh", p.data, p.clip,
                                d, &p.warnings));
    before.warnings = {"kept"};
    expectSameRecords(before, p);
    EXPECT_EQ(p.warnings, before.warnings);
}

TEST(BvhFile, RejectsBrokenHeaders) {
    EXPECT_EQ(parseError(""),
              "t.bvh:1:1: error: the file is empty: a BVH file starts with HIERARCHY");
    EXPECT_EQ(parseError("\n\n  "),
              "t.bvh:3:3: error: the file is empty: a BVH file starts with HIERARCHY");
    EXPECT_EQ(parseError("MOTION\nFrames: 0\n"),
              "t.bvh:1:1: error: MOTION before HIERARCHY: a BVH file starts with its HIERARCHY");
    EXPECT_EQ(parseError("  0 0 0 -1\n"),
              "t.bvh:1:3: error: expected HIERARCHY at the start of a BVH file, found '0'");
    EXPECT_EQ(parseError("HIERARCHY\n"),
              "t.bvh:2:1: error: expected ROOT after HIERARCHY, found the end of the file");
    EXPECT_EQ(parseError("HIERARCHY\nJOINT A\n"),
              "t.bvh:2:1: error: expected ROOT after HIERARCHY, found 'JOINT'");
}

TEST(BvhFile, RejectsMissingAndExtraBraces) {
    EXPECT_EQ(parseError("HIERARCHY\nROOT A\nOFFSET 0 0 0\n"),
              "t.bvh:3:1: error: expected '{' after ROOT 'A', found 'OFFSET'");
    EXPECT_EQ(parseError("HIERARCHY\nROOT A\n"),
              "t.bvh:3:1: error: expected '{' after ROOT 'A', found the end of the file");
    EXPECT_EQ(parseError("HIERARCHY\nROOT A\n{\n  OFFSET 0 0 0\n"),
              "t.bvh:5:1: error: missing '}': joint 'A' (line 2) is not closed at the end of the "
              "file");
    EXPECT_EQ(parseError("HIERARCHY\nROOT A\n{\n  OFFSET 0 0 0\n  JOINT B\n  {\n  OFFSET 0 0 0\n"
                         "}\nMOTION\n"),
              "t.bvh:9:1: error: missing '}': joint 'A' (line 2) is not closed before MOTION");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n", "}\n")),
              "t.bvh:6:1: error: extra '}': every joint is already closed");
    EXPECT_EQ(parseError("HIERARCHY\nROOT A { {\n"),
              "t.bvh:2:10: error: extra '{' after ROOT: its block is already open");
    EXPECT_EQ(parseError("HIERARCHY\nROOT { {\n"),
              "t.bvh:2:8: error: extra '{' after ROOT: its block is already open");
    // A '{' inside a name is part of it.
    EXPECT_EQ(parseOk("HIERARCHY\nROOT A { b {\nOFFSET 0 0 0\n}\n").data.names[0], "A { b");
    EXPECT_EQ(parseError("HIERARCHY\nROOT A {\n  {\n"),
              "t.bvh:3:3: error: extra '{' in joint 'A' (line 2): its block is already open");
}

TEST(BvhFile, RejectsBadJointHeadersAndStatements) {
    EXPECT_EQ(parseError("HIERARCHY\nROOT\n{\n"), "t.bvh:2:5: error: expected a name after ROOT");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  JOINT {\n")),
              "t.bvh:5:9: error: expected a name after JOINT");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  End Sight\n")),
              "t.bvh:5:7: error: expected 'Site' after 'End', found 'Sight'");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  End\n")),
              "t.bvh:5:6: error: expected 'Site' after 'End', found the end of the line");
    EXPECT_EQ(parseError(root("  CHANNELS 0\n")),
              "t.bvh:5:1: error: joint 'R' (line 2) has no OFFSET");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  OFFSET 0 0 0\n")),
              "t.bvh:5:3: error: a second OFFSET in joint 'R' (line 2)");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\nCHANNELS 0\n  CHANNELS 1 Xrotation\n")),
              "t.bvh:6:3: error: a second CHANNELS in joint 'R' (line 2)");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  POSITION 1 2 3\n")),
              "t.bvh:5:3: error: unexpected 'POSITION' in joint 'R' (line 2): expected OFFSET, "
              "CHANNELS, JOINT, End Site or '}'");
    EXPECT_EQ(parseError("HIERARCHY extra\nROOT R\n"),
              "t.bvh:1:11: error: expected ROOT after HIERARCHY, found 'extra'");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n", "JUNK\n")),
              "t.bvh:6:1: error: unexpected 'JUNK' after the hierarchy: expected MOTION or the end "
              "of the file");
}

TEST(BvhFile, RejectsBadChannels) {
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  CHANNELS 2 Xrotation Wrotation\n")),
              "t.bvh:5:24: error: unknown channel 'Wrotation': expected Xposition, Yposition, "
              "Zposition, Xrotation, Yrotation or Zrotation");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  CHANNELS 3 Xrotation Yrotation xrotation\n")),
              "t.bvh:5:34: error: channel Xrotation is listed twice in joint 'R' (line 2)");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  CHANNELS 3 Xrotation Yrotation\n")),
              "t.bvh:5:33: error: CHANNELS says 3 but lists 2 channel names");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  CHANNELS 1 Xrotation Yrotation Zrotation\n")),
              "t.bvh:5:24: error: CHANNELS says 1 but lists 3 channel names");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  CHANNELS 7 Xrotation\n")),
              "t.bvh:5:12: error: expected the number of channels (0 to 6) after CHANNELS, found "
              "'7'");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  CHANNELS Xrotation\n")),
              "t.bvh:5:12: error: expected the number of channels (0 to 6) after CHANNELS, found "
              "'Xrotation'");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  CHANNELS\n")),
              "t.bvh:5:11: error: expected the number of channels (0 to 6) after CHANNELS, found "
              "the end of the line");
    // The count may be followed by the block's end on the same line.
    EXPECT_EQ(parseOk("HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation }\n").data.size(),
              1u);
}

TEST(BvhFile, RejectsBadOffsets) {
    EXPECT_EQ(parseError(root("  OFFSET 1 2\n")),
              "t.bvh:4:13: error: OFFSET needs three numbers on its line, found 2");
    EXPECT_EQ(parseError(root("  OFFSET 1 2 3 4\n")),
              "t.bvh:4:16: error: OFFSET has more than three numbers: '4' is a fourth");
    EXPECT_EQ(parseError(root("  OFFSET 1 x 3\n")),
              "t.bvh:4:12: error: OFFSET value 'x' is not a number");
    EXPECT_EQ(parseError(root("  OFFSET 1 2,5 3\n")),
              "t.bvh:4:12: error: OFFSET value '2,5' is not a number");
    EXPECT_EQ(parseError(root("  OFFSET 1 nan 3\n")),
              "t.bvh:4:12: error: OFFSET value 'nan' is not a finite number");
    EXPECT_EQ(parseError(root("  OFFSET -inf 2 3\n")),
              "t.bvh:4:10: error: OFFSET value '-inf' is not a finite number");
    EXPECT_EQ(parseError(root("  OFFSET 1 2 1e39\n")),
              "t.bvh:4:14: error: OFFSET value '1e39' is outside the range of a float");
    EXPECT_EQ(parseError(root("  OFFSET 0x10 2 3\n")),
              "t.bvh:4:10: error: OFFSET value '0x10' is not a number");
    EXPECT_EQ(parseError(root("  OFFSET 1 2 -1000001\n")),
              "t.bvh:4:14: error: OFFSET value '-1000001' is beyond the limit of 1000000 in "
              "absolute value");
    EXPECT_EQ(parseOk("HIERARCHY\nROOT R\n{\n  OFFSET 1 2 -1000000 }\n").data.offsets[0].z, -1e6f);
}

TEST(BvhFile, RejectsBrokenEndSites) {
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\nEnd Site\n{\n  CHANNELS 1 Xrotation\n")),
              "t.bvh:7:3: error: an End Site has no channels, but End Site 'R_End' (line 5) has "
              "CHANNELS");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\nEnd Site Tip\n{\nOFFSET 0 0 0\n  JOINT X\n")),
              "t.bvh:8:3: error: an End Site has no children, but End Site 'Tip' (line 5) has a "
              "JOINT");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\nEnd Site\n{\n  End Site\n")),
              "t.bvh:7:3: error: an End Site has no children, but End Site 'R_End' (line 5) has an "
              "End Site");
}

TEST(BvhFile, RejectsASecondRoot) {
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n", "ROOT Other\n{\nOFFSET 0 0 0\n}\n")),
              "t.bvh:6:1: error: a second ROOT: a BVH file holds one skeleton, and ROOT 'R' "
              "(line 2) is it");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n  ROOT Other\n")),
              "t.bvh:5:3: error: a second ROOT inside joint 'R' (line 2): a BVH file holds one "
              "skeleton, with one ROOT");
}

TEST(BvhFile, RejectsNulBytes) {
    std::string text = small();
    text[text.find("Spine") + 2] = '\0';
    EXPECT_EQ(parseError(text), "t.bvh:6:11: error: NUL byte: this is not a text file");
    EXPECT_EQ(parseError(std::string("HIERARCHY\r\r\n\0", 13)),
              "t.bvh:3:1: error: NUL byte: this is not a text file");
    EXPECT_EQ(parseError(std::string("\xEF\xBB\xBF\0", 4)),
              "t.bvh:1:1: error: NUL byte: this is not a text file");
}

TEST(BvhFile, RejectsBrokenMotionHeaders) {
    EXPECT_EQ(parseError(small("")),
              "t.bvh:17:1: error: expected 'Frames:', found the end of the file");
    EXPECT_EQ(parseError(small("Frame: 2\n")),
              "t.bvh:17:1: error: expected 'Frames:', found 'Frame:'");
    EXPECT_EQ(parseError(small("Frames 2\n")),
              "t.bvh:17:1: error: expected 'Frames:', found 'Frames'");
    EXPECT_EQ(parseError(small("Frames: two\n")),
              "t.bvh:17:9: error: expected the number of frames (a whole number, 0 or more) after "
              "'Frames:', found 'two'");
    EXPECT_EQ(parseError(small("Frames: -1\n")),
              "t.bvh:17:9: error: expected the number of frames (a whole number, 0 or more) after "
              "'Frames:', found '-1'");
    EXPECT_EQ(parseError(small("Frames: -99999999999\n")),
              "t.bvh:17:9: error: expected the number of frames (a whole number, 0 or more) after "
              "'Frames:', found '-99999999999'");
    EXPECT_EQ(parseError(small("Frames: 2.5\n")),
              "t.bvh:17:9: error: expected the number of frames (a whole number, 0 or more) after "
              "'Frames:', found '2.5'");
    EXPECT_EQ(parseError(small("Frames: 2 3\n")),
              "t.bvh:17:11: error: unexpected '3' after the frame count");
    EXPECT_EQ(parseError(small("Frames: 2\n")),
              "t.bvh:18:1: error: expected 'Frame Time:', found the end of the file");
    EXPECT_EQ(parseError(small("Frames: 2\n1 2 3\n")),
              "t.bvh:18:1: error: expected 'Frame Time:', found '1'");
    EXPECT_EQ(parseError(small("Frames: 2\nFrame Time:\n")),
              "t.bvh:18:12: error: expected the seconds per frame after 'Frame Time:'");
    EXPECT_EQ(parseError(small("Frames: 2\nFrame Time: -0.1\n")),
              "t.bvh:18:13: error: Frame Time '-0.1' is negative: it is the seconds from one frame "
              "to the next");
    EXPECT_EQ(parseError(small("Frames: 2\nFrame Time: inf\n")),
              "t.bvh:18:13: error: Frame Time 'inf' is not a finite number");
    EXPECT_EQ(parseError(small("Frames: 2\nFrame Time: 1/30\n")),
              "t.bvh:18:13: error: Frame Time '1/30' is not a number");
    EXPECT_EQ(parseError(small("Frames: 2\nFrame Time: 0.1 s\n")),
              "t.bvh:18:17: error: unexpected 's' after the frame time");
    EXPECT_EQ(parseError(root("OFFSET 0 0 0\n", "MOTION Frames: 1\n")),
              "t.bvh:6:8: error: unexpected 'Frames:' after MOTION");
}

TEST(BvhFile, RejectsBadRows) {
    const std::string header = "Frames: 3\nFrame Time: 0.5\n";
    EXPECT_EQ(parseError(small(header + "1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8\n")),
              "t.bvh:20:16: error: the row for frame 1 has 8 values; expected 9, one per channel");
    EXPECT_EQ(parseError(small(header + "1 2 3 4 5 6 7 8 9 10 11\n")),
              "t.bvh:19:19: error: the row for frame 0 has 11 values; expected 9, one per channel");
    EXPECT_EQ(parseError(small(header + "1 2 3 4 5 6 7 8 9\n")),
              "t.bvh:17:9: error: Frames: says 3, but the file ends after 1 row");
    EXPECT_EQ(parseError(small(header + "1 2 3 4 5 6 7 8 9\n\n1 2 3 4 5 6 7 8 9\n  \n")),
              "t.bvh:17:9: error: Frames: says 3, but the file ends after 2 rows");
    EXPECT_EQ(parseError(small(header + "1 2 3 4 five 6 7 8 9\n")),
              "t.bvh:19:9: error: value 'five' in the row for frame 0 is not a number");
    EXPECT_EQ(parseError(small(header + "1 2 3 4 -nan 6 7 8 9\n")),
              "t.bvh:19:9: error: value '-nan' in the row for frame 0 is not a finite number");
    EXPECT_EQ(parseError(small(header + "1 2 3 4 5 6 7 8 9e99\n")),
              "t.bvh:19:17: error: value '9e99' in the row for frame 0 is outside the range of a "
              "float");
    EXPECT_EQ(parseError(small(header + "1 2 3e7 4 5 6 7 8 9\n")),
              "t.bvh:19:5: error: position value '3e7' in the row for frame 0 is beyond the limit "
              "of 1000000 in absolute value");
    // Rotations take any finite angle.
    EXPECT_EQ(parseOk(small("Frames: 1\nFrame Time: 1\n1 2 3 3e38 5 6 7 8 9\n")).clip.values[3],
              3e38f);
}

TEST(BvhFile, EnforcesTheLimitsAndNamesThem) {
    EXPECT_EQ(parseError(small("Frames: 1000001\nFrame Time: 1\n")),
              "t.bvh:17:9: error: Frames: 1000001 is more than the limit of 1000000 frames");
    EXPECT_EQ(parseError(small("Frames: 99999999999\nFrame Time: 1\n")),
              "t.bvh:17:9: error: Frames: 99999999999 is more than the limit of 1000000 frames");
    // 1,000,000 frames of 96 channels would be 384 MB of floats.
    std::string wide = root(
        "OFFSET 0 0 0\nCHANNELS 6 Xrotation Yrotation Zrotation Xposition "
        "Yposition Zposition\n");
    const std::string joint =
        "JOINT J\n{\nOFFSET 0 0 0\nCHANNELS 6 Xrotation Yrotation Zrotation "
        "Xposition Yposition Zposition\n}\n";
    wide.insert(wide.size() - 2, joint + joint + joint + joint + joint + joint + joint + joint +
                                     joint + joint + joint + joint + joint + joint + joint);
    EXPECT_EQ(parseError(wide + "MOTION\nFrames: 1000000\nFrame Time: 1\n"),
              "t.bvh:83:9: error: 1000000 frames of 96 channels are 96000000 values, more than "
              "the limit of 67108864");

    // Depth: the root has depth 0, so kMaxDepth + 1 nested joints are fine
    // and one more is not.
    const auto chain = [](int joints) {
        std::string s = "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\n";
        for (int i = 1; i < joints; ++i) {
            s += "JOINT J\n{\nOFFSET 0 0 0\n";
        }
        for (int i = 0; i < joints; ++i) {
            s += "} ";
        }
        return s;
    };
    const Parsed p = parseOk(chain(skel::kMaxDepth + 1));
    EXPECT_EQ(p.data.maxDepth, skel::kMaxDepth);
    EXPECT_EQ(parseError(chain(skel::kMaxDepth + 2)),
              "t.bvh:" + std::to_string(5 + 3 * skel::kMaxDepth) +
                  ":1: error: JOINT 'J' is nested deeper than the limit of 16384 levels");
}

TEST(BvhFile, AHugeFrameCountWithFewRowsFailsFast) {
    const std::string text = small("Frames: 1000000\nFrame Time: 1\n1 2 3 4 5 6 7 8 9\n");
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(parseError(text),
              "t.bvh:17:9: error: Frames: says 1000000, but the file ends after 1 row");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
}

// ---------------------------------------------------------------------------
// Parsed as it is read: a BvhParser fed pieces cut anywhere says what
// parseBvh says of the whole text.

namespace {

// What a parse made of a text: the records and warnings, or the message.
struct Outcome {
    bool ok = false;
    Parsed parsed;
    std::string message;
};

Outcome parseWhole(std::string_view text) {
    Outcome o;
    Diagnostic d;
    o.ok = skel::parseBvh(text, "t.bvh", o.parsed.data, o.parsed.clip, d, &o.parsed.warnings);
    o.message = o.ok ? "" : d.str();
    return o;
}

// The text fed in pieces of `size` bytes (the whole text at once for 0), to
// a parser told the text's size or not (a stream).
Outcome parsePieces(std::string_view text, std::size_t size, std::size_t textBytes = 0) {
    skel::BvhParser parser("t.bvh", textBytes);
    Outcome o;
    Diagnostic d;
    bool fed = true;
    const std::size_t step = size == 0 ? std::max<std::size_t>(text.size(), 1) : size;
    for (std::size_t at = 0; fed && at < text.size(); at += step) {
        fed = parser.feed(text.substr(at, step), d);
    }
    o.ok = fed && parser.finish(o.parsed.data, o.parsed.clip, d, &o.parsed.warnings);
    o.message = o.ok ? "" : d.str();
    return o;
}

::testing::AssertionResult same(const Outcome& a, const Outcome& b) {
    if (a.ok != b.ok || a.message != b.message) {
        return ::testing::AssertionFailure() << "'" << a.message << "' vs '" << b.message << "'";
    }
    const SkelData& x = a.parsed.data;
    const SkelData& y = b.parsed.data;
    const Clip& xc = a.parsed.clip;
    const Clip& yc = b.parsed.clip;
    if (!sameBits(x.offsets, y.offsets) || x.parents != y.parents || x.lines != y.lines ||
        x.depths != y.depths || x.root != y.root || x.maxDepth != y.maxDepth ||
        x.names != y.names || x.channels != y.channels || x.endSites != y.endSites) {
        return ::testing::AssertionFailure() << "other joints";
    }
    if (xc.frameCount != yc.frameCount || xc.channelCount != yc.channelCount ||
        std::memcmp(&xc.frameTime, &yc.frameTime, sizeof(double)) != 0 ||
        !sameBits(xc.values, yc.values)) {
        return ::testing::AssertionFailure() << "another clip";
    }
    if (a.parsed.warnings != b.parsed.warnings) {
        return ::testing::AssertionFailure() << "other warnings";
    }
    return ::testing::AssertionSuccess();
}

constexpr std::size_t kPieceSizes[] = {1, 2, 3, 7, 64, 4096, 65536, 0};

// `text` with every line end made `end`.
std::string withLineEnds(const std::string& text, const std::string& end) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\r' || text[i] == '\n') {
            out += end;
            i += text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n';
        } else {
            out += text[i];
        }
    }
    return out;
}

// A text like a broken or odd BVH file: `base` with a few random edits of
// the bytes and words the parser cares about.
std::string mutate(const std::string& base, std::mt19937& rng) {
    static const std::string kWords[] = {"\n",
                                         "\r\n",
                                         "\r",
                                         "\n\n\n",
                                         " ",
                                         "\t",
                                         "{",
                                         "}",
                                         "\n}\n",
                                         "OFFSET",
                                         "0",
                                         "1 2 3",
                                         "1e40",
                                         "nan",
                                         "-",
                                         ".",
                                         "x",
                                         "JOINT J\n",
                                         "End",
                                         "Site",
                                         "CHANNELS",
                                         "Xrotation",
                                         "MOTION",
                                         "Frames:",
                                         "Frame Time:",
                                         "ROOT",
                                         "\xEF\xBB\xBF",
                                         std::string(1, '\0')};
    std::string s = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
        const std::size_t at = s.empty() ? 0 : rng() % (s.size() + 1);
        const std::string& w = kWords[rng() % std::size(kWords)];
        switch (rng() % 4) {
            case 0:  // Insert.
                s.insert(at, w);
                break;
            case 1:  // Replace a byte.
                if (at < s.size()) {
                    s.replace(at, 1, w);
                }
                break;
            case 2:  // Delete a few bytes.
                s.erase(std::min(at, s.size()), rng() % 8);
                break;
            default:  // Cut the text short.
                if (rng() % 4 == 0) {
                    s.resize(at);
                }
                break;
        }
    }
    return s;
}

}  // namespace

TEST(BvhParser, EveryRealFileInPiecesIsTheWholeFile) {
    std::size_t files = 0;
    for (const std::string& name : skeltest::everyBvhFile()) {
        ++files;
        const std::string text = readBvh(name);
        const Outcome whole = parseWhole(text);
        ASSERT_TRUE(whole.ok) << name << ": " << whole.message;
        // Reserved once, at what Frames: says: never grown by doubling.
        EXPECT_EQ(whole.parsed.clip.values.capacity(), whole.parsed.clip.values.size()) << name;
        for (const std::size_t size : kPieceSizes) {
            for (const std::size_t textBytes : {std::size_t{0}, text.size()}) {
                const Outcome pieces = parsePieces(text, size, textBytes);
                EXPECT_TRUE(same(whole, pieces)) << name << " in pieces of " << size;
                EXPECT_EQ(pieces.parsed.clip.values.capacity(), pieces.parsed.clip.values.size())
                    << name << " in pieces of " << size;
            }
        }
        // The same file with CR-only line ends, cut between every CR and
        // what follows it.
        if (text.size() < (std::size_t{1} << 20)) {
            const std::string cr = withLineEnds(text, "\r");
            const Outcome crWhole = parseWhole(cr);
            EXPECT_TRUE(crWhole.ok) << name << ": " << crWhole.message;
            for (const std::size_t size : {std::size_t{1}, std::size_t{5}, std::size_t{0}}) {
                EXPECT_TRUE(same(crWhole, parsePieces(cr, size))) << name << " CR, " << size;
            }
        }
    }
    EXPECT_GE(files, std::size(kRealFiles));
}

TEST(BvhParser, RandomBrokenTextsInPiecesAreTheWholeText) {
    std::mt19937 rng(20261220);
    const std::string bases[] = {
        small(),
        withLineEnds(small(), "\r\n"),
        withLineEnds(small(), "\r"),
        "\xEF\xBB\xBF" + small("Frames: 2\nFrame Time: 0\n1 2 3 4 5 6 7 8 9\n\n"
                               "1 2 3 4 5 6 7 8 9\n9 9\nextra\n"),
        root("OFFSET 0 0 0\nCHANNELS 1 Xrotation\nJOINT A\n{\nOFFSET 1 2 3\nEnd Site\n{\n"
             "OFFSET 0 0 0\n}\n}\n",
             "MOTION\nFrames: 3\nFrame Time: 0.1\n1\n2\n3\n"),
    };
    int accepted = 0, rejected = 0;
    for (int i = 0; i < 2000; ++i) {
        const std::string text = mutate(bases[i % std::size(bases)], rng);
        const Outcome whole = parseWhole(text);
        (whole.ok ? accepted : rejected)++;
        for (const std::size_t size : kPieceSizes) {
            ASSERT_TRUE(same(whole, parsePieces(text, size))) << "in pieces of " << size << ":\n"
                                                              << ::testing::PrintToString(text);
        }
        // And cut at random places.
        skel::BvhParser parser("t.bvh");
        Outcome cut;
        Diagnostic d;
        bool fed = true;
        for (std::size_t at = 0; fed && at < text.size();) {
            const std::size_t n = 1 + rng() % 40;
            fed = parser.feed(std::string_view(text).substr(at, n), d);
            at += n;
        }
        cut.ok = fed && parser.finish(cut.parsed.data, cut.parsed.clip, d, &cut.parsed.warnings);
        cut.message = cut.ok ? "" : d.str();
        ASSERT_TRUE(same(whole, cut)) << ::testing::PrintToString(text);
    }
    // Both kinds were tried.
    EXPECT_GT(accepted, 30);
    EXPECT_GT(rejected, 200);
}

TEST(BvhParser, TheFirstErrorIsReportedAndANulByteEndsTheTextAtItsLine) {
    // An error on a line before the NUL byte's is the error.
    EXPECT_EQ(parseError(std::string("HIERARCHY\nJOINT A\n\0", 19)),
              "t.bvh:2:1: error: expected ROOT after HIERARCHY, found 'JOINT'");
    // The NUL byte's own line is not read: the NUL byte is the error.
    EXPECT_EQ(parseError(root(std::string("  OFFSET x\0", 11))),
              "t.bvh:4:11: error: NUL byte: this is not a text file");
    // A byte order mark cut in two is still one.
    for (const std::size_t size : {std::size_t{1}, std::size_t{2}}) {
        const Outcome o = parsePieces(std::string("\xEF\xBB\xBF  \0", 6), size);
        EXPECT_EQ(o.message, "t.bvh:1:3: error: NUL byte: this is not a text file") << size;
        EXPECT_TRUE(same(parseWhole("\xEF\xBB\xBF" + small()),
                         parsePieces("\xEF\xBB\xBF" + small(), size)));
    }
}

TEST(BvhParser, AStreamOfAHugeFrameCountReservesItsValuesAndFailsAtTheEnd) {
    // Not told the text's size, the parser reserves what Frames: says (within
    // kMaxClipValues), which costs address space but no memory until filled.
    const std::string text = small("Frames: 1000000\nFrame Time: 1\n1 2 3 4 5 6 7 8 9\n");
    for (const std::size_t size : {std::size_t{7}, std::size_t{0}}) {
        EXPECT_EQ(parsePieces(text, size).message,
                  "t.bvh:17:9: error: Frames: says 1000000, but the file ends after 1 row");
    }
}

TEST(BvhParser, ABadLineStopsTheFeedingWithinALineOfIt) {
    // A bad OFFSET on line 8, then many good rows: the feed that completes
    // line 8 fails, whatever ends the lines and however the text is cut.
    std::string rows;
    for (int f = 0; f < 20000; ++f) {
        rows += "1 2 3 4 5 6 7 8 9\n";
    }
    std::string lf = small("Frames: 20000\nFrame Time: 0.5\n" + rows);
    lf.replace(lf.find("OFFSET 0 1 0"), 12, "OFFSET 0 x 0");
    for (const std::string& end : {std::string("\n"), std::string("\r\n"), std::string("\r")}) {
        const std::string text = withLineEnds(lf, end);
        std::size_t line8 = 0;  // Where line 8 ends, its line end included.
        for (int line = 0; line < 8; ++line) {
            line8 = text.find(end, line8) + end.size();
        }
        for (const std::size_t size : {std::size_t{1}, std::size_t{7}, std::size_t{4096}}) {
            skel::BvhParser parser("t.bvh");
            Diagnostic d;
            std::size_t fed = 0;
            while (fed < text.size() && parser.feed(std::string_view(text).substr(fed, size), d)) {
                fed += size;
            }
            EXPECT_EQ(d.str(), "t.bvh:8:14: error: OFFSET value 'x' is not a number");
            // A CR's line ends when the next byte is seen.
            EXPECT_LE(fed, line8 + (end == "\r" ? 1 : 0)) << size;
        }
    }
}

// The rule of Fields.h, as every format has it: a value too small for a
// float (or, for the frame time, a double) reads as a zero of its sign, one
// too large is an error, in OFFSET, Frame Time and rows alike.
TEST(BvhFile, AValueTooSmallForItsTypeReadsAsZero) {
    const Parsed p =
        parseOk(small("Frames: 1\nFrame Time: 1e-400\n"
                      "1e-50 -1e-50 0 0 0 0 0 0 0\n"));
    EXPECT_TRUE(p.clip.values[1] == 0.0f && std::signbit(p.clip.values[1]));
    EXPECT_EQ(p.clip.values[0], 0.0f);
    EXPECT_EQ(p.clip.frameTime, 1.0 / 30.0);  // A frame time of 0, with its warning.
    EXPECT_EQ(parseOk(root("OFFSET 1e-50 0 0\n")).data.offsets[0], glm::vec3(0));
    EXPECT_EQ(parseError(root("OFFSET 1e-50 1e39 0\n")),
              "t.bvh:4:14: error: OFFSET value '1e39' is outside the range of a float");
}
