// VideoWriter, through the files it writes, read back with libavformat.
#include "video/VideoWriter.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "TestUtil.h"
#include "video/VideoRead.h"

namespace {

namespace fs = std::filesystem;
using skel::video::Container;
using skel::video::Rate;
using skel::video::Settings;
using skel::video::VideoWriter;

// A picture like the renderer's that moves with k: a light grey, gently
// shaded background and a light green square.
skel::Image testFrame(int width, int height, int k) {
    skel::Image image;
    image.width = width;
    image.height = height;
    image.rgba.resize(static_cast<std::size_t>(width) * height * 4);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * width + x) * 4];
            const bool square = x >= 8 + 2 * k && x < 24 + 2 * k && y >= 8 && y < 24;
            p[0] = static_cast<std::uint8_t>(square ? 153 : 200 + x / 2);
            p[1] = static_cast<std::uint8_t>(square ? 255 : 200 + y / 2);
            p[2] = static_cast<std::uint8_t>(square ? 153 : 230);
            p[3] = 255;
        }
    }
    return image;
}

Settings settings(Container container, int width, int height, Rate rate) {
    Settings s;
    s.container = container;
    s.width = width;
    s.height = height;
    s.rate = rate;
    return s;
}

// The files in `dir` (a writer's temporary files would be among them).
std::size_t filesIn(const std::string& dir) {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(dir), fs::directory_iterator{}));
}

bool write(const std::string& path, const Settings& s, int frames, skel::Diagnostic& d) {
    VideoWriter writer;
    if (!writer.open(path, s, d)) {
        return false;
    }
    for (int k = 0; k < frames; ++k) {
        if (!writer.write(testFrame(s.width, s.height, k).rgba.data(), d)) {
            return false;
        }
    }
    return writer.finish(d);
}

TEST(VideoWriter, TheEncoderIsInstalled) {
    EXPECT_TRUE(skel::video::haveH264Encoder());
}

TEST(VideoWriter, RatesAreWholeNtscOrFractions) {
    const auto rate = [](double fps) {
        const Rate r = skel::video::rateFor(fps);
        return std::to_string(r.num) + "/" + std::to_string(r.den);
    };
    EXPECT_EQ(rate(60), "60/1");
    EXPECT_EQ(rate(1 / 0.0083333), "120/1");  // The CMU clip's frame time.
    EXPECT_EQ(rate(1 / 0.033333), "30/1");
    EXPECT_EQ(rate(29.97), "30000/1001");
    EXPECT_EQ(rate(23.976), "24000/1001");
    EXPECT_EQ(rate(12.5), "25/2");
    EXPECT_EQ(rate(1 / 0.0416667), "24/1");
}

TEST(VideoWriter, WritesEveryFrameAtItsSizeAndRate) {
    struct Case {
        Container container;
        const char* name;
        Rate rate;
        int frames;
    };
    for (const Case& c : {Case{Container::kMp4, "a.mp4", {25, 1}, 10},
                          Case{Container::kMkv, "b.mkv", {30000, 1001}, 7},
                          Case{Container::kMp4, "c.mp4", {60, 1}, 1}}) {
        const std::string path = skeltest::tmpPath(c.name);
        skel::Diagnostic d;
        ASSERT_TRUE(write(path, settings(c.container, 64, 48, c.rate), c.frames, d)) << d.str();
        const skeltest::VideoInfo info = skeltest::readVideo(path, {0, c.frames - 1});
        ASSERT_EQ(info.error, "") << c.name;
        EXPECT_EQ(info.codec, "h264") << c.name;
        EXPECT_NE(info.format.find(c.container == Container::kMp4 ? "mp4" : "matroska"),
                  std::string::npos)
            << info.format;
        EXPECT_EQ(info.width, 64);
        EXPECT_EQ(info.height, 48);
        EXPECT_EQ(info.frames, c.frames) << c.name;
        EXPECT_NEAR(info.fps, c.rate.fps(), 1e-3) << c.name;
        EXPECT_NEAR(info.duration, c.frames / c.rate.fps(), 0.002) << c.name;
        ASSERT_EQ(info.kept.size(), c.frames > 1 ? 2u : 1u);
        EXPECT_GE(skeltest::psnr(info.kept.front(), testFrame(64, 48, 0)), 35.0) << c.name;
        EXPECT_GE(skeltest::psnr(info.kept.back(), testFrame(64, 48, c.frames - 1)), 35.0);
        // The frames differ: the last is not the first.
        if (c.frames > 1) {
            EXPECT_LT(skeltest::psnr(info.kept.back(), testFrame(64, 48, 0)), 30.0);
        }
    }
}

TEST(VideoWriter, AnOddSizeIsRefusedWithTheRule) {
    const std::string path = skeltest::tmpPath("odd.mp4");
    fs::remove(path);
    for (const auto& [w, h] : {std::pair{65, 48}, std::pair{64, 47}, std::pair{0, 48}}) {
        VideoWriter writer;
        skel::Diagnostic d;
        EXPECT_FALSE(writer.open(path, settings(Container::kMp4, w, h, {25, 1}), d));
        EXPECT_NE(d.str().find("needs an even width and height"), std::string::npos) << d.str();
    }
    EXPECT_FALSE(fs::exists(path));
    EXPECT_EQ(filesIn(skeltest::tmpDir()), 0u);
}

TEST(VideoWriter, NothingIsLeftUntilFinishedAndAnOldFileIsKept) {
    const std::string fresh = skeltest::tmpPath("fresh.mp4");
    const std::string old = skeltest::writeTmp("old.mp4", "old");
    for (const std::string& path : {fresh, old}) {
        skel::Diagnostic d;
        {
            VideoWriter writer;
            ASSERT_TRUE(writer.open(path, settings(Container::kMp4, 64, 48, {25, 1}), d))
                << d.str();
            for (int k = 0; k < 5; ++k) {
                ASSERT_TRUE(writer.write(testFrame(64, 48, k).rgba.data(), d)) << d.str();
            }
            EXPECT_EQ(filesIn(skeltest::tmpDir()), 2u);  // old.mp4 and the temporary file.
        }                                                // Destroyed unfinished.
        VideoWriter discarded;
        ASSERT_TRUE(discarded.open(path, settings(Container::kMkv, 64, 48, {25, 1}), d));
        ASSERT_TRUE(discarded.write(testFrame(64, 48, 0).rgba.data(), d));
        discarded.discard();
    }
    EXPECT_FALSE(fs::exists(fresh));
    EXPECT_EQ(skeltest::readAll(old), "old");
    EXPECT_EQ(filesIn(skeltest::tmpDir()), 1u);
    // Finished, it replaces the old file and keeps its permissions.
    fs::permissions(old, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    skel::Diagnostic d;
    ASSERT_TRUE(write(old, settings(Container::kMp4, 64, 48, {25, 1}), 3, d)) << d.str();
    EXPECT_EQ(skeltest::readVideo(old).frames, 3);
    EXPECT_EQ(fs::status(old).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    EXPECT_EQ(filesIn(skeltest::tmpDir()), 1u);
}

TEST(VideoWriter, AnUnwritablePathIsOneMessage) {
    skel::Diagnostic d;
    const std::string missing = skeltest::tmpPath("no-such-folder/out.mp4");
    EXPECT_FALSE(write(missing, settings(Container::kMp4, 64, 48, {25, 1}), 1, d));
    EXPECT_EQ(d.str(), missing + ": error: cannot write: No such file or directory");
    EXPECT_FALSE(write("/dev/full", settings(Container::kMp4, 64, 48, {25, 1}), 1, d));
    EXPECT_EQ(d.str(), "/dev/full: error: is a character device, not a file");
    const std::string dir = skeltest::tmpPath("a-folder.mp4");
    fs::create_directories(dir);
    EXPECT_FALSE(write(dir, settings(Container::kMp4, 64, 48, {25, 1}), 1, d));
    EXPECT_EQ(d.str(), dir + ": error: is a directory, not a file");
}

}  // namespace
