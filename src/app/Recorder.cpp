#include "app/Recorder.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace skel::app {

Recorder::~Recorder() {
    cancel();
}

bool Recorder::start(const std::string& path, int frames, double frameTime, int width, int height,
                     Diagnostic& diag, int first, int last) {
    cancel();
    const int end = last < 0 ? frames - 1 : std::min(last, frames - 1);
    first = std::clamp(first, 0, end);
    m_rate = video::rateFor(std::min(1.0 / frameTime, video::kMaxDefaultFps));
    m_start = first * frameTime;
    m_total = video::framesBetween(m_start, end * frameTime, m_rate);
    video::Settings settings;
    settings.container = video::Container::kMp4;
    settings.width = width;
    settings.height = height;
    settings.rate = m_rate;
    m_video = std::make_unique<video::VideoWriter>();
    if (!m_video->open(path, settings, diag)) {
        m_video.reset();
        return false;
    }
    video::VideoWriter* writer = m_video.get();
    m_encoder = std::make_unique<FrameWriter>(
        [writer](const std::string&, const Image& image, Diagnostic& d) {
            return writer->write(image.rgba.data(), d);
        });
    m_path = path;
    m_width = width;
    m_height = height;
    m_taken = 0;
    m_active = true;
    m_finishing = false;
    m_finished = false;
    return true;
}

double Recorder::nextTime() const {
    return m_start + static_cast<double>(m_taken) * m_rate.den / m_rate.num;
}

bool Recorder::take(Image image) {
    if (!wantsFrame()) {
        return true;
    }
    if (image.width != m_width || image.height != m_height) {
        return false;
    }
    ++m_taken;
    m_encoder->write("", std::move(image));  // A failure is told by finish().
    return true;
}

bool Recorder::poll(std::string& message, bool& failed) {
    if (m_active && !m_finishing && m_taken == m_total) {
        m_finishing = true;
        m_finisher = std::thread([this] {
            m_ok = m_encoder->finish(m_failure) && m_video->finish(m_failure);
            m_finished = true;
        });
    }
    if (!m_finishing || !m_finished) {
        return false;
    }
    m_finisher.join();
    m_encoder.reset();
    m_video.reset();
    m_active = m_finishing = false;
    failed = !m_ok;
    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", m_rate.fps());
    message = m_ok
                  ? "video: " + m_path + ": " +
                        counted(static_cast<std::size_t>(m_total), "frame") + " at " + rate + " fps"
                  : m_failure.str();
    return true;
}

void Recorder::cancel() {
    if (m_finisher.joinable()) {
        m_finisher.join();  // Its file is whole: the cancel came too late to matter.
    }
    if (m_encoder) {
        Diagnostic ignored;
        m_encoder->finish(ignored);
    }
    m_encoder.reset();
    m_video.reset();  // Unfinished: the temporary file is removed.
    m_active = m_finishing = false;
}

RecordProgress Recorder::progress() const {
    return RecordProgress{m_active, m_finishing, m_taken, m_total};
}

Image evenPart(Image image) {
    const int width = image.width & ~1;
    const int height = image.height & ~1;
    if (width == image.width && height == image.height) {
        return image;
    }
    Image part{width, height,
               std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 4)};
    for (int y = 0; y < height; ++y) {
        std::memcpy(part.rgba.data() + static_cast<std::size_t>(y) * width * 4,
                    image.rgba.data() + static_cast<std::size_t>(y) * image.width * 4,
                    static_cast<std::size_t>(width) * 4);
    }
    return part;
}

}  // namespace skel::app
