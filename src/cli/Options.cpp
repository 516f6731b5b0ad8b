#include "cli/Options.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>

#include "headless/OffscreenRender.h"
#include "skeleton/formats/Files.h"

namespace skel::cli {

namespace {

enum class Parsed { Good, Invalid, OutOfRange };

// `text` as exactly `count` comma-separated finite numbers, each in [lo, hi].
Parsed parseNumbers(const std::string& text, std::size_t count, float lo, float hi,
                    std::vector<float>& out) {
    out.clear();
    const char* p = text.data();
    const char* end = p + text.size();
    bool inRange = true;
    for (;;) {
        float v = 0.0f;
        const auto r = std::from_chars(p, end, v);
        if (r.ec == std::errc::result_out_of_range) {
            inRange = false;  // Beyond a float's range: out of range too.
        } else if (r.ec != std::errc() || r.ptr == p) {
            return Parsed::Invalid;
        }
        inRange = inRange && std::isfinite(v) && v >= lo && v <= hi;
        out.push_back(v);
        p = r.ptr;
        if (p == end) {
            break;
        }
        if (*p != ',' || out.size() == count) {
            return Parsed::Invalid;
        }
        ++p;
    }
    if (out.size() != count) {
        return Parsed::Invalid;
    }
    return inRange ? Parsed::Good : Parsed::OutOfRange;
}

std::string message(const char* option, const std::string& text, Parsed why,
                    const std::string& expected) {
    return std::string(option) + " '" + text + "' is " +
           (why == Parsed::Invalid ? "invalid" : "out of range") + ": expected " + expected;
}

// "0.02" rather than "0.020000", for the ranges in messages.
std::string shortText(float v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string sizeExpected(int maxSide) {
    return "WIDTHxHEIGHT, each side 1 to " + std::to_string(maxSide) + " pixels (e.g. 800x600)";
}

}  // namespace

namespace {

// A whole non-negative decimal integer within an int.
bool parseIndex(std::string_view text, int& out) {
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, out);
    return !text.empty() && r.ec == std::errc() && r.ptr == end && out >= 0;
}

}  // namespace

std::string parseMoment(const MomentText& text, Moment& out) {
    const int given = !text.frame.empty() + !text.time.empty() + !text.frames.empty();
    if (given > 1) {
        return "--frame, --time and --frames choose the same thing: give one of them";
    }
    if (!text.frame.empty()) {
        if (!parseIndex(text.frame, out.frame)) {
            return "--frame '" + text.frame + "' is invalid: expected a frame number, 0 or more";
        }
        out.kind = Moment::Kind::kFrame;
    }
    if (!text.time.empty()) {
        std::vector<float> t;
        if (const Parsed p = parseNumbers(text.time, 1, 0.0f, 1e9f, t); p != Parsed::Good) {
            return message("--time", text.time, p, "seconds from the first frame, 0 or more");
        }
        out.kind = Moment::Kind::kTime;
        out.time = t[0];
    }
    if (!text.frames.empty()) {
        const std::string& s = text.frames;
        const auto colon = s.find(':');
        const auto second = colon == std::string::npos ? colon : s.find(':', colon + 1);
        const std::string_view view(s);
        bool ok =
            colon != std::string::npos && parseIndex(view.substr(0, colon), out.frame) &&
            parseIndex(view.substr(colon + 1, second == std::string::npos ? std::string::npos
                                                                          : second - colon - 1),
                       out.last);
        out.step = 1;
        if (ok && second != std::string::npos) {
            ok = parseIndex(view.substr(second + 1), out.step) && out.step >= 1;
        }
        if (ok && out.last < out.frame) {
            return "--frames '" + s + "' is reversed: LAST " + std::to_string(out.last) +
                   " is before FIRST " + std::to_string(out.frame) + " (expected FIRST <= LAST)";
        }
        if (!ok) {
            return "--frames '" + s +
                   "' is invalid: expected FIRST:LAST or FIRST:LAST:STEP, frame numbers with "
                   "FIRST <= LAST and STEP >= 1 (e.g. 0:299)";
        }
        out.kind = Moment::Kind::kSequence;
    }
    if (text.up == "y" || text.up == "Y") {
        out.up = render::UpAxis::kY;
    } else if (text.up == "z" || text.up == "Z") {
        out.up = render::UpAxis::kZ;
    } else {
        return "--up '" + text.up + "' is invalid: expected y or z";
    }
    return "";
}

std::string parseVideo(const VideoText& text, VideoOptions& out) {
    std::vector<float> v;
    if (!text.fps.empty()) {
        if (const Parsed p = parseNumbers(text.fps, 1, 1.0f, static_cast<float>(kMaxFps), v);
            p != Parsed::Good) {
            return message("--fps", text.fps, p,
                           "frames a second, from 1 to " + shortText(static_cast<float>(kMaxFps)));
        }
        out.fps = v[0];
    }
    if (!text.timeRange.empty()) {
        const std::string& s = text.timeRange;
        const auto colon = s.find(':');
        std::vector<float> end;
        const bool ok = colon != std::string::npos &&
                        parseNumbers(s.substr(0, colon), 1, 0.0f, 1e9f, v) == Parsed::Good &&
                        parseNumbers(s.substr(colon + 1), 1, 0.0f, 1e9f, end) == Parsed::Good &&
                        v[0] <= end[0];
        if (!ok) {
            return "--time-range '" + s +
                   "' is invalid: expected START:END in seconds from the first frame, 0 <= "
                   "START <= END (e.g. 1.5:4)";
        }
        out.hasRange = true;
        out.start = v[0];
        out.end = end[0];
    }
    if (!text.quality.empty()) {
        const bool ok = parseIndex(text.quality, out.crf) && out.crf >= video::kMinCrf &&
                        out.crf <= video::kMaxCrf;
        if (!ok) {
            return "--quality '" + text.quality + "' is invalid: expected x264's CRF, a whole " +
                   "number from " + std::to_string(video::kMinCrf) + " (lossless) to " +
                   std::to_string(video::kMaxCrf) + " (worst)";
        }
    }
    if (!text.audioOffset.empty()) {
        const auto max = static_cast<float>(kMaxAudioOffset);
        if (const Parsed p = parseNumbers(text.audioOffset, 1, -max, max, v); p != Parsed::Good) {
            return message("--audio-offset", text.audioOffset, p,
                           "seconds, from -" + shortText(max) + " to " + shortText(max));
        }
        out.audioOffset = v[0];
    }
    out.audio = text.audio;
    out.format = text.format;
    return "";
}

std::string outputFormat(const std::string& output, const std::string& format) {
    return isStandardOutput(output) && !format.empty() ? format : extensionOf(output);
}

std::string checkFormat(const std::string& output, const std::string& format) {
    if (format.empty()) {
        return "";
    }
    if (!isStandardOutput(output)) {
        return "--format is for -o - (standard output): a file's format is its extension";
    }
    if (format != "png" && format != "mp4" && format != "mkv") {
        return "--format '" + format + "' is not one render writes: expected png, mp4 or mkv";
    }
    return "";
}

std::string extensionOf(const std::string& path) {
    const auto slash = path.rfind('/');
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    const auto dot = name.rfind('.');
    if (dot == std::string::npos || dot == 0) {
        return "";  // "out", or a hidden file's name (".png").
    }
    std::string ext = name.substr(dot + 1);
    for (char& c : ext) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return ext;
}

std::string sizeError(const std::string& text, int maxSide) {
    return message("--size", text, Parsed::OutOfRange, sizeExpected(maxSide));
}

std::string parseRender(const RenderText& text, RenderSettings& out) {
    const int maxSide = headless::kMaxImageSize;
    {
        const std::string& s = text.size;
        const auto x = s.find('x');
        const char* begin = s.data();
        const char* end = begin + s.size();
        int w = 0, h = 0;
        const auto rw = std::from_chars(begin, begin + (x == std::string::npos ? 0 : x), w);
        const auto rh = x == std::string::npos ? rw : std::from_chars(begin + x + 1, end, h);
        const bool numbers = x != std::string::npos && rw.ptr == begin + x && rh.ptr == end &&
                             x > 0 && x + 1 < s.size();
        const bool fit = rw.ec == std::errc() && rh.ec == std::errc() && w >= 1 && h >= 1 &&
                         w <= maxSide && h <= maxSide;
        // "-5x600" and "99999999999x1" are numbers, out of range.
        if (!numbers || !fit) {
            return message("--size", s, numbers ? Parsed::OutOfRange : Parsed::Invalid,
                           sizeExpected(maxSide));
        }
        out.sizeText = s;
        out.width = w;
        out.height = h;
    }
    std::vector<float> rotate, zoom, pan;
    const std::string angle = shortText(kMaxAngle);
    if (const Parsed p = parseNumbers(text.rotate, 3, -kMaxAngle, kMaxAngle, rotate);
        p != Parsed::Good) {
        return message("--rotate", text.rotate, p,
                       "X,Y,Z in degrees, each from -" + angle + " to " + angle);
    }
    using render::ViewState;
    if (const Parsed p = parseNumbers(text.zoom, 1, ViewState::kMinZoom, ViewState::kMaxZoom, zoom);
        p != Parsed::Good) {
        return message("--zoom", text.zoom, p,
                       "a scale from " + shortText(ViewState::kMinZoom) + " to " +
                           shortText(ViewState::kMaxZoom) + ", as in the window");
    }
    const std::string panLimit = shortText(kMaxPan);
    if (const Parsed p = parseNumbers(text.pan, 2, -kMaxPan, kMaxPan, pan); p != Parsed::Good) {
        return message("--pan", text.pan, p,
                       "X,Y in view units, each from -" + panLimit + " to " + panLimit);
    }
    out.view = render::viewFromEuler(glm::vec3(rotate[0], rotate[1], rotate[2]), zoom[0]);
    if (!text.view.empty()) {
        render::ViewPreset preset;
        if (!render::viewPresetFromName(text.view, preset)) {
            return "--view '" + text.view + "' is invalid: expected front, side or top";
        }
        if (text.rotate != RenderText{}.rotate) {
            return "--view " + text.view + " and --rotate " + text.rotate +
                   " both turn the view: give one";
        }
        out.view = render::presetView(preset, false);
        out.view.zoom = zoom[0];
    }
    out.view.orthographic = text.ortho;
    out.view.pan = glm::vec2(pan[0], pan[1]);
    return "";
}

}  // namespace skel::cli
