// StdinReader: reads the terminal on a thread of its own, so the window keeps
// drawing and answering the mouse while the 'c' prompt waits for a line. The
// main thread takes the lines with poll(); nothing else is shared.
#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace skel::app {

class StdinReader {
  public:
    // `wake` is called (from the reader thread) after each line and at end
    // of input, to wake a main loop that sleeps in glfwWaitEvents.
    explicit StdinReader(std::function<void()> wake);
    StdinReader(const StdinReader&) = delete;
    StdinReader& operator=(const StdinReader&) = delete;
    ~StdinReader();

    // The next line read, if any, without its newline.
    std::optional<std::string> poll();

    // True once standard input has ended (and every line was taken).
    bool ended() const;

  private:
    void run();

    std::function<void()> m_wake;
    mutable std::mutex m_mutex;
    std::deque<std::string> m_lines;
    std::atomic<bool> m_eof{false};
    std::thread m_thread;
};

}  // namespace skel::app
