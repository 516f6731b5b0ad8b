// BVH files through SkeletalModel: the test files (tests/data/bvh/) load,
// sample to the positions another tool wrote, keep their bone lengths, and
// convert back to BVH without losing a bit.
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <thread>

#include "TestUtil.h"
#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/Export.h"
#include "skeleton/model/SkeletalModel.h"

using skel::Diagnostic;
using skeltest::bvhPath;

namespace {

const char* const kRealFiles[] = {
    skeltest::kGeneratedBow,        skeltest::kGeneratedDance, "cmu_01_01_zyx.bvh",
    "mixamo_colon_names_zyx.bvh",   "mocapbank_crlf_zxy.bvh",  "pfnn_rest_crlf_zyx.bvh",
    "pymo_walk_xyz_rootoffset.bvh", "sinusoidal_tiny_xyz.bvh", "walk01_zxy.bvh"};

void load(SkeletalModel& m, const std::string& path) {
    Diagnostic d;
    ASSERT_TRUE(m.loadSkeleton(path.c_str(), &d)) << d.str();
}

// Every world matrix of every frame.
std::vector<glm::mat4> everyFrame(SkeletalModel& m) {
    std::vector<glm::mat4> all;
    for (int f = 0; f < std::max(1, m.clip().frameCount); ++f) {
        if (!m.clip().empty()) {
            EXPECT_TRUE(m.setFrame(f));
        }
        all.insert(all.end(), m.jointMatList.begin(), m.jointMatList.end());
        all.insert(all.end(), m.boneMatList.begin(), m.boneMatList.end());
    }
    return all;
}

}  // namespace

TEST(BvhModel, EveryRealFileLoadsAsABvhFigure) {
    for (const char* name : kRealFiles) {
        SkeletalModel m;
        ASSERT_NO_FATAL_FAILURE(load(m, bvhPath(name))) << name;
        EXPECT_EQ(m.format(), SkeletalModel::Format::kBvh) << name;
        EXPECT_GT(m.clip().frameCount, 0) << name;
        EXPECT_EQ(m.jointMatList.size(), m.jointCount()) << name;
        for (const glm::mat4& w : m.jointMatList) {
            ASSERT_TRUE(skeltest::allFinite(w)) << name;
        }
    }
}

// walk01_pos.csv holds the world position of every joint (End Sites too) in
// every frame, written by another tool as %10.5f: ours match within that
// rounding and float precision.
TEST(BvhModel, Walk01MatchesThePositionsAnotherToolWrote) {
    SkeletalModel m;
    ASSERT_NO_FATAL_FAILURE(load(m, bvhPath("walk01_zxy.bvh")));
    std::ifstream csv(bvhPath("walk01_pos.csv"));
    ASSERT_TRUE(csv) << "walk01_pos.csv";
    std::string header;
    std::getline(csv, header);
    std::vector<std::string> columns;
    std::stringstream hs(header);
    for (std::string c; std::getline(hs, c, ',');) {
        columns.push_back(c);
    }
    ASSERT_EQ(columns.size(), 1 + 3 * m.jointCount());
    std::vector<int> jointOfColumn(columns.size(), -1);
    for (std::size_t c = 1; c < columns.size(); ++c) {
        const std::string joint = columns[c].substr(0, columns[c].size() - 2);
        jointOfColumn[c] = m.findJoint(joint);
        ASSERT_GE(jointOfColumn[c], 0) << "no joint " << joint;
    }
    int frame = 0;
    double worst = 0.0;
    for (std::string row; std::getline(csv, row); ++frame) {
        ASSERT_TRUE(m.setFrame(frame)) << frame;
        std::stringstream rs(row);
        std::string cell;
        std::getline(rs, cell, ',');  // time
        for (std::size_t c = 1; std::getline(rs, cell, ','); ++c) {
            const int axis = static_cast<int>((c - 1) % 3);
            const double expected = std::stod(cell);
            const double got = m.jointMatList[jointOfColumn[c]][3][axis];
            worst = std::max(worst, std::abs(got - expected));
        }
    }
    EXPECT_EQ(frame, m.clip().frameCount);
    // %10.5f rounds to 5e-6; floats of ~100 cm carry ~1e-5 each through a
    // chain of a dozen products.
    EXPECT_LT(worst, 2e-3) << "largest difference in cm";
}

// Where no position channel animates a bone, its length is the same in every
// frame (rotations only turn it).
TEST(BvhModel, BoneLengthsStayConstantWithoutPositionChannels) {
    for (const char* name : kRealFiles) {
        SkeletalModel m;
        ASSERT_NO_FATAL_FAILURE(load(m, bvhPath(name)));
        std::vector<float> rest(m.boneCount());
        for (int f = 0; f < m.clip().frameCount; f += std::max(1, m.clip().frameCount / 50)) {
            ASSERT_TRUE(m.setFrame(f));
            for (std::size_t k = 0; k < m.boneCount(); ++k) {
                const int c = m.boneChild(k);
                const Joint& child = m.joint(c);
                if (child.channels.has(skel::Channel::kXposition) ||
                    child.channels.has(skel::Channel::kYposition) ||
                    child.channels.has(skel::Channel::kZposition)) {
                    continue;
                }
                const float length = glm::length(glm::vec3(m.jointMatList[c][3]) -
                                                 glm::vec3(m.jointMatList[m.parent(c)][3]));
                if (f == 0) {
                    rest[k] = length;
                    EXPECT_NEAR(length, glm::length(child.offset), 1e-4f * (1 + length));
                } else {
                    ASSERT_NEAR(length, rest[k], 1e-4f * (1 + length))
                        << name << ", bone to " << child.name << ", frame " << f;
                }
            }
        }
    }
}

// Exported and read back, every real file gives the same matrices in every
// frame, bit for bit, and the same names and channels.
TEST(BvhModel, ConvertRoundTripsEveryRealFileBitForBit) {
    for (const char* name : kRealFiles) {
        SkeletalModel m;
        ASSERT_NO_FATAL_FAILURE(load(m, bvhPath(name)));
        skel::SkelData data;
        skel::Clip clip;
        skel::exportRecords(m, skel::ExportMotion::kAsLoaded, data, clip);
        SkeletalModel back;
        Diagnostic d;
        ASSERT_TRUE(back.loadSkeletonFromText(skel::formatBvh(data, clip), "back.bvh", &d))
            << name << ": " << d.str();
        ASSERT_EQ(back.jointCount(), m.jointCount());
        for (std::size_t i = 0; i < m.jointCount(); ++i) {
            ASSERT_EQ(back.jointName(static_cast<int>(i)), m.jointName(static_cast<int>(i)));
            ASSERT_EQ(back.joint(i).channels, m.joint(i).channels);
        }
        EXPECT_EQ(back.clip().frameTime, m.clip().frameTime) << name;
        EXPECT_EQ(back.clip().values, m.clip().values) << name;
        EXPECT_TRUE(everyFrame(back) == everyFrame(m)) << name;
    }
}

// A .skel model, posed, exported as one BVH frame: every joint (matched by
// name, as the BVH lists them depth-first) has the same world matrix, and
// the root's offset became its position channels over an OFFSET of zero.
TEST(BvhModel, ASkelModelExportsAsOneFrameWithTheSameMatrices) {
    for (const char* file : {"human.skel", "hand.skel", "quadruped.skel", "snake.skel"}) {
        SkeletalModel m;
        ASSERT_NO_FATAL_FAILURE(load(m, skeltest::dataPath(file)));
        for (std::size_t i = 0; i < m.jointCount(); ++i) {
            const float a = static_cast<float>(i);
            ASSERT_TRUE(m.setJointTransform(static_cast<int>(i), 7 * a - 40, 13 - 3 * a, 5 * a));
        }
        skel::SkelData data;
        skel::Clip clip;
        skel::exportRecords(m, skel::ExportMotion::kAsLoaded, data, clip);
        EXPECT_EQ(data.offsets[0], glm::vec3(0.0f));
        EXPECT_EQ(clip.frameCount, 1);
        SkeletalModel back;
        Diagnostic d;
        ASSERT_TRUE(back.loadSkeletonFromText(skel::formatBvh(data, clip), "back.bvh", &d))
            << d.str();
        ASSERT_EQ(back.jointCount(), m.jointCount());
        for (std::size_t i = 0; i < m.jointCount(); ++i) {
            const int j = back.findJoint(m.jointName(static_cast<int>(i)));
            ASSERT_GE(j, 0);
            EXPECT_EQ(back.jointMatList[j], m.jointMatList[i]) << file << " joint " << i;
            EXPECT_EQ(back.jointAngles(j), m.jointAngles(static_cast<int>(i)));
        }
    }
}

// An edit stored into a frame is what sampling that frame gives from then on,
// for any joint and channel order; every other value of the clip is kept.
TEST(BvhModel, AStoredPoseIsWhatItsFrameSamplesAndNothingElseChanges) {
    std::mt19937 rng(27);
    for (const char* file : kRealFiles) {
        SCOPED_TRACE(file);
        SkeletalModel m;
        load(m, bvhPath(file));
        const int frames = m.clip().frameCount;
        ASSERT_GT(frames, 0);
        const int frame = std::uniform_int_distribution<int>(0, frames - 1)(rng);
        ASSERT_TRUE(m.setFrame(frame));
        std::vector<float> before = m.clip().values;
        std::uniform_real_distribution<float> angle(-179.0f, 179.0f);
        skel::Pose pose = m.pose();
        for (std::size_t j = 0; j < m.jointCount(); ++j) {
            const Joint& joint = m.joint(j);
            for (const skel::Channel c : joint.channels) {
                if (skel::isRotation(c)) {
                    pose.angles[j][skel::channelAxis(c)] = angle(rng);
                }
            }
        }
        ASSERT_TRUE(m.applyPose(pose));
        const std::vector<glm::mat4> edited = m.jointMatList;
        ASSERT_TRUE(m.storePose(frame));
        EXPECT_FALSE(m.storePose(frames));
        EXPECT_FALSE(m.storePose(-1));
        ASSERT_TRUE(m.setFrame(frame == 0 ? frames - 1 : 0));
        ASSERT_TRUE(m.setFrame(frame));
        EXPECT_EQ(m.pose(), pose);
        EXPECT_EQ(m.jointMatList, edited);
        // Only this frame's rotation values differ from before.
        const std::size_t width = static_cast<std::size_t>(m.clip().channelCount);
        for (std::size_t j = 0; j < m.jointCount(); ++j) {
            const Joint& joint = m.joint(j);
            for (int k = 0; k < joint.channels.count; ++k) {
                const std::size_t at = static_cast<std::size_t>(frame) * width +
                                       static_cast<std::size_t>(joint.firstChannel + k);
                if (!skel::isRotation(joint.channels.list[k])) {
                    EXPECT_EQ(m.clip().values[at], before[at]);
                }
                before[at] = m.clip().values[at];
            }
        }
        EXPECT_EQ(m.clip().values, before);
    }
}

namespace {

// Loads from a pipe filled with `start`, then `more` for ever; the bytes
// written before the load returned. `d` gets the message, from "pipe".
std::size_t loadFromEndlessPipe(const std::string& start, const std::string& more, Diagnostic& d) {
    const std::size_t written =
        skeltest::bytesWrittenToEndlessPipe(start, more, [&d](const std::string& path) {
            SkeletalModel m;
            EXPECT_FALSE(m.loadSkeleton(path.c_str(), &d));
        });
    d.file = "pipe";
    return written;
}

const char kHeader[] =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n"
    "  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 1000000\nFrame Time: 0.01\n";

}  // namespace

// A BVH file is parsed as it is read: an endless input with an early error
// is refused there. Reading to the end would mean reading to the 512 MiB
// limit.
TEST(BvhModel, ABadLineStopsTheReadingThere) {
    Diagnostic d;
    // In the hierarchy, before any MOTION.
    std::size_t written = loadFromEndlessPipe("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 x\n",
                                              "  JOINT J\n  {\n    OFFSET 0 0 0\n  }\n", d);
    EXPECT_EQ(d.str(), "pipe:4:14: error: OFFSET value 'x' is not a number");
    EXPECT_LT(written, std::size_t{1} << 20) << "read on after the bad line";
    // In a row of the motion.
    written = loadFromEndlessPipe(std::string(kHeader) + "1 2 3\n1 2 three\n", "1 2 3\n", d);
    EXPECT_EQ(d.str(), "pipe:15:5: error: value 'three' in the row for frame 1 is not a number");
    EXPECT_LT(written, std::size_t{1} << 20) << "read on after the bad row";
    // A row with a value too many, among CR-only lines.
    written = loadFromEndlessPipe(std::string(kHeader) + "1 2 3 4\r", "1 2 3\r", d);
    EXPECT_EQ(d.str(),
              "pipe:14:7: error: the row for frame 0 has 4 values; expected 3, one per channel");
    EXPECT_LT(written, std::size_t{1} << 20) << "read on after the bad row";
}

// Read from a stream (no size known beforehand), a file gives what parseBvh
// makes of its text.
TEST(BvhModel, AStreamLoadsAsTheWholeText) {
    const std::string text = skeltest::readAll(bvhPath("cmu_01_01_zyx.bvh"));
    skel::SkelData data;
    skel::Clip clip;
    Diagnostic d;
    ASSERT_TRUE(skel::parseBvh(text, "cmu.bvh", data, clip, d)) << d.str();
    int ends[2];
    ASSERT_EQ(::pipe(ends), 0);
    std::thread writer([w = ends[1], &text] {
        for (std::size_t at = 0; at < text.size();) {
            const ssize_t n =
                ::write(w, text.data() + at, std::min<std::size_t>(5000, text.size() - at));
            if (n <= 0) {
                break;
            }
            at += static_cast<std::size_t>(n);
        }
        ::close(w);
    });
    const std::string path = "/dev/fd/" + std::to_string(ends[0]);
    SkeletalModel m;
    EXPECT_TRUE(m.loadSkeleton(path.c_str(), &d)) << d.str();
    writer.join();
    ::close(ends[0]);
    ASSERT_EQ(m.clip().values.size(), clip.values.size());
    EXPECT_EQ(
        std::memcmp(m.clip().values.data(), clip.values.data(), clip.values.size() * sizeof(float)),
        0);
    EXPECT_EQ(m.jointCount(), data.size());
}
