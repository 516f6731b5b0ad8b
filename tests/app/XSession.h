// End-to-end harness for the window app: a private Xvfb server, the real
// `skeleton` binary with pipes on its stdin and stdout, and xdotool to type,
// click, drag, scroll and resize. Each test process starts its own server
// (Xvfb -displayfd picks a free display), so tests run in parallel.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace skeltest {

using Clock = std::chrono::steady_clock;

// fork + exec with optional pipes; returns the pid (or -1).
inline pid_t spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                   int stdinFd, int stdoutFd, int stderrFd, const std::vector<int>& closeInChild) {
    const pid_t pid = ::fork();
    if (pid != 0) {
        return pid;
    }
    if (stdinFd >= 0) {
        ::dup2(stdinFd, STDIN_FILENO);
    }
    if (stdoutFd >= 0) {
        ::dup2(stdoutFd, STDOUT_FILENO);
    }
    if (stderrFd >= 0) {
        ::dup2(stderrFd, STDERR_FILENO);
    }
    for (const int fd : closeInChild) {
        ::close(fd);
    }
    for (const std::string& e : env) {
        if (e.back() == '=') {
            ::unsetenv(e.substr(0, e.size() - 1).c_str());
        } else {
            ::putenv(const_cast<char*>(e.c_str()));
        }
    }
    std::vector<char*> args;
    for (const std::string& a : argv) {
        args.push_back(const_cast<char*>(a.c_str()));
    }
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
}

// Waits up to `timeout` for the child; returns its exit status, or -1.
inline int waitExit(pid_t pid, std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    while (Clock::now() < end) {
        int status = 0;
        if (::waitpid(pid, &status, WNOHANG) == pid) {
            return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
}

class Xvfb {
  public:
    Xvfb() {
        int fds[2];
        if (::pipe(fds) != 0) {
            return;
        }
        const int devnull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
        m_pid = spawn({"Xvfb", "-displayfd", std::to_string(fds[1]), "-screen", "0", "1280x1024x24",
                       "-nolisten", "tcp", "-noreset"},
                      {}, -1, -1, devnull, {fds[0]});
        ::close(devnull);
        ::close(fds[1]);
        std::string number;
        pollfd pfd{fds[0], POLLIN, 0};
        char c;
        while (::poll(&pfd, 1, 10000) > 0 && ::read(fds[0], &c, 1) == 1 && c != '\n') {
            number += c;
        }
        ::close(fds[0]);
        if (!number.empty()) {
            m_display = ":" + number;
        }
    }
    ~Xvfb() {
        if (m_pid > 0) {
            ::kill(m_pid, SIGTERM);
            if (waitExit(m_pid, std::chrono::seconds(5)) < 0) {
                ::kill(m_pid, SIGKILL);
                waitExit(m_pid, std::chrono::seconds(5));
            }
        }
    }
    Xvfb(const Xvfb&) = delete;
    Xvfb& operator=(const Xvfb&) = delete;

    // ":N", or empty when the server did not start.
    const std::string& display() const { return m_display; }

  private:
    pid_t m_pid = -1;
    std::string m_display;
};

// Runs a command with DISPLAY set; returns its stdout.
inline std::string runWithDisplay(const std::string& display, const std::string& command,
                                  int* status = nullptr) {
    const std::string cmd = "DISPLAY=" + display + " " + command;
    std::string out;
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) {
        return out;
    }
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) {
        out.append(buf, n);
    }
    const int st = ::pclose(p);
    if (status) {
        *status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    }
    return out;
}

// The viewer, started with pipes on stdin and stdout.
class Viewer {
  public:
    Viewer(const std::string& binary, const std::vector<std::string>& args,
           const std::vector<std::string>& env, const std::string& stderrPath) {
        // Close-on-exec, so that no other child (xdotool) holds the viewer's
        // stdin open after closeStdin(); dup2 gives the viewer plain copies.
        int in[2], out[2];
        if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0) {
            return;
        }
        std::vector<std::string> argv{binary};
        argv.insert(argv.end(), args.begin(), args.end());
        const int err = ::open(stderrPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        m_pid = spawn(argv, env, in[0], out[1], err, {in[1], out[0]});
        ::close(in[0]);
        ::close(out[1]);
        ::close(err);
        m_stdin = in[1];
        m_stdout = out[0];
        ::signal(SIGPIPE, SIG_IGN);
    }
    ~Viewer() {
        closeStdin();
        if (m_pid > 0 && m_status < 0) {
            ::kill(m_pid, SIGTERM);
            if (waitExit(m_pid, std::chrono::seconds(5)) < 0) {
                ::kill(m_pid, SIGKILL);
                waitExit(m_pid, std::chrono::seconds(5));
            }
        }
        if (m_stdout >= 0) {
            ::close(m_stdout);
        }
    }
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;

    pid_t pid() const { return m_pid; }
    bool running() const { return m_pid > 0 && m_status < 0; }

    void write(const std::string& text) {
        if (m_stdin >= 0) {
            [[maybe_unused]] const ssize_t n = ::write(m_stdin, text.data(), text.size());
        }
    }
    void closeStdin() {
        if (m_stdin >= 0) {
            ::close(m_stdin);
            m_stdin = -1;
        }
    }

    // Reads stdout until `needle` appears after position `from` of the whole
    // output; returns the position just past it, or npos on timeout.
    std::size_t waitFor(const std::string& needle, std::size_t from = 0,
                        std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
        const auto end = Clock::now() + timeout;
        for (;;) {
            const std::size_t at = m_output.find(needle, from);
            if (at != std::string::npos) {
                return at + needle.size();
            }
            const auto left =
                std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now());
            if (left.count() <= 0 || !readSome(static_cast<int>(left.count()))) {
                return std::string::npos;
            }
        }
    }

    // Drains whatever stdout is there within `ms`.
    void drain(int ms) {
        const auto end = Clock::now() + std::chrono::milliseconds(ms);
        while (Clock::now() < end &&
               readSome(static_cast<int>(
                   std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now())
                       .count()))) {
        }
    }

    const std::string& output() const { return m_output; }

    // Waits for the viewer to end, then takes the rest of its output.
    int waitForExit(std::chrono::milliseconds timeout) {
        m_status = waitExit(m_pid, timeout);
        drain(200);
        return m_status;
    }

  private:
    bool readSome(int ms) {
        pollfd pfd{m_stdout, POLLIN, 0};
        if (::poll(&pfd, 1, std::max(ms, 0)) <= 0) {
            return false;
        }
        char buf[4096];
        const ssize_t n = ::read(m_stdout, buf, sizeof buf);
        if (n <= 0) {
            return false;
        }
        m_output.append(buf, static_cast<std::size_t>(n));
        return true;
    }

    pid_t m_pid = -1;
    int m_stdin = -1, m_stdout = -1;
    int m_status = -1;
    std::string m_output;
};

}  // namespace skeltest
