// Reading a video back in a test, with libavformat and libavcodec (no
// ffprobe): its stream's codec, size, rate and duration, every frame
// decoded and counted, and the frames asked for as RGBA images.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "image/Image.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libswresample/swresample.h>
#include <libswscale/swscale.h>
}

namespace skeltest {

struct VideoInfo {
    std::string error;   // "" when the file read to the end.
    std::string codec;   // "h264"
    std::string format;  // libavformat's name: "mov,mp4,m4a,3gp,3g2,mj2", "matroska,webm"
    int width = 0;
    int height = 0;
    double fps = 0.0;               // The stream's average rate.
    double duration = 0.0;          // The file's, in seconds.
    int frames = 0;                 // Decoded.
    std::vector<skel::Image> kept;  // The frames asked for, in order.
};

// YUV (BT.709, limited range, as VideoWriter tags it) to RGBA. Without
// SWS_ACCURATE_RND, which turns grey 242 into 240 on the way back here.
inline skel::Image toRgba(const AVFrame* frame) {
    skel::Image image;
    image.width = frame->width;
    image.height = frame->height;
    image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
    SwsContext* sws = sws_getContext(
        frame->width, frame->height, static_cast<AVPixelFormat>(frame->format), frame->width,
        frame->height, AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(sws, bt709, 0, bt709, 1, 0, 1 << 16, 1 << 16);
    std::uint8_t* planes[1] = {image.rgba.data()};
    const int strides[1] = {image.width * 4};
    sws_scale(sws, frame->data, frame->linesize, 0, frame->height, planes, strides);
    sws_freeContext(sws);
    return image;
}

// Sends every packet of stream `index` to `codec`, then the end of it,
// calling `drain` after each to take the frames decoded: "" or the error.
template <class Drain>
std::string decodeStream(AVFormatContext* format, int index, AVCodecContext* codec,
                         AVPacket* packet, Drain drain) {
    std::string error;
    while (error.empty() && av_read_frame(format, packet) >= 0) {
        if (packet->stream_index == index && avcodec_send_packet(codec, packet) < 0) {
            error = "cannot decode a packet of stream " + std::to_string(index);
        }
        av_packet_unref(packet);
        drain();
    }
    if (error.empty()) {
        avcodec_send_packet(codec, nullptr);
        drain();
    }
    return error;
}

inline VideoInfo readVideo(const std::string& path, const std::set<int>& keep = {}) {
    VideoInfo info;
    AVFormatContext* format = nullptr;
    if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) {
        info.error = "cannot open " + path;
        return info;
    }
    AVCodecContext* codec = nullptr;
    AVPacket* packet = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    const AVCodec* decoder = nullptr;
    const int index = avformat_find_stream_info(format, nullptr) < 0
                          ? -1
                          : av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
    if (index < 0 || !decoder) {
        info.error = "no video stream in " + path;
    } else {
        const AVStream* stream = format->streams[index];
        info.format = format->iformat->name;
        info.codec = avcodec_get_name(stream->codecpar->codec_id);
        info.width = stream->codecpar->width;
        info.height = stream->codecpar->height;
        info.fps = av_q2d(stream->avg_frame_rate);
        info.duration = format->duration == AV_NOPTS_VALUE
                            ? -1.0
                            : static_cast<double>(format->duration) / AV_TIME_BASE;
        codec = avcodec_alloc_context3(decoder);
        avcodec_parameters_to_context(codec, stream->codecpar);
        if (avcodec_open2(codec, decoder, nullptr) < 0) {
            info.error = "cannot open the decoder";
        }
    }
    const auto drain = [&] {
        while (avcodec_receive_frame(codec, frame) == 0) {
            if (keep.count(info.frames)) {
                info.kept.push_back(toRgba(frame));
            }
            ++info.frames;
        }
    };
    if (info.error.empty()) {
        info.error = decodeStream(format, index, codec, packet, drain);
    }
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
    return info;
}

struct AudioInfo {
    std::string error;  // "" when the audio stream decoded to the end.
    std::string codec;  // "aac"
    int sampleRate = 0;
    int channels = 0;
    double duration = 0.0;       // The stream's, in seconds (-1: not stated).
    std::vector<float> samples;  // Decoded, mixed down to one channel by libswresample.
};

// The audio stream of `path`, decoded (the encoder's priming dropped, as
// players drop it).
inline AudioInfo readAudio(const std::string& path) {
    AudioInfo info;
    AVFormatContext* format = nullptr;
    if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) {
        info.error = "cannot open " + path;
        return info;
    }
    const AVCodec* decoder = nullptr;
    const int index = avformat_find_stream_info(format, nullptr) < 0
                          ? -1
                          : av_find_best_stream(format, AVMEDIA_TYPE_AUDIO, -1, -1, &decoder, 0);
    AVCodecContext* codec = nullptr;
    SwrContext* swr = nullptr;
    if (index < 0 || !decoder) {
        info.error = "no audio stream in " + path;
    } else {
        const AVStream* stream = format->streams[index];
        info.codec = avcodec_get_name(stream->codecpar->codec_id);
        info.sampleRate = stream->codecpar->sample_rate;
        info.channels = stream->codecpar->ch_layout.nb_channels;
        info.duration = stream->duration == AV_NOPTS_VALUE
                            ? -1.0
                            : static_cast<double>(stream->duration) * av_q2d(stream->time_base);
        codec = avcodec_alloc_context3(decoder);
        avcodec_parameters_to_context(codec, stream->codecpar);
        AVChannelLayout mono = AV_CHANNEL_LAYOUT_MONO;
        if (avcodec_open2(codec, decoder, nullptr) < 0 ||
            swr_alloc_set_opts2(&swr, &mono, AV_SAMPLE_FMT_FLT, info.sampleRate, &codec->ch_layout,
                                codec->sample_fmt, codec->sample_rate, 0, nullptr) < 0 ||
            swr_init(swr) < 0) {
            info.error = "cannot open the audio decoder";
        }
    }
    AVPacket* packet = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    const auto drain = [&] {
        while (avcodec_receive_frame(codec, frame) == 0) {
            const std::size_t at = info.samples.size();
            info.samples.resize(at + static_cast<std::size_t>(frame->nb_samples));
            auto* out = reinterpret_cast<std::uint8_t*>(info.samples.data() + at);
            const int n = swr_convert(swr, &out, frame->nb_samples,
                                      const_cast<const std::uint8_t**>(frame->extended_data),
                                      frame->nb_samples);
            info.samples.resize(at + static_cast<std::size_t>(std::max(n, 0)));
        }
    };
    if (info.error.empty()) {
        info.error = decodeStream(format, index, codec, packet, drain);
    }
    av_frame_free(&frame);
    av_packet_free(&packet);
    swr_free(&swr);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
    return info;
}

// The root mean square of samples [from, to) seconds of `audio`.
inline double rms(const AudioInfo& audio, double from, double to) {
    const auto first = static_cast<std::size_t>(std::max(0.0, from * audio.sampleRate));
    const auto last = std::min(audio.samples.size(),
                               static_cast<std::size_t>(std::max(0.0, to * audio.sampleRate)));
    double sum = 0.0;
    for (std::size_t i = first; i < last; ++i) {
        sum += double(audio.samples[i]) * audio.samples[i];
    }
    return last > first ? std::sqrt(sum / static_cast<double>(last - first)) : 0.0;
}

// Peak signal-to-noise ratio of the RGB channels, in dB (infinity when equal).
inline double psnr(const skel::Image& a, const skel::Image& b) {
    double sum = 0.0;
    const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
    for (std::size_t i = 0; i < pixels; ++i) {
        for (int c = 0; c < 3; ++c) {
            const double d = double(a.rgba[i * 4 + c]) - double(b.rgba[i * 4 + c]);
            sum += d * d;
        }
    }
    const double mse = sum / static_cast<double>(pixels * 3);
    return mse == 0.0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace skeltest
