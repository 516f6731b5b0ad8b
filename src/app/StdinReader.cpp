#include "app/StdinReader.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

namespace skel::app {

namespace {

constexpr std::size_t kMaxLine = 4096;
// How often the thread checks whether it should stop, while no input comes.
constexpr int kPollMilliseconds = 100;

}  // namespace

StdinReader::StdinReader(std::function<void()> wake) : m_wake(std::move(wake)) {
    m_thread = std::thread([this] { run(); });
}

StdinReader::~StdinReader() {
    // The thread sleeps in poll() with a timeout, so it notices the stop flag
    // without the destructor having to close or interrupt stdin.
    m_eof = true;
    if (m_thread.joinable()) {
        m_thread.join();
    }
}

// Reads with read(2) rather than std::getline so that the thread can stop
// at any time and an over-long line cannot grow without bound.
void StdinReader::run() {
    std::string line;
    bool overlong = false;
    char buf[512];
    while (!m_eof) {
        pollfd pfd{STDIN_FILENO, POLLIN, 0};
        const int ready = ::poll(&pfd, 1, kPollMilliseconds);
        if (ready < 0 && errno == EINTR) {
            continue;
        }
        if (ready <= 0) {
            if (ready < 0) {
                break;
            }
            continue;
        }
        const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            break;  // End of input (or an error): no more lines will come.
        }
        for (ssize_t i = 0; i < n; ++i) {
            if (buf[i] == '\n') {
                {
                    std::lock_guard<std::mutex> lock(m_mutex);
                    m_lines.push_back(overlong ? std::string("<line too long>") : line);
                }
                line.clear();
                overlong = false;
                m_wake();
            } else if (line.size() < kMaxLine) {
                line += buf[i];
            } else {
                overlong = true;
            }
        }
    }
    if (!line.empty()) {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_lines.push_back(line);
    }
    m_eof = true;
    m_wake();
}

std::optional<std::string> StdinReader::poll() {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_lines.empty()) {
        return std::nullopt;
    }
    std::string line = std::move(m_lines.front());
    m_lines.pop_front();
    return line;
}

bool StdinReader::ended() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_eof && m_lines.empty();
}

}  // namespace skel::app
