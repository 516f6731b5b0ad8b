// render --each FILE... -o OUTDIR [--video mp4|mkv|png]: a render a file,
// through the real skeleton-cli; one bad file among good ones fails alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "CliRun.h"
#include "TestUtil.h"
#include "image/Image.h"
#include "video/VideoRead.h"

namespace {

namespace fs = std::filesystem;
using skeltest::bvhPath;

std::vector<std::string> sortedLines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        lines.push_back(line);
    }
    std::sort(lines.begin(), lines.end());
    return lines;
}

std::vector<std::string> sortedFiles(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) {
        names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

TEST(CliEach, OneBadFileAmongGoodOnesFailsAloneAndNamesItself) {
    const std::string walk = bvhPath("walk01_zxy.bvh");           // 101 frames at 24 fps.
    const std::string tiny = bvhPath("sinusoidal_tiny_xyz.bvh");  // 120 frames at 60 fps.
    const std::string bad = skeltest::writeTmp("bad.take.bvh", "HIERARCHY\nROOT\n");
    const std::string missing = skeltest::tmpPath("missing.bvh");
    const std::string out = skeltest::tmpPath("videos");
    fs::remove_all(out);
    const CliRun r = cli("render --each " + walk + " " + bad + " " + tiny + " " + missing +
                         " --size 64x48 --fps 12 -o " + out);
    EXPECT_EQ(r.status, 1);
    // One line a good file on stdout, in whichever order they ended.
    EXPECT_EQ(sortedLines(r.out),
              (std::vector<std::string>{out + "/sinusoidal_tiny_xyz.mp4: 24 frames at 12 fps, 2 s",
                                        out + "/walk01_zxy.mp4: 51 frames at 12 fps, 4.25 s"}));
    // One line a bad file on stderr, naming it, and the count.
    const std::vector<std::string> err = sortedLines(r.err);
    ASSERT_EQ(err.size(), 3u) << r.err;
    EXPECT_EQ(err[0].rfind(bad + ":2:", 0), 0u) << err[0];
    EXPECT_EQ(err[1].rfind(missing + ": error: ", 0), 0u) << err[1];
    EXPECT_EQ(err[2], "skeleton-cli: error: 2 of 4 files failed");
    // The good ones written, nothing for the bad ones, no temporary file.
    EXPECT_EQ(sortedFiles(out),
              (std::vector<std::string>{"sinusoidal_tiny_xyz.mp4", "walk01_zxy.mp4"}));
    EXPECT_EQ(skeltest::readVideo(out + "/walk01_zxy.mp4").frames, 51);
    EXPECT_EQ(skeltest::readVideo(out + "/sinusoidal_tiny_xyz.mp4").frames, 24);
}

TEST(CliEach, PngWritesEachFilesPictureOrFolderOfFrames) {
    const std::string walk = bvhPath("walk01_zxy.bvh");
    const std::string out = skeltest::tmpPath("pictures");
    fs::remove_all(out);  // An earlier run's.
    const std::string each = "render --each " + walk + " " + bvhPath("cmu_01_01_zyx.bvh") +
                             " --size 64x48 --video png -o " + out;
    ASSERT_EQ(cli(each).status, 0);
    EXPECT_EQ(sortedFiles(out), (std::vector<std::string>{"cmu_01_01_zyx.png", "walk01_zxy.png"}));
    ASSERT_EQ(cli(each + " --frames 0:2").status, 0);
    EXPECT_EQ(sortedFiles(out + "/walk01_zxy"),
              (std::vector<std::string>{"frame_00000.png", "frame_00001.png", "frame_00002.png"}));
    // Frame 0 of the sequence is the picture.
    skel::Image picture, frame;
    skel::Diagnostic diag;
    ASSERT_TRUE(skel::readPng(out + "/walk01_zxy.png", picture, diag)) << diag.str();
    ASSERT_TRUE(skel::readPng(out + "/walk01_zxy/frame_00000.png", frame, diag)) << diag.str();
    EXPECT_EQ(picture.rgba, frame.rgba);
}

TEST(CliEach, BadUsageIsOneLineAndStartsNothing) {
    const std::string walk = bvhPath("walk01_zxy.bvh");
    const std::string out = skeltest::tmpPath("none");
    for (const std::string& args : {
             "render --each " + walk + " ./walk01_zxy.bvh -o " + out,  // Both OUT/walk01_zxy.mp4.
             "render --each " + walk + " --video gif -o " + out,
             "render " + walk + " --each " + walk + " -o " + out,
             "render --each " + walk + " -o -",
             "render --each " + walk + " -o " + out + ".mp4",  // A file's name, not a folder's.
             "render --each - -o " + out,
             "render " + walk + " --video png -o " + out,  // --video without --each.
             // The render's own usage error, said once for all.
             "render --each " + walk + " " + walk + ".copy --time 1 -o " + out,
         }) {
        const CliRun r = cli(args);
        EXPECT_TRUE(isUsageError(r)) << args;
        EXPECT_FALSE(fs::exists(out) && !fs::is_empty(out)) << args;
    }
    EXPECT_FALSE(fs::exists(out + ".mp4"));
}

}  // namespace
