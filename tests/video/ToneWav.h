// A generated sound for the tests: a 16-bit PCM WAV file of a 440 Hz sine at
// half of full scale (RMS about 0.35), silent before `toneFrom` seconds.
#pragma once

#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>

namespace skeltest {

inline void writeToneWav(const std::string& path, double seconds, int rate, int channels,
                         double toneFrom = 0.0) {
    const auto frames = static_cast<std::uint32_t>(std::lround(seconds * rate));
    const std::uint32_t bytes = frames * static_cast<std::uint32_t>(channels) * 2;
    std::string wav;
    const auto put = [&wav](std::uint32_t v, int size) {
        for (int i = 0; i < size; ++i) {
            wav.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
        }
    };
    wav += "RIFF";
    put(36 + bytes, 4);
    wav += "WAVEfmt ";
    put(16, 4);
    put(1, 2);  // PCM
    put(static_cast<std::uint32_t>(channels), 2);
    put(static_cast<std::uint32_t>(rate), 4);
    put(static_cast<std::uint32_t>(rate * channels * 2), 4);
    put(static_cast<std::uint32_t>(channels * 2), 2);
    put(16, 2);
    wav += "data";
    put(bytes, 4);
    for (std::uint32_t i = 0; i < frames; ++i) {
        const double t = static_cast<double>(i) / rate;
        const double v = t < toneFrom ? 0.0 : 0.5 * std::sin(2.0 * M_PI * 440.0 * t);
        const auto sample = static_cast<std::int16_t>(std::lround(v * 32767.0));
        for (int c = 0; c < channels; ++c) {
            put(static_cast<std::uint16_t>(sample), 2);
        }
    }
    std::ofstream(path, std::ios::binary) << wav;
}

}  // namespace skeltest
