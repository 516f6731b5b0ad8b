// render --audio FILE [--audio-offset S]: the sound track of a video, read
// back with libavformat. The track is the motion's length whatever the
// file's, and the tone sits where the offset puts it.
#include <gtest/gtest.h>

#include <filesystem>

#include "CliRun.h"
#include "TestUtil.h"
#include "video/ToneWav.h"
#include "video/VideoRead.h"

namespace {

namespace fs = std::filesystem;
using skeltest::bvhPath;

// Half-scale sine: RMS 0.35; AAC's silence: well under 0.01.
constexpr double kTone = 0.2;
constexpr double kSilence = 0.01;
// One AAC frame at the lowest rate used, and a little: how far a track's
// length may be from the video's.
constexpr double kLengthTolerance = 0.05;

TEST(CliAudio, TheTrackIsTheMotionsLengthWithTheToneWhereTheOffsetPutsIt) {
    struct Case {
        const char* name;
        double seconds;  // The WAV's length ...
        int rate;        // ... rate, channels, and where its tone starts.
        int channels;
        double toneFrom;
        std::string offset;
        int expectRate;             // The track's rate: the file's, or 48 kHz when AAC has not it.
        double toneStart, toneEnd;  // Where the video's tone is, in video seconds.
    };
    const double video = 61.0 / 30.0;  // --time-range 0:2 at 30 fps.
    for (const Case& c : {
             // Longer than the motion: cut at the video's end.
             Case{"long.mp4", 30.0, 44100, 2, 0.0, "", 44100, 0.0, video},
             // Shorter: silence after it.
             Case{"short.mp4", 1.0, 22050, 1, 0.0, "", 22050, 0.0, 1.0},
             // Starting half a second in.
             Case{"later.mp4", 1.0, 22050, 1, 0.0, "0.5", 22050, 0.5, 1.5},
             // A recording that starts a second early: its first second skipped.
             Case{"earlier.mkv", 3.0, 50000, 2, 1.0, "-1", 48000, 0.0, video},
         }) {
        const std::string wav = skeltest::tmpPath(std::string(c.name) + ".wav");
        skeltest::writeToneWav(wav, c.seconds, c.rate, c.channels, c.toneFrom);
        const std::string out = skeltest::tmpPath(c.name);
        const std::string offset = c.offset.empty() ? "" : " --audio-offset " + c.offset;
        const CliRun r =
            cli("render " + bvhPath("cmu_01_01_zyx.bvh") +
                " --size 64x48 --time-range 0:2 --fps 30 --audio " + wav + offset + " -o " + out);
        ASSERT_EQ(r.status, 0) << c.name << ": " << r.err;
        EXPECT_EQ(r.err, "");
        EXPECT_EQ(skeltest::readVideo(out).frames, 61) << c.name;
        const skeltest::AudioInfo audio = skeltest::readAudio(out);
        ASSERT_EQ(audio.error, "") << c.name;
        EXPECT_EQ(audio.codec, "aac");
        EXPECT_EQ(audio.sampleRate, c.expectRate) << c.name;
        EXPECT_EQ(audio.channels, c.channels) << c.name;
        if (audio.duration >= 0) {  // Matroska states no stream length.
            EXPECT_NEAR(audio.duration, video, kLengthTolerance) << c.name;
        }
        const double decoded = static_cast<double>(audio.samples.size()) / audio.sampleRate;
        EXPECT_NEAR(decoded, video, kLengthTolerance) << c.name;
        // Away from the edges by a tenth of a second (AAC smears an edge).
        EXPECT_LT(skeltest::rms(audio, 0.0, c.toneStart - 0.1), kSilence) << c.name;
        EXPECT_GT(skeltest::rms(audio, c.toneStart + 0.1, c.toneEnd - 0.1), kTone) << c.name;
        EXPECT_LT(skeltest::rms(audio, c.toneEnd + 0.1, video), kSilence) << c.name;
    }
}

// A scene of several files writes its video through the same writer: the
// sound is there too, the motion's length.
TEST(CliAudio, AScenesVideoHasTheSoundToo) {
    const std::string wav = skeltest::tmpPath("scene.wav");
    skeltest::writeToneWav(wav, 30.0, 44100, 1, 0.0);
    const std::string out = skeltest::tmpPath("scene-sound.mp4");
    const CliRun r =
        cli("render " + bvhPath("cmu_01_01_zyx.bvh") + " " + bvhPath("walk01_zxy.bvh") +
            " --size 64x48 --time-range 0:2 --fps 30 --audio " + wav + " -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(skeltest::readVideo(out).frames, 61);
    const skeltest::AudioInfo audio = skeltest::readAudio(out);
    ASSERT_EQ(audio.error, "");
    EXPECT_EQ(audio.codec, "aac");
    const double decoded = static_cast<double>(audio.samples.size()) / audio.sampleRate;
    EXPECT_NEAR(decoded, 61.0 / 30.0, kLengthTolerance);
    EXPECT_GT(skeltest::rms(audio, 0.1, 1.9), kTone);
}

TEST(CliAudio, ABadSoundFileIsOneLineNamingItAndWritesNothing) {
    const std::string dir = skeltest::tmpDir();
    const std::string out = skeltest::tmpPath("bad.mp4");
    const std::string bvh = bvhPath("cmu_01_01_zyx.bvh");
    const std::string missing = skeltest::tmpPath("missing.wav");
    const std::string render = "render " + bvh + " --size 64x48 --time-range 0:1 -o " + out;
    for (const auto& [audio, words] : std::vector<std::pair<std::string, std::string>>{
             {bvh, "cannot read the audio: Invalid data found when processing input"},
             {missing, "cannot read the audio: No such file or directory"},
             {dir, "cannot read the audio: "},
         }) {
        const CliRun r = cli(render + " --audio " + audio);
        EXPECT_EQ(r.status, 1) << audio;
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err.rfind(audio + ": error: " + words, 0), 0u) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        std::size_t files = 0;
        for (const auto& entry : fs::directory_iterator(dir)) {
            files += entry.path().filename().string().rfind("bad.mp4", 0) == 0 ? 1 : 0;
        }
        EXPECT_EQ(files, 0u) << audio;
    }
    // For a picture, and a bad offset: usage errors.
    EXPECT_TRUE(isUsageError(
        cli("render " + bvh + " --audio " + bvh + " -o " + skeltest::tmpPath("x.png"))));
    EXPECT_TRUE(isUsageError(cli(render + " --audio " + bvh + " --audio-offset 1e6")));
    EXPECT_TRUE(isUsageError(cli(render + " --audio " + bvh + " --audio-offset soon")));
}

}  // namespace
