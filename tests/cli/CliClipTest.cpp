// convert's clip operations (--range, --reverse, --fps): small clips worked
// out by hand, round trips on real files, and every bad value a usage error
// that names it and writes nothing.
#include <sstream>
#include <vector>

#include "CliRun.h"

using skeltest::bvhPath;

namespace {

// One joint with Xposition Yposition Zposition Zrotation; 3 frames of 1 s:
// x 0, 10, 20 and z 0, 90, 180.
const char* const kLine =
    "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 4 Xposition Yposition Zposition "
    "Zrotation\n End Site\n {\n  OFFSET 0 5 0\n }\n}\nMOTION\nFrames: 3\nFrame Time: 1\n"
    "0 0 0 0\n10 0 0 90\n20 0 0 180\n";

struct Motion {
    int frames = 0;
    double frameTime = 0.0;
    std::vector<std::vector<double>> rows;
};

Motion motionOf(const std::string& bvh) {
    Motion m;
    std::istringstream in(bvh.substr(bvh.find("MOTION")));
    std::string word;
    in >> word >> word >> m.frames >> word >> word >> m.frameTime;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::istringstream row(line);
        std::vector<double> values;
        for (double v; row >> v;) {
            values.push_back(v);
        }
        if (!values.empty()) {
            m.rows.push_back(values);
        }
    }
    return m;
}

// convert FILE -o OUT `options`: the written text ("" when it failed).
std::string converted(const std::string& file, const std::string& options,
                      const std::string& name = "out.bvh") {
    const std::string out = skeltest::tmpPath(name);
    std::remove(out.c_str());
    const CliRun r = cli("convert " + file + " -o " + out + " " + options);
    EXPECT_EQ(r.status, 0) << r.err;
    return r.status == 0 ? skeltest::readAll(out) : "";
}

}  // namespace

TEST(CliClip, RangeReverseAndFpsByHand) {
    const std::string file = skeltest::writeTmp("line.bvh", kLine);
    const Motion trimmed = motionOf(converted(file, "--range 1:2"));
    ASSERT_EQ(trimmed.frames, 2);
    EXPECT_EQ(trimmed.rows, (std::vector<std::vector<double>>{{10, 0, 0, 90}, {20, 0, 0, 180}}));

    const Motion reversed = motionOf(converted(file, "--reverse"));
    EXPECT_EQ(reversed.rows,
              (std::vector<std::vector<double>>{{20, 0, 0, 180}, {10, 0, 0, 90}, {0, 0, 0, 0}}));

    const Motion twice = motionOf(converted(file, "--fps 2"));
    ASSERT_EQ(twice.frames, 5);
    EXPECT_EQ(twice.frameTime, 0.5);
    ASSERT_EQ(twice.rows.size(), 5u);
    for (int f = 0; f < 5; ++f) {
        EXPECT_NEAR(twice.rows[f][0], 5.0 * f, 1e-4) << f;
        EXPECT_NEAR(twice.rows[f][3], 45.0 * f, 1e-3) << f;
    }
    // Trim, then reverse, then resample: frames 0..1 backwards at 4 fps.
    const Motion all = motionOf(converted(file, "--range 0:1 --reverse --fps 4"));
    ASSERT_EQ(all.frames, 5);
    EXPECT_NEAR(all.rows[1][0], 7.5, 1e-4);
    EXPECT_NEAR(all.rows[1][3], 67.5, 1e-3);
    EXPECT_NEAR(all.rows[4][3], 0.0, 1e-4);
}

TEST(CliClip, ReverseTwiceAndTheSameRateGiveTheOriginal) {
    for (const char* name : {"cmu_01_01_zyx.bvh", "mocapbank_crlf_zxy.bvh", "walk01_zxy.bvh"}) {
        const std::string plain = converted(bvhPath(name), "");
        const std::string once =
            skeltest::writeTmp("once.bvh", converted(bvhPath(name), "--reverse"));
        EXPECT_NE(skeltest::readAll(once), plain);
        EXPECT_EQ(converted(once, "--reverse"), plain) << name;
        const double fps = 1.0 / motionOf(plain).frameTime;
        std::ostringstream rate;
        rate.precision(17);
        rate << fps;
        EXPECT_EQ(converted(bvhPath(name), "--fps " + rate.str()), plain) << name;
    }
}

TEST(CliClip, BadValuesAreUsageErrorsThatNameThemAndWriteNothing) {
    const std::string file = skeltest::writeTmp("line.bvh", kLine);
    const std::string out = skeltest::writeTmp("kept.bvh", "old contents\n");
    const struct {
        const char* options;
        const char* names;
    } cases[] = {
        {"--range 2:1", "--range '2:1' is reversed"},
        {"--range ''", "--range '' is empty"},
        {"--range 1", "--range '1' is invalid"},
        {"--range -1:2", "--range '-1:2' starts before frame 0"},
        {"--range 0:3", "--range '0:3' is past the clip's end: it has 3 frames (0..2)"},
        {"--fps 0", "--fps '0' is out of range"},
        {"--fps -5", "--fps '-5' is out of range"},
        {"--fps fast", "--fps 'fast' is invalid"},
        {"--fps 1e9", "--fps: rate 1000000000 makes"},
    };
    for (const auto& c : cases) {
        const CliRun r = cli("convert " + file + " -o " + out + " " + c.options);
        EXPECT_TRUE(isUsageError(r)) << c.options;
        EXPECT_NE(r.err.find(c.names), std::string::npos) << r.err;
        EXPECT_EQ(skeltest::readAll(out), "old contents\n") << c.options;
    }
}
