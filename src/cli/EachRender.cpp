#include "cli/EachRender.h"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <thread>

#include "cli/Commands.h"
#include "cli/Interrupt.h"
#include "cli/Usage.h"
#include "skeleton/formats/Files.h"

namespace skel::cli {

namespace {

// The file's name without its folder and its last extension.
std::string stemOf(const std::string& file) {
    const auto slash = file.rfind('/');
    std::string name = slash == std::string::npos ? file : file.substr(slash + 1);
    const auto dot = name.rfind('.');
    if (dot != std::string::npos && dot > 0) {
        name.erase(dot);
    }
    return name;
}

// The usage message of --each's own options, or "".
std::string checkEach(const Args& args, const std::string& video, bool sequence) {
    if (!args.files.empty()) {
        return "FILE '" + args.files.front() + "' and --each: give every file after --each";
    }
    if (video != "mp4" && video != "mkv" && video != "png") {
        return "--video '" + video + "' is not one render --each writes: expected mp4, mkv or png";
    }
    const std::string ext = extensionOf(args.output);
    if (args.output.empty() || isStandardOutput(args.output) || ext == "png" || ext == "mp4" ||
        ext == "mkv") {
        return "--each writes a file each into the --output folder: give a folder, not '" +
               args.output + "'";
    }
    std::map<std::string, std::string> byOutput;
    for (const std::string& file : args.each.files) {
        if (file.empty() || file == "-") {
            return "--each reads files, not '" + file + "'";
        }
        const std::string out = eachOutput(args.output, file, video, sequence);
        const auto [at, added] = byOutput.emplace(out, file);
        if (!added) {
            return "--each: '" + at->second + "' and '" + file + "' would both write '" + out + "'";
        }
    }
    return "";
}

// `text`'s lines, each naming `file`: a line of skeleton-cli's own
// ("skeleton-cli: error: ...") gets the file's name in its place, any other
// line not starting with the name gets it in front.
std::string namingFile(const std::string& text, const std::string& file) {
    static const std::string kOwn = "skeleton-cli: ";
    std::string named;
    std::size_t at = 0;
    while (at < text.size()) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        std::string line = text.substr(at, end - at);
        if (line.rfind(kOwn, 0) == 0) {
            line = file + ": " + line.substr(kOwn.size());
        } else if (line.rfind(file, 0) != 0) {
            line = file + ": " + line;
        }
        named += line + '\n';
        at = end + 1;
    }
    return named;
}

// One file's render in a process of its own, its standard output and error
// read through two pipes.
struct Job {
    std::size_t index = 0;
    pid_t pid = -1;
    int fds[2] = {-1, -1};  // Its stdout, its stderr; -1 once at their end.
    std::string text[2];
};

class Scheduler {
  public:
    Scheduler(const Args& args, const std::string& video, bool sequence, int (*runOne)(const Args&))
        : m_args(args), m_video(video), m_sequence(sequence), m_runOne(runOne) {}

    int run();

  private:
    bool start(std::size_t index);
    void readSome();
    void reap(Job& job);
    void stopAll(int sig);

    const Args& m_args;
    std::string m_video;
    bool m_sequence;
    int (*m_runOne)(const Args&);
    std::vector<Job> m_running;
    int m_failed = 0;
    bool m_stop = false;
    std::string m_usage;  // The first usage error a render printed.
};

bool Scheduler::start(std::size_t index) {
    const std::string& file = m_args.each.files[index];
    Job job;
    job.index = index;
    int out[2] = {-1, -1};
    int err[2] = {-1, -1};
    std::cout.flush();
    std::cerr.flush();
    if (::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0 || (job.pid = ::fork()) < 0) {
        std::cerr << file << ": error: cannot start its render: " << std::strerror(errno) << '\n';
        for (const int fd : {out[0], out[1], err[0], err[1]}) {
            if (fd >= 0) {
                ::close(fd);
            }
        }
        return false;
    }
    if (job.pid == 0) {
        std::signal(SIGINT, SIG_DFL);  // The render's own guard takes them from here.
        std::signal(SIGTERM, SIG_DFL);
        ::dup2(out[1], STDOUT_FILENO);
        ::dup2(err[1], STDERR_FILENO);
        Args one = m_args;
        one.each = EachText{};
        one.files = {file};
        one.output = eachOutput(m_args.output, file, m_video, m_sequence);
        const int status = m_runOne(one);
        std::cout.flush();
        std::cerr.flush();
        ::_exit(status);
    }
    ::close(out[1]);
    ::close(err[1]);
    job.fds[0] = out[0];
    job.fds[1] = err[0];
    m_running.push_back(std::move(job));
    return true;
}

// Waits for output from any render, or a signal, and reads what came.
void Scheduler::readSome() {
    std::vector<pollfd> polled;
    std::vector<std::pair<std::size_t, int>> owner;  // (job, stream) of each entry.
    for (std::size_t j = 0; j < m_running.size(); ++j) {
        for (int s = 0; s < 2; ++s) {
            if (m_running[j].fds[s] >= 0) {
                polled.push_back({m_running[j].fds[s], POLLIN, 0});
                owner.emplace_back(j, s);
            }
        }
    }
    if (::poll(polled.data(), polled.size(), -1) < 0) {
        return;  // EINTR: a signal, seen by the caller.
    }
    for (std::size_t p = 0; p < polled.size(); ++p) {
        if (polled[p].revents == 0) {
            continue;
        }
        Job& job = m_running[owner[p].first];
        char buf[4096];
        const ssize_t n = ::read(polled[p].fd, buf, sizeof buf);
        if (n > 0) {
            job.text[owner[p].second].append(buf, static_cast<std::size_t>(n));
        } else if (n == 0 || errno != EINTR) {
            ::close(polled[p].fd);
            job.fds[owner[p].second] = -1;
        }
    }
}

// The render has closed its output: waits for it and prints its lines.
void Scheduler::reap(Job& job) {
    const std::string& file = m_args.each.files[job.index];
    int status = 0;
    while (::waitpid(job.pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::cout << job.text[0] << std::flush;
    if (WIFEXITED(status) && WEXITSTATUS(status) == kExitUsage) {
        if (m_usage.empty()) {
            m_usage = job.text[1];  // The same for every file: said once.
            std::cerr << m_usage;
        }
        m_stop = true;
        return;
    }
    std::cerr << namingFile(job.text[1], file);
    if (WIFSIGNALED(status)) {
        std::cerr << file << ": error: its render ended by signal " << WTERMSIG(status) << " ("
                  << strsignal(WTERMSIG(status)) << ")\n";
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        ++m_failed;
    }
}

void Scheduler::stopAll(int sig) {
    m_stop = true;
    for (const Job& job : m_running) {
        ::kill(job.pid, sig);
    }
}

int Scheduler::run() {
    const InterruptGuard interrupt;  // Passed on to every render, then ends this process.
    const unsigned jobs = eachJobs();
    std::size_t next = 0;
    for (;;) {
        while (!m_stop && interrupt.signal() == 0 && m_running.size() < jobs &&
               next < m_args.each.files.size()) {
            m_failed += start(next++) ? 0 : 1;
        }
        if (m_running.empty()) {
            break;
        }
        readSome();
        if (interrupt.signal() != 0 && !m_stop) {
            stopAll(interrupt.signal());
        }
        for (std::size_t j = 0; j < m_running.size();) {
            if (m_running[j].fds[0] < 0 && m_running[j].fds[1] < 0) {
                reap(m_running[j]);
                m_running.erase(m_running.begin() + static_cast<std::ptrdiff_t>(j));
            } else {
                ++j;
            }
        }
    }
    if (interrupt.signal() != 0) {
        interrupt.endAsSignalled();
    }
    if (!m_usage.empty()) {
        return kExitUsage;
    }
    if (m_failed > 0) {
        std::cerr << "skeleton-cli: error: " << m_failed << " of "
                  << counted(m_args.each.files.size(), "file") << " failed\n";
    }
    return m_failed > 0 ? kExitInput : 0;
}

}  // namespace

void declareEach(CLI::App& command, EachText& each) {
    command
        .add_option("--each", each.files,
                    "Files to render one at a time, each into the --output folder as STEM.mp4 "
                    "(or as --video says), as many at once as there are cores")
        ->expected(1, CLI::detail::expected_max_vector_size);
    command.add_option("--video", each.video,
                       "With --each: mp4 (the default) or mkv, a video each; or png, the "
                       "picture (with --frames, a folder of frames) each");
}

std::string eachOutput(const std::string& dir, const std::string& file, const std::string& video,
                       bool sequence) {
    const std::string stem = stemOf(file);
    return joinPath(dir, video == "png" && sequence ? stem : stem + "." + video);
}

unsigned eachJobs() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (::sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) {
        return static_cast<unsigned>(CPU_COUNT(&set));
    }
    return std::max(1u, std::thread::hardware_concurrency());
}

int runEach(const Args& args, int (*runOne)(const Args&)) {
    if (args.each.files.empty()) {
        return usageError("--video chooses what --each writes: give --each FILE...", "render");
    }
    const std::string video = args.each.video.empty() ? "mp4" : args.each.video;
    const bool sequence = !args.moment.frames.empty();
    if (const std::string why = checkEach(args, video, sequence); !why.empty()) {
        return usageError(why, "render");
    }
    Diagnostic diag;
    if (!makeOutputDirectory(args.output, diag)) {
        std::cerr << diag.str() << '\n';
        return kExitInput;
    }
    return Scheduler(args, video, sequence, runOne).run();
}

}  // namespace skel::cli
