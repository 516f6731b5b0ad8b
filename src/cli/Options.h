// The render command's options: their text as typed, their ranges, and the
// one message every bad value gets ("--zoom '100' is out of range: expected
// ..."), so that each range is written once, here.
#pragma once

#include <string>

#include "render/Camera.h"
#include "video/VideoWriter.h"

namespace skel::cli {

// The largest --pan, in view units (model units at zoom 1). The view is
// about 2.07 units tall at the root's distance: 20 moves the root ten view
// heights away, past where any model that fits the view is seen, while any
// further only makes an empty picture.
inline constexpr float kMaxPan = 20.0f;
// --rotate: one turn either way about each axis, in degrees.
inline constexpr float kMaxAngle = 360.0f;

inline constexpr const char* kSizeHelp =
    "Image size WIDTHxHEIGHT, each side 1 to the renderer's "
    "limit (16384 with llvmpipe)";
inline constexpr const char* kRotateHelp =
    "View rotation X,Y,Z about the root, each -360 to 360 degrees (R = Rz*Ry*Rx)";
inline constexpr const char* kZoomHelp = "Scale about the root, 0.02 to 50 (1 = as loaded)";
inline constexpr const char* kViewHelp =
    "Camera preset front, side or top (the window's keys 1, 3, 7); instead of --rotate";
inline constexpr const char* kOrthoHelp =
    "Orthographic view (the window's key 5): sizes do not shrink with depth";
inline constexpr const char* kPanHelp =
    "Screen-space translation X,Y in view units (model units at zoom 1), each -20 to 20";

// The options as typed (CLI11 only splits the words), with their defaults.
struct RenderText {
    std::string size = "800x600";
    std::string rotate = "0,0,0";
    std::string zoom = "1";
    std::string pan = "0,0";
    std::string view;    // --view front|side|top: a preset instead of --rotate.
    bool ortho = false;  // --ortho: Camera's orthographic lens.
};

struct RenderSettings {
    std::string sizeText;
    int width = 0;
    int height = 0;
    render::ViewState view;
};

// Which moment of a clip a command shows, as typed: --frame N or --time T
// (at most one), or for render --frames A:B[:STEP]; and --up.
struct MomentText {
    std::string frame;
    std::string time;
    std::string frames;
    std::string up = "y";
};

struct Moment {
    enum class Kind { kFirstFrame, kFrame, kTime, kSequence };
    Kind kind = Kind::kFirstFrame;
    int frame = 0;      // kFrame; kSequence: the first
    int last = 0;       // kSequence: the last, included
    int step = 1;       // kSequence
    double time = 0.0;  // kTime, in seconds
    render::UpAxis up = render::UpAxis::kY;
};

// render's video options as typed (--fps, --time-range, --quality, --audio,
// --audio-offset), and checked. They apply to a .mp4 or .mkv output only.
struct VideoText {
    std::string fps;
    std::string timeRange;
    std::string quality;
    std::string audio;
    std::string audioOffset;
    std::string format;  // --format, for -o -
};

struct VideoOptions {
    double fps = 0.0;  // 0: the clip's rate, at most kMaxDefaultFps
    bool hasRange = false;
    double start = 0.0;  // hasRange: seconds from the first frame
    double end = 0.0;    // hasRange: included when a frame falls on it
    int crf = video::kDefaultCrf;
    std::string audio;         // A sound file, or "" for none.
    double audioOffset = 0.0;  // The video time of the sound's start, in seconds.
    std::string format;        // --format as typed ("" for none).
};

// The default --fps is the clip's rate, capped here (a 120 fps capture makes
// a 60 fps video of the same length).
inline constexpr double kMaxDefaultFps = video::kMaxDefaultFps;
// --audio-offset: a day either way, in seconds.
inline constexpr double kMaxAudioOffset = 86400.0;
// --fps: from 1 to this.
inline constexpr double kMaxFps = 240.0;

// Checks the video options as text: "" when good, else the usage message.
std::string parseVideo(const VideoText& text, VideoOptions& out);

// The extension of the last component of `path`, lower case and without
// its dot ("mp4" for "out/Walk.MP4"); "" when it has none.
std::string extensionOf(const std::string& path);

// What render writes to `output`: `format` (--format: png, mp4 or mkv) for
// standard output when given, else the output's extension (""; for
// standard output a PNG).
std::string outputFormat(const std::string& output, const std::string& format);

// The usage message of a --format (only for standard output, and only png,
// mp4 or mkv), or "".
std::string checkFormat(const std::string& output, const std::string& format);

// Checks the moment's options as text. "" when good, else the usage message.
std::string parseMoment(const MomentText& text, Moment& out);

// Checks every option and fills `out`. Returns "" when all are good, or the
// usage message of the first bad one, which names its range. The size is
// checked against headless::kMaxImageSize; the renderer's own limit may be
// smaller (sizeError).
std::string parseRender(const RenderText& text, RenderSettings& out);

// The message for a --size outside 1..maxSide.
std::string sizeError(const std::string& text, int maxSide);

}  // namespace skel::cli
