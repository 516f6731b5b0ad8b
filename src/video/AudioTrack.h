// AudioTrack: a video's sound, read from any file libavformat reads (its
// best audio stream), resampled with libswresample and encoded as AAC with
// FFmpeg's native "aac" encoder into a stream of the video's muxer. Only
// VideoWriter uses it; it knows nothing of pictures.
//
// Time: the file's sample 0 plays at video time `offset` seconds. A positive
// offset puts that much silence first; a negative one skips the file's first
// -offset seconds. The track is as long as the video (encodeUntil and finish
// say how long that is so far): a longer file is cut, a shorter one is
// followed by silence.
//
// The sample rate is the file's when AAC has it (8 to 96 kHz), 48 kHz
// otherwise; one channel stays one, more become stereo. Memory is bounded:
// samples are decoded only as far as the video has come.
//
// Messages: a file that cannot be read or decoded names the audio file
// ("AUDIO: error: cannot read the audio: ..."); an encoder failure names
// `videoPath`.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "skeleton/formats/Diagnostic.h"

struct AVFormatContext;

namespace skel::video {

class AudioTrack {
  public:
    AudioTrack();
    ~AudioTrack();  // Frees everything; the stream added stays `output`'s.
    AudioTrack(const AudioTrack&) = delete;
    AudioTrack& operator=(const AudioTrack&) = delete;

    // Opens `path` for decoding and adds an AAC stream, its encoder open, to
    // `output` (before its header is written). False, with `diag` filled, when
    // the file has no audio libavformat can decode or the encoder fails.
    bool open(const std::string& path, double offset, AVFormatContext* output,
              const std::string& videoPath, Diagnostic& diag);

    // Encodes and writes (av_interleaved_write_frame) the whole AAC frames
    // that end by video time `seconds`.
    bool encodeUntil(double seconds, Diagnostic& diag);

    // Encodes the track up to exactly `seconds` (the video's length), then
    // what the encoder holds back.
    bool finish(double seconds, Diagnostic& diag);

    // The output rate, in samples a second.
    int sampleRate() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace skel::video
