#include "cli/Progress.h"

#include <unistd.h>

#include <cstdio>

namespace skel::cli {

Progress::Progress(std::int64_t total)
    : m_total(total),
      m_terminal(::isatty(STDERR_FILENO) == 1),
      m_start(Clock::now()),
      m_last(m_start) {}

Progress::~Progress() {
    done();
}

void Progress::update(std::int64_t finished) {
    const Clock::time_point now = Clock::now();
    if (!m_terminal || now - m_last < std::chrono::milliseconds(250)) {
        return;
    }
    m_last = now;
    const double seconds = std::chrono::duration<double>(now - m_start).count();
    const double fps = seconds > 0 ? static_cast<double>(finished) / seconds : 0.0;
    const double left = fps > 0 ? static_cast<double>(m_total - finished) / fps : 0.0;
    // \r and erase to the end of the line: a shorter line leaves nothing behind.
    std::fprintf(stderr, "\r\033[Kframe %lld/%lld, %.1f fps, %.0f s left",
                 static_cast<long long>(finished), static_cast<long long>(m_total), fps, left);
    std::fflush(stderr);
    m_shown = true;
}

void Progress::done() {
    if (m_shown) {
        std::fputs("\r\033[K", stderr);
        std::fflush(stderr);
        m_shown = false;
    }
}

}  // namespace skel::cli
