// Progress: one line on standard error, "frame 120/1376, 95.2 fps, 13 s left",
// rewritten in place at most four times a second while a long job runs, and
// erased by done(). When standard error is not a terminal it prints nothing,
// so logs and tests see only the job's own messages.
#pragma once

#include <chrono>
#include <cstdint>

namespace skel::cli {

class Progress {
  public:
    explicit Progress(std::int64_t total);
    ~Progress();  // done()

    // `finished` of the total are done.
    void update(std::int64_t finished);
    // Erases the line (once).
    void done();

  private:
    using Clock = std::chrono::steady_clock;
    std::int64_t m_total;
    bool m_shown = false;
    bool m_terminal;
    Clock::time_point m_start;
    Clock::time_point m_last;
};

}  // namespace skel::cli
