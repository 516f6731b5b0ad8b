// Where a video goes: -o - streams it to standard output (--format mp4,
// fragmented, or mkv; a PNG by default), and a write failing mid-encode
// leaves no file at the target and an old one as it was.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "CliRun.h"
#include "TestUtil.h"
#include "image/Image.h"
#include "video/ToneWav.h"
#include "video/VideoRead.h"

namespace {

namespace fs = std::filesystem;
using skeltest::bvhPath;

TEST(CliVideoOutput, StandardOutputTakesAStreamByFormat) {
    const std::string walk = bvhPath("walk01_zxy.bvh");  // 101 frames at 24 fps.
    const std::string wav = skeltest::tmpPath("tone.wav");
    skeltest::writeToneWav(wav, 1.0, 48000, 1);
    for (const std::string format : {"mp4", "mkv"}) {
        const std::string out = skeltest::tmpPath("stream." + format);
        // Through a pipe, so that the writer cannot seek back.
        const CliRun r = cli("render " + walk + " --size 64x48 --fps 12 --audio " + wav +
                             " --format " + format + " -o - | cat > " + out);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "");
        const skeltest::VideoInfo video = skeltest::readVideo(out);
        ASSERT_EQ(video.error, "") << format;
        EXPECT_EQ(video.frames, 51) << format;
        EXPECT_EQ(video.width, 64);
        EXPECT_EQ(video.format.find(format == "mp4" ? "mp4" : "matroska") != std::string::npos,
                  true)
            << video.format;
        const skeltest::AudioInfo audio = skeltest::readAudio(out);
        ASSERT_EQ(audio.error, "") << format;
        EXPECT_NEAR(static_cast<double>(audio.samples.size()) / audio.sampleRate, 51.0 / 12.0, 0.05)
            << format;
    }
    // The default for -, and --format png: a PNG.
    for (const std::string format : {"", " --format png"}) {
        const std::string out = skeltest::tmpPath("stream.png");
        ASSERT_EQ(cli("render " + walk + " --size 64x48" + format + " -o - > " + out).status, 0);
        skel::Image image;
        skel::Diagnostic diag;
        EXPECT_TRUE(skel::readPng(out, image, diag)) << diag.str();
        EXPECT_EQ(image.width, 64);
    }
    // --format is for - only, and only what render writes.
    EXPECT_TRUE(
        isUsageError(cli("render " + walk + " --format mp4 -o " + skeltest::tmpPath("x.mp4"))));
    EXPECT_TRUE(isUsageError(cli("render " + walk + " --format gif -o - > /dev/null")));
    EXPECT_FALSE(fs::exists(skeltest::tmpPath("x.mp4")));
}

// skeleton-cli `args`, its files at most `limit` bytes (RLIMIT_FSIZE, as
// `ulimit -f` sets it: skeleton-cli ignores SIGXFSZ, so a write past it
// fails with EFBIG, as on a full disk), its stderr to `err`.
int runLimited(const std::vector<std::string>& args, rlim_t limit, const std::string& err) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::signal(SIGXFSZ, SIG_DFL);  // As a shell leaves it.
        const rlimit rl{limit, limit};
        ::setrlimit(RLIMIT_FSIZE, &rl);
        const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, STDERR_FILENO);
        static std::string cliPath = SKELETON_CLI;
        std::vector<std::string> copy = args;
        std::vector<char*> argv{cliPath.data()};
        for (std::string& a : copy) {
            argv.push_back(a.data());
        }
        argv.push_back(nullptr);
        ::execv(cliPath.c_str(), argv.data());
        ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CliVideoOutput, AWriteFailingMidEncodeLeavesNoFileAndKeepsAnOldOne) {
    const std::string dir = skeltest::tmpPath("full");
    fs::create_directories(dir);
    const std::string out = dir + "/video.mp4";
    const std::string err = skeltest::tmpPath("stderr.txt");
    for (const bool old : {false, true}) {
        fs::remove(out);
        if (old) {
            std::ofstream(out) << "old";
        }
        // A few frames fit in 16 KiB; ten seconds at 160x120 do not.
        const int status = runLimited({"render", bvhPath("cmu_01_01_zyx.bvh"), "--size", "160x120",
                                       "--time-range", "0:10", "-o", out},
                                      16 * 1024, err);
        EXPECT_EQ(status, 1);
        EXPECT_EQ(skeltest::readAll(err).rfind(out + ": error: ", 0), 0u) << skeltest::readAll(err);
        EXPECT_NE(skeltest::readAll(err).find("File too large"), std::string::npos)
            << skeltest::readAll(err);
        std::vector<std::string> files;
        for (const auto& entry : fs::directory_iterator(dir)) {
            files.push_back(entry.path().filename().string());
        }
        EXPECT_EQ(files, old ? std::vector<std::string>{"video.mp4"} : std::vector<std::string>{});
        if (old) {
            EXPECT_EQ(skeltest::readAll(out), "old");
        }
    }
}

}  // namespace
