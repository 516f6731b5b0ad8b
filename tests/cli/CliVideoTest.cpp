// render -o OUT.mp4|OUT.mkv, through the real skeleton-cli, the videos read
// back with libavformat; and the rule every writer follows: the format by
// the output's extension.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "CliRun.h"
#include "TestUtil.h"
#include "video/VideoRead.h"

namespace {

namespace fs = std::filesystem;
using skeltest::bvhPath;

const std::string kCmu = "cmu_01_01_zyx.bvh";  // 2752 frames at 120 fps.

// The folder's files other than the stderr captures CliRun writes there.
std::vector<std::string> outputsIn(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("cli-stderr-", 0) != 0) {
            names.push_back(name);
        }
    }
    return names;
}

TEST(CliVideo, FramesRateAndLengthFollowTheOptions) {
    struct Case {
        std::string args;
        const char* name;
        int frames;
        double fps;
    };
    const std::string cmu = bvhPath(kCmu);
    const std::string walk = bvhPath("walk01_zxy.bvh");           // 101 frames at 24 fps.
    const std::string tiny = bvhPath("sinusoidal_tiny_xyz.bvh");  // 120 frames at 60 fps.
    for (const Case& c : {
             // The clip's rate capped at 60: frames at 0, 1/60, ... 0.5 s.
             Case{cmu + " --time-range 1:1.5", "capped.mp4", 31, 60.0},
             Case{cmu + " --time-range 0:0.5 --fps 30", "fps30.mp4", 16, 30.0},
             Case{cmu + " --time-range 0.25:0.5 --fps 24", "fps24.mkv", 7, 24.0},
             // Those frames at the clip's rate / STEP.
             Case{cmu + " --frames 0:40:4", "frames.mp4", 11, 30.0},
             // The whole clip at its own rate: 119 / 60 s.
             Case{tiny, "whole.mp4", 120, 60.0},
             Case{walk + " --fps 12", "walk.mkv", 51, 12.0},
         }) {
        const std::string out = skeltest::tmpPath(c.name);
        const CliRun r = cli("render " + c.args + " --size 160x120 -o " + out);
        ASSERT_EQ(r.status, 0) << c.args << ": " << r.err;
        EXPECT_EQ(r.err, "");
        const skeltest::VideoInfo info = skeltest::readVideo(out);
        ASSERT_EQ(info.error, "") << c.name;
        EXPECT_EQ(info.codec, "h264");
        EXPECT_EQ(info.width, 160);
        EXPECT_EQ(info.height, 120);
        EXPECT_EQ(info.frames, c.frames) << c.args;
        EXPECT_NEAR(info.fps, c.fps, 1e-3) << c.args;
        EXPECT_NEAR(info.duration, c.frames / c.fps, 0.002) << c.args;
        char fps[32];
        std::snprintf(fps, sizeof fps, "%g", c.fps);
        EXPECT_EQ(
            r.out.rfind(out + ": " + std::to_string(c.frames) + " frames at " + fps + " fps, ", 0),
            0u)
            << r.out;
    }
}

// --labels draws the labels into every frame of a video and a sequence as
// into the PNG of that frame.
TEST(CliVideo, LabelsAreInEveryFrameAsInThePng) {
    const std::string cmu = bvhPath(kCmu);
    const std::string size = " --size 320x240";
    const std::string video = skeltest::tmpPath("labels.mp4");
    const std::string folder = skeltest::tmpPath("labels-frames");
    // Text is the hardest part of these pictures for x264: at the default
    // CRF 20 a 320x240 frame of labels decodes to about 33 dB, at 10 above 35.
    fs::remove_all(folder);
    ASSERT_EQ(
        cli("render " + cmu + " --frames 900:902 --labels --quality 10" + size + " -o " + video)
            .status,
        0);
    ASSERT_EQ(
        cli("render " + cmu + " --frames 900:902 --labels" + size + " -o " + folder + "/").status,
        0);
    const skeltest::VideoInfo info = skeltest::readVideo(video, {0, 2});
    ASSERT_EQ(info.error, "");
    ASSERT_EQ(info.kept.size(), 2u);
    for (const int k : {0, 2}) {
        const std::string frame = std::to_string(900 + k);
        const std::string png = skeltest::tmpPath("labels-" + frame + ".png");
        const std::string bare = skeltest::tmpPath("bare-" + frame + ".png");
        ASSERT_EQ(
            cli("render " + cmu + " --frame " + frame + " --labels" + size + " -o " + png).status,
            0);
        ASSERT_EQ(cli("render " + cmu + " --frame " + frame + size + " -o " + bare).status, 0);
        skel::Image expected, unlabelled, sequenced;
        skel::Diagnostic d;
        ASSERT_TRUE(skel::readPng(png, expected, d)) << d.str();
        ASSERT_TRUE(skel::readPng(bare, unlabelled, d)) << d.str();
        ASSERT_TRUE(skel::readPng(folder + "/frame_00" + frame + ".png", sequenced, d)) << d.str();
        EXPECT_EQ(sequenced.rgba, expected.rgba) << "frame " << frame;
        const skel::Image& decoded = info.kept[k == 0 ? 0 : 1];
        EXPECT_GE(skeltest::psnr(decoded, expected), 35.0) << "frame " << frame;
        EXPECT_LT(skeltest::psnr(decoded, unlabelled), 35.0) << "frame " << frame;
    }
}

// Frame k is the motion at k / fps: what render --time k/fps draws.
TEST(CliVideo, FrameKIsTheMotionAtKOverFps) {
    const std::string cmu = bvhPath(kCmu);
    const std::string out = skeltest::tmpPath("k.mp4");
    const CliRun r = cli("render " + cmu + " --time-range 2:3 --fps 10 --size 320x240 -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const skeltest::VideoInfo info = skeltest::readVideo(out, {0, 3, 7, 10});
    ASSERT_EQ(info.error, "");
    ASSERT_EQ(info.kept.size(), 4u);
    const int ks[] = {0, 3, 7, 10};
    for (int i = 0; i < 4; ++i) {
        const std::string png = skeltest::tmpPath("k" + std::to_string(ks[i]) + ".png");
        const std::string time = std::to_string(2.0 + ks[i] / 10.0);
        ASSERT_EQ(cli("render " + cmu + " --time " + time + " --size 320x240 -o " + png).status, 0);
        skel::Image expected;
        skel::Diagnostic d;
        ASSERT_TRUE(skel::readPng(png, expected, d)) << d.str();
        EXPECT_GE(skeltest::psnr(info.kept[i], expected), 35.0) << "frame " << ks[i];
        // And not the neighbouring frame: the test can fail.
        if (i > 0) {
            EXPECT_LT(skeltest::psnr(info.kept[i - 1], expected), 35.0) << "frame " << ks[i];
        }
    }
}

TEST(CliVideo, BadOptionsAreOneLineAndWriteNothing) {
    const std::string cmu = bvhPath(kCmu);
    const std::string dir = skeltest::tmpDir();
    const std::string mp4 = skeltest::tmpPath("bad.mp4");
    const std::string render = "render " + cmu + " --size 160x120 ";
    for (const auto& [args, words] : std::vector<std::pair<std::string, std::string>>{
             {render + "-o " + skeltest::tmpPath("x.gif"),
              "--output '" + skeltest::tmpPath("x.gif") +
                  "' has an extension render does not write (.gif): expected .png, .mp4 or .mkv"},
             {"render " + cmu + " --size 161x120 -o " + mp4,
              "--size '161x120' is odd: H.264 in yuv420p needs an even width and height (e.g. "
              "162x120)"},
             {render + "--time-range 3:1 -o " + mp4,
              "--time-range '3:1' is invalid: expected START:END in seconds from the first "
              "frame, 0 <= START <= END (e.g. 1.5:4)"},
             {render + "--time-range 1 -o " + mp4, ""},
             {render + "--time-range a:b -o " + mp4, ""},
             {render + "--fps 0 -o " + mp4, ""},
             {render + "--quality 52 -o " + mp4, ""},
             {render + "--time 1 -o " + mp4, ""},
             {render + "--frames 0:10 --fps 30 -o " + mp4, ""},
             {render + "--fps 30 -o " + skeltest::tmpPath("x.png"), ""},
             {render + "--frames 0:10 -o " + skeltest::tmpPath("x.png"), ""},
             {"convert " + cmu + " -o " + skeltest::tmpPath("x.obj"),
              "--output '" + skeltest::tmpPath("x.obj") +
                  "' has an extension convert does not write (.obj): expected .bvh, .glb or .gltf"},
             {"mirror " + cmu + " -o " + skeltest::tmpPath("x.txt"), ""},
         }) {
        const CliRun r = cli(args);
        EXPECT_TRUE(isUsageError(r)) << args;
        const std::string command = args.substr(0, args.find(' '));
        if (!words.empty()) {
            EXPECT_EQ(r.err, "skeleton-cli: error: " + words + " (see 'skeleton-cli " + command +
                                 " --help')\n");
        }
        EXPECT_EQ(outputsIn(dir), std::vector<std::string>{}) << args;
    }
    // A span past the clip is bad input, naming the clip's.
    const CliRun past = cli(render + "--time-range 20:30 -o " + mp4);
    EXPECT_EQ(past.status, 1);
    EXPECT_EQ(past.err, cmu +
                            ": error: --time-range 20:30 is out of range: the clip lasts "
                            "22.9249 s (0..22.9249)\n");
    EXPECT_EQ(outputsIn(dir), std::vector<std::string>{});
}

TEST(CliVideo, ExtensionsAreReadWhateverTheirCase) {
    const std::string out = skeltest::tmpPath("upper.MKV");
    const CliRun r = cli("render " + bvhPath("pfnn_rest_crlf_zyx.bvh") +
                         " --size 64x48 --time-range 0:0.2 -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(skeltest::readVideo(out).format.find("matroska"), std::string::npos);
    const std::string bvh = skeltest::tmpPath("OUT.BVH");
    EXPECT_EQ(cli("convert " + bvhPath("pfnn_rest_crlf_zyx.bvh") + " -o " + bvh).status, 0);
    EXPECT_EQ(skeltest::readAll(bvh).rfind("HIERARCHY", 0), 0u);
}

// Starts skeleton-cli with `args` (no shell), its output to /dev/null.
pid_t start(const std::vector<std::string>& args) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        std::vector<char*> argv;
        static std::string cliPath = SKELETON_CLI;
        argv.push_back(cliPath.data());
        std::vector<std::string> copy = args;
        for (std::string& a : copy) {
            argv.push_back(a.data());
        }
        argv.push_back(nullptr);
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, STDOUT_FILENO);
        ::dup2(null, STDERR_FILENO);
        ::execv(cliPath.c_str(), argv.data());
        ::_exit(127);
    }
    return pid;
}

// True once a file whose name starts with `prefix` is in `dir`.
bool waitForFile(const std::string& dir, const std::string& prefix) {
    for (int i = 0; i < 1000; ++i) {
        for (const std::string& name : outputsIn(dir)) {
            if (name.rfind(prefix, 0) == 0) {
                return true;
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

// A signal while encoding: no file at the target, an old one kept, and no
// temporary file left; the process ends by the signal.
TEST(CliVideo, AnInterruptLeavesNoFileAndKeepsAnOldOne) {
    const std::string dir = skeltest::tmpDir();
    for (const int sig : {SIGTERM, SIGINT}) {
        for (const bool old : {false, true}) {
            const std::string out = skeltest::tmpPath("interrupted.mp4");
            fs::remove(out);
            if (old) {
                skeltest::writeTmp("interrupted.mp4", "old");
            }
            const pid_t pid = start({"render", bvhPath(kCmu), "--size", "160x120", "-o", out});
            ASSERT_GT(pid, 0);
            // The temporary file is there once encoding has begun.
            EXPECT_TRUE(waitForFile(dir, "interrupted.mp4.tmp"));
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            ::kill(pid, sig);
            int status = 0;
            ASSERT_EQ(::waitpid(pid, &status, 0), pid);
            EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;
            if (old) {
                EXPECT_EQ(skeltest::readAll(out), "old");
            } else {
                EXPECT_FALSE(fs::exists(out));
            }
            EXPECT_EQ(outputsIn(dir).size(), old ? 1u : 0u);
        }
    }
}

}  // namespace
