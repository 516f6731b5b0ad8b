#include "image/FrameWriter.h"

#include <utility>

namespace skel {

FrameWriter::FrameWriter() : FrameWriter(writePng) {}

FrameWriter::FrameWriter(Write write) : m_write(std::move(write)), m_thread([this] { run(); }) {}

FrameWriter::~FrameWriter() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
    }
    m_changed.notify_all();
    m_thread.join();
}

bool FrameWriter::write(std::string path, Image image) {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_changed.wait(lock, [this] { return m_jobs.size() < kQueued || m_failed; });
    if (m_failed) {
        return false;
    }
    m_jobs.push_back({std::move(path), std::move(image)});
    m_changed.notify_all();
    return true;
}

bool FrameWriter::finish(Diagnostic& diag) {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_changed.wait(lock, [this] { return (m_jobs.empty() && !m_busy) || m_failed; });
    if (m_failed) {
        diag = m_failure;
    }
    return !m_failed;
}

void FrameWriter::run() {
    std::unique_lock<std::mutex> lock(m_mutex);
    for (;;) {
        m_changed.wait(lock, [this] { return !m_jobs.empty() || m_stop; });
        if (m_jobs.empty()) {
            return;  // Stopped, and nothing is left.
        }
        Job job = std::move(m_jobs.front());
        m_jobs.pop_front();
        m_busy = true;
        lock.unlock();
        Diagnostic diag;
        const bool ok = m_failed ? false : m_write(job.path, job.image, diag);
        lock.lock();
        m_busy = false;
        if (!ok && !m_failed) {
            m_failed = true;
            m_failure = diag;
        }
        m_changed.notify_all();
    }
}

}  // namespace skel
