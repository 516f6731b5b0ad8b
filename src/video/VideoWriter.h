// VideoWriter: RGBA frames of one size to an H.264 video, .mp4 or .mkv, with
// FFmpeg's libraries (libavformat, libavcodec, libswscale), with an optional
// AAC sound track (AudioTrack.h). It knows nothing of GL or of what the
// frames show.
//
// The file is written by skel::OutputFile's rules (Files.h): into a
// temporary file beside the target, renamed over it only when finish()
// succeeds. A writer destroyed, or discard()ed, before that leaves the target
// as it was and no temporary file. Every libav failure is one message naming
// the path and the step ("PATH: error: cannot encode the video: ...").
//
// The encoding: libx264 at kPreset, constant rate factor Settings::crf,
// yuv420p (so width and height must be even), colours converted and tagged
// as BT.709 with limited range, as players expect of H.264. libav's own log
// is silenced: what it reports comes back as this writer's messages.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "skeleton/formats/Diagnostic.h"

namespace skel::video {

enum class Container { kMp4, kMkv };

// A frame rate as a fraction: num / den frames a second, both positive.
struct Rate {
    int num = 30;
    int den = 1;
    double fps() const { return static_cast<double>(num) / den; }
};

// The rate for `fps` frames a second (> 0): a whole number when `fps` is
// within 0.01% of one, an NTSC rate (N*1000/1001) when within 0.01% of one,
// else the nearest fraction with both terms at most 1000000.
Rate rateFor(double fps);

// A clip's video rate by default: its own, capped here (a 120 fps capture
// makes a 60 fps video of the same length). The CLI's and the window's.
inline constexpr double kMaxDefaultFps = 60.0;

// How many frames start + k / rate (k = 0, 1, ...) there are up to `end`
// (end >= start): a frame within 1/10000 of a frame of the end is in, as
// options read as floats may miss it by that much.
std::int64_t framesBetween(double start, double end, Rate rate);

inline constexpr int kDefaultCrf = 20;  // Visually near lossless for these flat pictures.
inline constexpr int kMinCrf = 0;       // Lossless.
inline constexpr int kMaxCrf = 51;      // x264's worst.
inline constexpr const char* kPreset = "veryfast";  // Leaves a core for the renderer.

struct Settings {
    Container container = Container::kMp4;
    int width = 0;  // Even, 2 or more.
    int height = 0;
    Rate rate;
    int crf = kDefaultCrf;
    // A sound track (AudioTrack.h): any file libavformat reads, as AAC, its
    // sample 0 at video time audioOffset seconds, cut or padded with silence
    // to the video's length. "" for none.
    std::string audioPath;
    double audioOffset = 0.0;
};

// True when the installed libavcodec has the H.264 encoder this writer uses.
bool haveH264Encoder();

class VideoWriter {
  public:
    VideoWriter();
    ~VideoWriter();  // discard() unless finished.
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    // Opens `path` for a video by `settings`: checks the path, sets up the
    // encoder and writes the header. False, with `diag` filled and nothing
    // left behind, on failure.
    bool open(const std::string& path, const Settings& settings, Diagnostic& diag);

    // Encodes one frame: width * height RGBA pixels, rows top to bottom,
    // shown 1 / rate seconds after the one before (the first at time 0).
    bool write(const std::uint8_t* rgba, Diagnostic& diag);

    // Encodes what the encoder holds back, writes the trailer and renames the
    // file into place. False, with nothing at the target changed, on failure.
    bool finish(Diagnostic& diag);

    // Frees everything and removes the temporary file.
    void discard();

    // Frames written so far.
    std::int64_t frames() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace skel::video
