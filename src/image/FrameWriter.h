// FrameWriter: hands the frames of a sequence, in order, to a write function
// on a thread of its own (a PNG file each by default, or a video encoder), so
// that encoding one frame overlaps rendering the next and both cores work.
// At most kQueued frames wait, whatever the sequence's length.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "image/Image.h"
#include "skeleton/formats/Diagnostic.h"

namespace skel {

class FrameWriter {
  public:
    // Writes `image` (to `path`, for PNGs); false with `diag` filled on failure.
    using Write =
        std::function<bool(const std::string& path, const Image& image, Diagnostic& diag)>;

    FrameWriter();  // skel::writePng.
    explicit FrameWriter(Write write);
    ~FrameWriter();  // Writes what is queued, then stops.
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    // Queues `image` for `path`, waiting while kQueued images are already
    // waiting. False once a write has failed.
    bool write(std::string path, Image image);

    // Waits until every queued image is written. False, with the first
    // failure in `diag`, when any write failed.
    bool finish(Diagnostic& diag);

  private:
    static constexpr std::size_t kQueued = 2;
    struct Job {
        std::string path;
        Image image;
    };
    void run();

    Write m_write;
    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::deque<Job> m_jobs;
    bool m_busy = false;
    bool m_stop = false;
    bool m_failed = false;
    Diagnostic m_failure;
    std::thread m_thread;
};

}  // namespace skel
