#include "video/AudioTrack.h"

#include <algorithm>
#include <cmath>

#include "video/AvError.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/audio_fifo.h>
#include <libavutil/channel_layout.h>
#include <libavutil/samplefmt.h>
#include <libswresample/swresample.h>
}

namespace skel::video {

namespace {

constexpr const char* kEncoderName = "aac";                   // FFmpeg's own.
constexpr AVSampleFormat kSampleFormat = AV_SAMPLE_FMT_FLTP;  // What it takes.
constexpr int kFallbackRate = 48000;
constexpr std::int64_t kBitsPerChannel = 96000;

// The input's rate when the encoder has it, else kFallbackRate.
int outputRate(const AVCodec* encoder, int inputRate) {
    for (const int* r = encoder->supported_samplerates; r && *r != 0; ++r) {
        if (*r == inputRate) {
            return inputRate;
        }
    }
    return kFallbackRate;
}

}  // namespace

// The input (a demuxer, a decoder, a resampler into a FIFO of decoded
// samples) and the output (an encoder and its stream), each object freed in
// the reverse order of its creation.
struct AudioTrack::Impl {
    std::string path;       // The audio file, for messages.
    std::string videoPath;  // The video, for the encoder's messages.
    AVFormatContext* input = nullptr;
    AVCodecContext* decoder = nullptr;
    int inputIndex = -1;
    SwrContext* resampler = nullptr;  // Configured from the first frame.
    AVAudioFifo* fifo = nullptr;      // Decoded samples, at the output's rate and layout.
    AVPacket* inPacket = nullptr;
    AVFrame* decoded = nullptr;
    AVFrame* converted = nullptr;
    bool inputEnded = false;

    AVFormatContext* output = nullptr;  // The video's muxer, not owned.
    AVCodecContext* encoder = nullptr;
    AVStream* stream = nullptr;  // Owned by `output`.
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    AVChannelLayout layout{};
    std::int64_t lead = 0;  // Samples of silence still to come before the file's.
    std::int64_t skip = 0;  // The file's samples still to drop.
    std::int64_t sent = 0;  // Samples sent to the encoder.

    ~Impl() {
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&encoder);
        av_channel_layout_uninit(&layout);
        av_frame_free(&converted);
        av_frame_free(&decoded);
        av_packet_free(&inPacket);
        if (fifo) {
            av_audio_fifo_free(fifo);
        }
        swr_free(&resampler);
        avcodec_free_context(&decoder);
        avformat_close_input(&input);
    }

    bool readFailed(Diagnostic& diag, const std::string& what, int err) {
        return fail(&diag, path, 0, what + ": " + avErrorText(err));
    }
    bool encodeFailed(Diagnostic& diag, const std::string& what, int err) {
        return fail(&diag, videoPath, 0, what + ": " + avErrorText(err));
    }

    std::int64_t samplesAt(double seconds) const {
        return std::max<std::int64_t>(0, std::llround(seconds * encoder->sample_rate));
    }

    bool openInput(Diagnostic& diag);
    bool openEncoder(Diagnostic& diag);
    bool store(const AVFrame* in, Diagnostic& diag);
    bool drainDecoder(Diagnostic& diag);
    bool fill(int want, Diagnostic& diag);
    bool sendSamples(int n, Diagnostic& diag);
    bool send(const AVFrame* toEncode, Diagnostic& diag);
};

bool AudioTrack::Impl::openInput(Diagnostic& diag) {
    AVDictionary* options = nullptr;
    av_dict_set(&options, "protocol_whitelist", "file", 0);  // A file, never the network.
    int err = avformat_open_input(&input, ("file:" + path).c_str(), nullptr, &options);
    av_dict_free(&options);
    if (err < 0) {
        return readFailed(diag, "cannot read the audio", err);
    }
    err = avformat_find_stream_info(input, nullptr);
    if (err < 0) {
        return readFailed(diag, "cannot read the audio", err);
    }
    const AVCodec* codec = nullptr;
    inputIndex = av_find_best_stream(input, AVMEDIA_TYPE_AUDIO, -1, -1, &codec, 0);
    if (inputIndex == AVERROR_STREAM_NOT_FOUND) {
        return fail(&diag, path, 0, "cannot read the audio: the file has no audio stream");
    }
    if (inputIndex < 0 || !codec) {
        return readFailed(diag, "cannot decode the audio", inputIndex < 0 ? inputIndex : -1);
    }
    decoder = avcodec_alloc_context3(codec);
    if (!decoder) {
        return readFailed(diag, "cannot decode the audio", AVERROR(ENOMEM));
    }
    err = avcodec_parameters_to_context(decoder, input->streams[inputIndex]->codecpar);
    if (err >= 0) {
        err = avcodec_open2(decoder, codec, nullptr);
    }
    if (err >= 0 && decoder->sample_rate <= 0) {
        err = AVERROR_INVALIDDATA;
    }
    if (err < 0) {
        return readFailed(diag, "cannot decode the audio", err);
    }
    resampler = swr_alloc();
    inPacket = av_packet_alloc();
    decoded = av_frame_alloc();
    converted = av_frame_alloc();
    if (!resampler || !inPacket || !decoded || !converted) {
        return readFailed(diag, "cannot decode the audio", AVERROR(ENOMEM));
    }
    return true;
}

bool AudioTrack::Impl::openEncoder(Diagnostic& diag) {
    const AVCodec* aac = avcodec_find_encoder_by_name(kEncoderName);
    if (!aac) {
        return fail(&diag, videoPath, 0,
                    "cannot encode AAC: the installed libavcodec has no aac encoder");
    }
    encoder = avcodec_alloc_context3(aac);
    if (!encoder) {
        return encodeFailed(diag, "cannot set up the AAC encoder", AVERROR(ENOMEM));
    }
    const int channels = decoder->ch_layout.nb_channels == 1 ? 1 : 2;
    av_channel_layout_default(&layout, channels);
    int err = av_channel_layout_copy(&encoder->ch_layout, &layout);
    encoder->sample_fmt = kSampleFormat;
    encoder->sample_rate = outputRate(aac, decoder->sample_rate);
    encoder->time_base = AVRational{1, encoder->sample_rate};
    encoder->bit_rate = kBitsPerChannel * channels;
    if (output->oformat->flags & AVFMT_GLOBALHEADER) {
        encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    }
    if (err >= 0) {
        err = avcodec_open2(encoder, aac, nullptr);
    }
    if (err < 0) {
        return encodeFailed(diag, "cannot open the AAC encoder", err);
    }
    stream = avformat_new_stream(output, nullptr);
    frame = av_frame_alloc();
    packet = av_packet_alloc();
    fifo = av_audio_fifo_alloc(kSampleFormat, channels, encoder->frame_size);
    if (!stream || !frame || !packet || !fifo) {
        return encodeFailed(diag, "cannot add the audio stream", AVERROR(ENOMEM));
    }
    stream->time_base = encoder->time_base;
    err = avcodec_parameters_from_context(stream->codecpar, encoder);
    frame->format = kSampleFormat;
    frame->sample_rate = encoder->sample_rate;
    frame->nb_samples = encoder->frame_size;
    if (err >= 0) {
        err = av_channel_layout_copy(&frame->ch_layout, &layout);
    }
    if (err >= 0) {
        err = av_frame_get_buffer(frame, 0);
    }
    return err >= 0 || encodeFailed(diag, "cannot add the audio stream", err);
}

// Resamples `in` (null: what the resampler holds back) into the FIFO, less
// the samples still to skip.
bool AudioTrack::Impl::store(const AVFrame* in, Diagnostic& diag) {
    if (!in && !swr_is_initialized(resampler)) {
        return true;  // No frame came.
    }
    av_frame_unref(converted);
    converted->format = kSampleFormat;
    converted->sample_rate = encoder->sample_rate;
    int err = av_channel_layout_copy(&converted->ch_layout, &layout);
    if (err >= 0) {
        err = swr_convert_frame(resampler, converted, in);
    }
    if (err >= 0 && converted->nb_samples > 0 &&
        av_audio_fifo_write(fifo, reinterpret_cast<void**>(converted->extended_data),
                            converted->nb_samples) < converted->nb_samples) {
        err = AVERROR(ENOMEM);
    }
    if (err < 0) {
        return readFailed(diag, "cannot resample the audio", err);
    }
    const std::int64_t drop = std::min<std::int64_t>(skip, av_audio_fifo_size(fifo));
    av_audio_fifo_drain(fifo, static_cast<int>(drop));
    skip -= drop;
    return true;
}

bool AudioTrack::Impl::drainDecoder(Diagnostic& diag) {
    for (;;) {
        const int err = avcodec_receive_frame(decoder, decoded);
        if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) {
            return true;
        }
        if (err < 0) {
            return readFailed(diag, "cannot decode the audio", err);
        }
        if (decoded->ch_layout.order == AV_CHANNEL_ORDER_UNSPEC) {
            const int n = decoded->ch_layout.nb_channels;
            av_channel_layout_uninit(&decoded->ch_layout);
            av_channel_layout_default(&decoded->ch_layout, n);
        }
        const bool ok = store(decoded, diag);
        av_frame_unref(decoded);
        if (!ok) {
            return false;
        }
    }
}

// Decodes until the FIFO holds `want` samples or the file has ended.
bool AudioTrack::Impl::fill(int want, Diagnostic& diag) {
    while (!inputEnded && av_audio_fifo_size(fifo) < want) {
        int err = av_read_frame(input, inPacket);
        if (err == AVERROR_EOF) {
            inputEnded = true;
            err = avcodec_send_packet(decoder, nullptr);  // Drain it.
        } else if (err < 0) {
            return readFailed(diag, "cannot read the audio", err);
        } else if (inPacket->stream_index != inputIndex) {
            av_packet_unref(inPacket);
            continue;
        } else {
            err = avcodec_send_packet(decoder, inPacket);
            av_packet_unref(inPacket);
        }
        if (err < 0) {
            return readFailed(diag, "cannot decode the audio", err);
        }
        if (!drainDecoder(diag) || (inputEnded && !store(nullptr, diag))) {
            return false;
        }
    }
    return true;
}

// Sends the track's next `n` samples (at most a frame): the lead's silence,
// then the file's, then silence once the file has ended.
bool AudioTrack::Impl::sendSamples(int n, Diagnostic& diag) {
    frame->nb_samples = encoder->frame_size;
    const int err = av_frame_make_writable(frame);  // The encoder may hold the last one.
    if (err < 0) {
        return encodeFailed(diag, "cannot encode the audio", err);
    }
    frame->nb_samples = n;
    const int channels = layout.nb_channels;
    av_samples_set_silence(frame->extended_data, 0, n, channels, kSampleFormat);
    const int silent = static_cast<int>(std::min<std::int64_t>(lead, n));
    lead -= silent;
    if (silent < n) {
        if (!fill(n - silent, diag)) {
            return false;
        }
        void* planes[AV_NUM_DATA_POINTERS] = {};
        for (int c = 0; c < channels; ++c) {
            planes[c] = frame->extended_data[c] + silent * sizeof(float);
        }
        av_audio_fifo_read(fifo, planes, n - silent);  // Fewer at the end: silence stays.
    }
    frame->pts = sent;
    sent += n;
    return send(frame, diag);
}

// As VideoWriter's: a frame (null: the end) in, every packet out to the muxer.
bool AudioTrack::Impl::send(const AVFrame* toEncode, Diagnostic& diag) {
    int err = avcodec_send_frame(encoder, toEncode);
    if (err < 0) {
        return encodeFailed(diag, "cannot encode the audio", err);
    }
    for (;;) {
        err = avcodec_receive_packet(encoder, packet);
        if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) {
            return true;
        }
        if (err < 0) {
            return encodeFailed(diag, "cannot encode the audio", err);
        }
        av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
        packet->stream_index = stream->index;
        err = av_interleaved_write_frame(output, packet);
        if (err < 0) {
            return encodeFailed(diag, "cannot write the video", err);
        }
    }
}

AudioTrack::AudioTrack() : m_impl(std::make_unique<Impl>()) {}

AudioTrack::~AudioTrack() = default;

bool AudioTrack::open(const std::string& path, double offset, AVFormatContext* output,
                      const std::string& videoPath, Diagnostic& diag) {
    m_impl = std::make_unique<Impl>();
    Impl& a = *m_impl;
    a.path = path;
    a.videoPath = videoPath;
    a.output = output;
    if (!a.openInput(diag) || !a.openEncoder(diag)) {
        return false;
    }
    const std::int64_t shift = a.samplesAt(std::abs(offset));
    (offset >= 0 ? a.lead : a.skip) = shift;
    return true;
}

bool AudioTrack::encodeUntil(double seconds, Diagnostic& diag) {
    Impl& a = *m_impl;
    const std::int64_t target = a.samplesAt(seconds);
    while (target - a.sent >= a.encoder->frame_size) {
        if (!a.sendSamples(a.encoder->frame_size, diag)) {
            return false;
        }
    }
    return true;
}

bool AudioTrack::finish(double seconds, Diagnostic& diag) {
    Impl& a = *m_impl;
    if (!encodeUntil(seconds, diag)) {
        return false;
    }
    const std::int64_t rest = a.samplesAt(seconds) - a.sent;
    return (rest <= 0 || a.sendSamples(static_cast<int>(rest), diag)) && a.send(nullptr, diag);
}

int AudioTrack::sampleRate() const {
    return m_impl->encoder ? m_impl->encoder->sample_rate : 0;
}

}  // namespace skel::video
