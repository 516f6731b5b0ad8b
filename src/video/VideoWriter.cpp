#include "video/VideoWriter.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <string_view>

#include "skeleton/formats/Files.h"
#include "video/AudioTrack.h"
#include "video/AvError.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/mem.h>
#include <libavutil/opt.h>
#include <libavutil/rational.h>
#include <libswscale/swscale.h>
}

namespace skel::video {

namespace {

constexpr const char* kEncoderName = "libx264";
constexpr int kIoBufferBytes = 1 << 16;

// Within 0.01% of `target`.
bool closeTo(double fps, double target) {
    return std::abs(fps - target) <= 1e-4 * target;
}

}  // namespace

Rate rateFor(double fps) {
    const double whole = std::round(fps);
    if (whole >= 1 && closeTo(fps, whole)) {
        return {static_cast<int>(whole), 1};
    }
    const double ntsc = std::round(fps * 1001.0 / 1000.0);
    if (ntsc >= 1 && closeTo(fps, ntsc * 1000.0 / 1001.0)) {
        return {static_cast<int>(ntsc) * 1000, 1001};
    }
    const AVRational q = av_d2q(fps, 1000000);
    return q.num > 0 && q.den > 0 ? Rate{q.num, q.den} : Rate{};
}

std::int64_t framesBetween(double start, double end, Rate rate) {
    return static_cast<std::int64_t>(std::floor((end - start) * rate.fps() + 1e-4)) + 1;
}

bool haveH264Encoder() {
    return avcodec_find_encoder_by_name(kEncoderName) != nullptr;
}

// The libav objects of one output, created in this order and freed in the
// reverse one (as FFmpeg's doc/examples/mux.c keeps an OutputStream).
struct VideoWriter::Impl {
    std::string path;  // As given, for messages.
    Settings settings;
    OutputFile out;
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;  // Owned by `format`.
    AVIOContext* io = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* scaler = nullptr;
    std::unique_ptr<AudioTrack> audio;  // With Settings::audioPath; its stream is `format`'s.
    std::int64_t next = 0;  // The next frame's number, its pts in the codec's time base.
    bool ioFailed = false;  // A write to the file failed: ioError says why.
    Diagnostic ioError;

    ~Impl() { release(); }

    void release() {
        sws_freeContext(scaler);
        scaler = nullptr;
        av_packet_free(&packet);
        av_frame_free(&frame);
        if (io) {
            av_freep(&io->buffer);  // libav may have replaced the one given.
            avio_context_free(&io);
        }
        audio.reset();
        stream = nullptr;
        avcodec_free_context(&codec);
        avformat_free_context(format);
        format = nullptr;
        out.discard();
    }

    // `what` failed with libav's `err`: the message names the file and the
    // step, or the write that failed under it.
    bool failed(Diagnostic& diag, const std::string& what, int err) {
        if (ioFailed) {
            diag = ioError;
            return false;
        }
        return fail(&diag, path, 0, what + ": " + avErrorText(err));
    }

    // The video's length so far: `next` frames.
    double seconds() const {
        return static_cast<double>(next) * settings.rate.den / settings.rate.num;
    }

    // The audio track failed: its message, or the write under it.
    bool audioFailed(Diagnostic& diag) {
        if (ioFailed) {
            diag = ioError;
        }
        return false;
    }

    bool openAudio(Diagnostic& diag) {
        if (settings.audioPath.empty()) {
            return true;
        }
        audio = std::make_unique<AudioTrack>();
        return audio->open(settings.audioPath, settings.audioOffset, format, path, diag);
    }

    static int writeBytes(void* opaque, std::uint8_t* bytes, int size) {
        auto* self = static_cast<Impl*>(opaque);
        const std::string_view view(reinterpret_cast<const char*>(bytes),
                                    static_cast<std::size_t>(size));
        if (self->ioFailed || !self->out.write(view, self->ioError)) {
            self->ioFailed = true;
            return AVERROR(EIO);
        }
        return size;
    }

    static std::int64_t seek(void* opaque, std::int64_t offset, int whence) {
        auto* self = static_cast<Impl*>(opaque);
        const int fd = self->out.fd();
        if (whence & AVSEEK_SIZE) {
            struct stat st;
            return ::fstat(fd, &st) == 0 ? static_cast<std::int64_t>(st.st_size) : AVERROR(errno);
        }
        const off_t at = ::lseek(fd, static_cast<off_t>(offset), whence & ~AVSEEK_FORCE);
        return at < 0 ? AVERROR(errno) : static_cast<std::int64_t>(at);
    }

    bool openEncoder(Diagnostic& diag);
    bool openMuxer(Diagnostic& diag);
    bool openFrame(Diagnostic& diag);
    bool send(const AVFrame* toEncode, Diagnostic& diag);
};

bool VideoWriter::Impl::openEncoder(Diagnostic& diag) {
    const AVCodec* encoder = avcodec_find_encoder_by_name(kEncoderName);
    if (!encoder) {
        return fail(&diag, path, 0,
                    "cannot encode H.264: the installed libavcodec has no libx264 encoder");
    }
    codec = avcodec_alloc_context3(encoder);
    if (!codec) {
        return failed(diag, "cannot set up the H.264 encoder", AVERROR(ENOMEM));
    }
    codec->width = settings.width;
    codec->height = settings.height;
    codec->time_base = AVRational{settings.rate.den, settings.rate.num};
    codec->framerate = AVRational{settings.rate.num, settings.rate.den};
    codec->pix_fmt = AV_PIX_FMT_YUV420P;
    codec->thread_count = 1;  // The renderer has the other core.
    codec->color_range = AVCOL_RANGE_MPEG;
    codec->colorspace = AVCOL_SPC_BT709;
    codec->color_primaries = AVCOL_PRI_BT709;
    codec->color_trc = AVCOL_TRC_BT709;
    if (format->oformat->flags & AVFMT_GLOBALHEADER) {
        codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    }
    AVDictionary* options = nullptr;
    int err = av_dict_set(&options, "preset", kPreset, 0);
    if (err >= 0) {
        err = av_dict_set_int(&options, "crf", settings.crf, 0);
    }
    if (err >= 0) {
        err = avcodec_open2(codec, encoder, &options);
    }
    av_dict_free(&options);
    if (err < 0) {
        return failed(diag, "cannot open the H.264 encoder", err);
    }
    stream = avformat_new_stream(format, nullptr);
    if (!stream) {
        return failed(diag, "cannot add the video stream", AVERROR(ENOMEM));
    }
    stream->time_base = codec->time_base;
    stream->avg_frame_rate = codec->framerate;
    const int par = avcodec_parameters_from_context(stream->codecpar, codec);
    return par >= 0 || failed(diag, "cannot set the video stream's parameters", par);
}

bool VideoWriter::Impl::openMuxer(Diagnostic& diag) {
    auto* buffer = static_cast<unsigned char*>(av_malloc(kIoBufferBytes));
    if (!buffer) {
        return failed(diag, "cannot write the video", AVERROR(ENOMEM));
    }
    const bool seekable = out.seekable();
    io = avio_alloc_context(buffer, kIoBufferBytes, 1, this, nullptr, &Impl::writeBytes,
                            seekable ? &Impl::seek : nullptr);
    if (!io) {
        av_free(buffer);
        return failed(diag, "cannot write the video", AVERROR(ENOMEM));
    }
    io->seekable = seekable ? AVIO_SEEKABLE_NORMAL : 0;
    format->pb = io;
    format->flags |= AVFMT_FLAG_CUSTOM_IO;
    AVDictionary* options = nullptr;
    int err = 0;
    if (!seekable && settings.container == Container::kMp4) {
        // A stream (standard output): fragments, each readable as it comes.
        err = av_dict_set(&options, "movflags", "frag_keyframe+empty_moov+default_base_moof", 0);
    }
    if (err >= 0) {
        err = avformat_write_header(format, &options);
    }
    av_dict_free(&options);
    return err >= 0 || failed(diag, "cannot write the video's header", err);
}

bool VideoWriter::Impl::openFrame(Diagnostic& diag) {
    frame = av_frame_alloc();
    packet = av_packet_alloc();
    if (!frame || !packet) {
        return failed(diag, "cannot set up the video's frames", AVERROR(ENOMEM));
    }
    frame->format = AV_PIX_FMT_YUV420P;
    frame->width = settings.width;
    frame->height = settings.height;
    frame->color_range = codec->color_range;
    frame->colorspace = codec->colorspace;
    frame->color_primaries = codec->color_primaries;
    frame->color_trc = codec->color_trc;
    const int err = av_frame_get_buffer(frame, 0);
    if (err < 0) {
        return failed(diag, "cannot set up the video's frames", err);
    }
    scaler = sws_getContext(settings.width, settings.height, AV_PIX_FMT_RGBA, settings.width,
                            settings.height, AV_PIX_FMT_YUV420P, SWS_BILINEAR | SWS_ACCURATE_RND,
                            nullptr, nullptr, nullptr);
    if (!scaler) {
        return failed(diag, "cannot set up the RGBA to YUV conversion", AVERROR(EINVAL));
    }
    // RGB (full range) in, BT.709 limited range out.
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    if (sws_setColorspaceDetails(scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16) < 0) {
        return failed(diag, "cannot set up the RGBA to YUV conversion", AVERROR(ENOSYS));
    }
    return true;
}

// Sends a frame (null: the end) and writes every packet the encoder gives back.
bool VideoWriter::Impl::send(const AVFrame* toEncode, Diagnostic& diag) {
    int err = avcodec_send_frame(codec, toEncode);
    if (err < 0) {
        return failed(diag, "cannot encode the video", err);
    }
    for (;;) {
        err = avcodec_receive_packet(codec, packet);
        if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) {
            return true;
        }
        if (err < 0) {
            return failed(diag, "cannot encode the video", err);
        }
        if (packet->duration == 0) {
            packet->duration = 1;  // One frame, so that the file's length counts the last.
        }
        av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
        packet->stream_index = stream->index;
        err = av_interleaved_write_frame(format, packet);  // Takes the packet's data.
        if (err < 0) {
            return failed(diag, "cannot write the video", err);
        }
    }
}

VideoWriter::VideoWriter() : m_impl(std::make_unique<Impl>()) {}

VideoWriter::~VideoWriter() = default;

bool VideoWriter::open(const std::string& path, const Settings& settings, Diagnostic& diag) {
    discard();
    Impl& w = *m_impl;
    w.path = path;
    w.settings = settings;
    if (settings.width < 2 || settings.height < 2 || settings.width % 2 != 0 ||
        settings.height % 2 != 0) {
        return fail(&diag, path, 0,
                    "cannot encode " + std::to_string(settings.width) + "x" +
                        std::to_string(settings.height) +
                        ": H.264 in yuv420p needs an even width and height");
    }
    if (!haveH264Encoder()) {
        return fail(&diag, path, 0,
                    "cannot encode H.264: the installed libavcodec has no libx264 encoder");
    }
    if (!w.out.open(path, diag)) {
        return false;
    }
    av_log_set_level(AV_LOG_QUIET);  // Its failures come back as return values, worded here.
    const char* muxer = settings.container == Container::kMp4 ? "mp4" : "matroska";
    int err = avformat_alloc_output_context2(&w.format, nullptr, muxer, nullptr);
    if (err >= 0 && !w.format) {
        err = AVERROR(ENOMEM);
    }
    const bool ok = (err >= 0 || w.failed(diag, "cannot set up the muxer", err)) &&
                    w.openEncoder(diag) && w.openAudio(diag) && w.openMuxer(diag) &&
                    w.openFrame(diag);
    if (!ok) {
        w.release();
    }
    return ok;
}

bool VideoWriter::write(const std::uint8_t* rgba, Diagnostic& diag) {
    Impl& w = *m_impl;
    if (!w.frame) {
        return fail(&diag, w.path, 0, "cannot encode the video: it is not open");
    }
    const int err = av_frame_make_writable(w.frame);
    if (err < 0) {
        return w.failed(diag, "cannot encode the video", err);
    }
    const std::uint8_t* const planes[1] = {rgba};
    const int strides[1] = {w.settings.width * 4};
    if (sws_scale(w.scaler, planes, strides, 0, w.settings.height, w.frame->data,
                  w.frame->linesize) != w.settings.height) {
        return w.failed(diag, "cannot convert the frame to YUV", AVERROR(EINVAL));
    }
    w.frame->pts = w.next++;
    return w.send(w.frame, diag) &&
           (!w.audio || w.audio->encodeUntil(w.seconds(), diag) || w.audioFailed(diag));
}

bool VideoWriter::finish(Diagnostic& diag) {
    Impl& w = *m_impl;
    if (!w.frame) {
        return fail(&diag, w.path, 0, "cannot encode the video: it is not open");
    }
    bool ok = w.send(nullptr, diag) &&
              (!w.audio || w.audio->finish(w.seconds(), diag) || w.audioFailed(diag));
    if (ok) {
        const int err = av_write_trailer(w.format);
        ok = err >= 0 || w.failed(diag, "cannot finish the video", err);
    }
    if (ok) {
        avio_flush(w.io);
        ok = !w.ioFailed || w.failed(diag, "cannot write the video", AVERROR(EIO));
    }
    ok = ok && w.out.commit(diag);
    w.release();
    return ok;
}

void VideoWriter::discard() {
    m_impl->release();
    m_impl->next = 0;
    m_impl->ioFailed = false;
}

std::int64_t VideoWriter::frames() const {
    return m_impl->next;
}

}  // namespace skel::video
