#include "skeleton/formats/Files.h"

#include "formats/InputReader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace skel {

namespace {

constexpr std::size_t kChunkBytes = std::size_t{1} << 16;
constexpr int kMaxLinkHops = 40;  // As the kernel's own limit (ELOOP).

// "a directory", "a character device", ...: what a path is, for messages.
std::string kindOf(mode_t mode) {
    if (S_ISDIR(mode)) {
        return "a directory";
    }
    if (S_ISCHR(mode)) {
        return "a character device";
    }
    if (S_ISBLK(mode)) {
        return "a block device";
    }
    if (S_ISFIFO(mode)) {
        return "a FIFO (named pipe)";
    }
    if (S_ISSOCK(mode)) {
        return "a socket";
    }
    return "a special file";
}

bool sameFile(const struct stat& a, const struct stat& b) {
    return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// True when `st` is the file, pipe or terminal open as descriptor `fd`.
bool isDescriptor(int fd, const struct stat& st) {
    struct stat fdStat;
    return ::fstat(fd, &fdStat) == 0 && sameFile(fdStat, st);
}

// True for /dev/stdin and its other names, when they are standard input. A
// device named otherwise (/dev/null) is not read even when it is stdin.
bool namesStandardInput(const std::string& path, const struct stat& st) {
    return (path == "/dev/stdin" || path == "/dev/fd/0" || path == "/proc/self/fd/0") &&
           isDescriptor(STDIN_FILENO, st);
}

bool isNullDevice(const struct stat& st) {
    struct stat null;
    return S_ISCHR(st.st_mode) && ::stat("/dev/null", &null) == 0 && S_ISCHR(null.st_mode) &&
           st.st_rdev == null.st_rdev;
}

std::string errorText(int e) {
    return std::strerror(e);
}

// Writes all of `bytes` to `fd`, through short writes and signals.
bool writeAll(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t put = ::write(fd, bytes.data(), bytes.size());
        if (put < 0) {
            if (errno == EINTR) {
                continue;
            }
            return false;
        }
        bytes.remove_prefix(static_cast<std::size_t>(put));
    }
    return true;
}

std::string folderOf(const std::string& path) {
    const auto slash = path.rfind('/');
    if (slash == std::string::npos) {
        return ".";
    }
    return slash == 0 ? "/" : path.substr(0, slash);
}

// Follows `path` through symbolic links to the path that would be written:
// sets `target`, and `exists` with its `st`. A dangling link's target is a
// new path.
bool finalTarget(const std::string& path, std::string& target, bool& exists, struct stat& st,
                 Diagnostic& diag) {
    std::string at = path;
    for (int hops = 0;; ++hops) {
        if (::lstat(at.c_str(), &st) != 0) {
            const int e = errno;
            if (e != ENOENT) {
                return fail(&diag, path, 0, "cannot write: " + errorText(e));
            }
            exists = false;
            target = at;
            return true;
        }
        if (!S_ISLNK(st.st_mode)) {
            exists = true;
            target = at;
            return true;
        }
        if (hops == kMaxLinkHops) {
            return fail(&diag, path, 0, "cannot write: " + errorText(ELOOP));
        }
        std::string link(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 4096), '\0');
        const ssize_t n = ::readlink(at.c_str(), link.data(), link.size());
        if (n < 0) {
            return fail(&diag, path, 0, "cannot write: " + errorText(errno));
        }
        link.resize(static_cast<std::size_t>(n));
        at = (!link.empty() && link[0] == '/') ? link : folderOf(at) + "/" + link;
    }
}

// A new temporary file beside `target`, for writing: its path and descriptor.
int openTemporary(const std::string& target, std::string& tmp) {
    static std::atomic<unsigned> counter{0};
    int fd = -1;
    for (int attempt = 0; fd < 0 && attempt < 100; ++attempt) {
        tmp = target + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) {
            break;
        }
    }
    return fd;
}

}  // namespace

InputReader::~InputReader() {
    if (m_owned) {
        ::close(m_fd);
    }
}

bool InputReader::open(const std::string& path, std::size_t maxBytes, Diagnostic& diag) {
    m_name = inputName(path);
    m_maxBytes = maxBytes;
    if (path.empty()) {
        return fail(&diag, m_name, 0, "cannot open file: no file name given");
    }
    int fd = STDIN_FILENO;
    if (path != "-") {
        struct stat st;
        if (::stat(path.c_str(), &st) != 0) {
            const int e = errno;
            return fail(&diag, m_name, 0,
                        e == ENOENT ? std::string("cannot open file: no such file")
                                    : "cannot open file: " + errorText(e));
        }
        // Standard input is read as a stream, whatever it is; so is a pipe.
        if (!namesStandardInput(path, st)) {
            if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode)) {
                return fail(&diag, m_name, 0,
                            "cannot read: it is " + kindOf(st.st_mode) + ", not a regular file");
            }
            fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
            if (fd < 0) {
                return fail(&diag, m_name, 0, "cannot open file: " + errorText(errno));
            }
        }
    }
    m_fd = fd;
    m_owned = fd != STDIN_FILENO;
    struct stat st;
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
        const auto size = static_cast<unsigned long long>(st.st_size);
        if (size > maxBytes) {
            return fail(&diag, m_name, 0,
                        "file is " + std::to_string(size) + " bytes, over the limit of " +
                            std::to_string(maxBytes));
        }
        m_sizeHint = static_cast<std::size_t>(size);
    }
    m_buffer.resize(kChunkBytes);
    return true;
}

bool InputReader::read(std::string_view& chunk, Diagnostic& diag) {
    chunk = {};
    ssize_t got = 0;
    do {
        got = ::read(m_fd, m_buffer.data(), m_buffer.size());
    } while (got < 0 && errno == EINTR);
    if (got < 0) {
        const int e = errno;
        if (e == EISDIR) {
            return fail(&diag, m_name, 0, "cannot read: it is a directory, not a regular file");
        }
        return fail(&diag, m_name, 0, "cannot read file: " + errorText(e));
    }
    const std::size_t n = static_cast<std::size_t>(got);
    if (n > m_maxBytes - m_bytes) {
        return fail(&diag, m_name, 0,
                    "input is over the limit of " + std::to_string(m_maxBytes) + " bytes");
    }
    m_bytes += n;
    chunk = std::string_view(m_buffer.data(), n);
    return true;
}

std::string inputName(const std::string& path) {
    return path == "-" ? kStdinName : path;
}

bool readFile(const std::string& path, std::size_t maxBytes, std::string& out, Diagnostic& diag) {
    InputReader in;
    if (!in.open(path, maxBytes, diag)) {
        return false;
    }
    std::string bytes;
    bytes.reserve(in.sizeHint());
    std::string_view chunk;
    do {
        if (!in.read(chunk, diag)) {
            return false;
        }
        bytes.append(chunk);
    } while (!chunk.empty());
    out = std::move(bytes);
    return true;
}

bool isStandardOutput(const std::string& path) {
    struct stat st;
    return path == "-" ||
           (!path.empty() && ::stat(path.c_str(), &st) == 0 && isDescriptor(STDOUT_FILENO, st));
}

OutputFile::~OutputFile() {
    discard();
}

bool OutputFile::open(const std::string& path, Diagnostic& diag) {
    discard();
    m_path = path;
    if (path.empty()) {
        return fail(&diag, "''", 0, "cannot write: no file name given");
    }
    if (isStandardOutput(path)) {
        m_path = path == "-" ? kStdoutName : path;
        std::fflush(stdout);  // Whatever the program printed before goes first.
        m_fd = STDOUT_FILENO;
        return true;
    }
    bool exists = false;
    struct stat st;
    if (!finalTarget(path, m_target, exists, st, diag)) {
        return false;
    }
    if (exists && !S_ISREG(st.st_mode)) {
        if (!isNullDevice(st)) {
            return fail(&diag, path, 0, "is " + kindOf(st.st_mode) + ", not a file");
        }
        // Written into, as any tool does: the bytes go nowhere, the device stays.
        m_fd = ::open(m_target.c_str(), O_WRONLY | O_CLOEXEC);
        m_ownsFd = m_fd >= 0;
        return m_fd >= 0 || fail(&diag, path, 0, "cannot write: " + errorText(errno));
    }
    std::string tmp;
    const int fd = openTemporary(m_target, tmp);
    if (fd < 0) {
        return fail(&diag, path, 0, "cannot write: " + errorText(errno));
    }
    m_fd = fd;
    m_ownsFd = true;
    m_temp = tmp;
    // An existing file keeps its permissions; a new one gets 0666 less umask.
    if (exists && ::fchmod(fd, st.st_mode & 07777) != 0) {
        const int e = errno;
        discard();
        return fail(&diag, path, 0, "cannot write: " + errorText(e));
    }
    return true;
}

bool OutputFile::write(std::string_view bytes, Diagnostic& diag) {
    if (m_fd < 0 || !writeAll(m_fd, bytes)) {
        const int e = m_fd < 0 ? EBADF : errno;
        return fail(&diag, m_path, 0, "cannot write: " + errorText(e));
    }
    return true;
}

bool OutputFile::commit(Diagnostic& diag) {
    if (m_fd < 0) {
        return fail(&diag, m_path, 0, "cannot write: " + errorText(EBADF));
    }
    if (!m_ownsFd) {  // Standard output stays open.
        m_fd = -1;
        return true;
    }
    const int fd = m_fd;
    m_fd = -1;
    if (::close(fd) != 0) {  // A write can first fail at close.
        const int e = errno;
        discard();
        return fail(&diag, m_path, 0, "cannot write: " + errorText(e));
    }
    if (!m_temp.empty() && ::rename(m_temp.c_str(), m_target.c_str()) != 0) {
        const int e = errno;
        discard();
        return fail(&diag, m_path, 0, "cannot replace file: " + errorText(e));
    }
    m_temp.clear();
    return true;
}

void OutputFile::discard() {
    if (m_fd >= 0 && m_ownsFd) {
        ::close(m_fd);
    }
    m_fd = -1;
    m_ownsFd = false;
    if (!m_temp.empty()) {
        ::unlink(m_temp.c_str());
        m_temp.clear();
    }
}

bool writeFileAtomically(const std::string& path, std::string_view contents, Diagnostic& diag) {
    OutputFile out;
    return out.open(path, diag) && out.write(contents, diag) && out.commit(diag);
}

bool makeOutputDirectory(const std::string& dir, Diagnostic& diag) {
    if (dir.empty()) {
        return fail(&diag, "(empty)", 0, "no folder name given");
    }
    struct stat st {};
    if (::stat(dir.c_str(), &st) == 0) {
        return S_ISDIR(st.st_mode) ||
               fail(&diag, dir, 0,
                    "is " + (S_ISREG(st.st_mode) ? std::string("a file") : kindOf(st.st_mode)) +
                        ", not a folder to write into");
    }
    if (::mkdir(dir.c_str(), 0777) != 0) {
        return fail(&diag, dir, 0, "cannot make the folder: " + errorText(errno));
    }
    return true;
}

std::string joinPath(const std::string& dir, const std::string& name) {
    return !dir.empty() && dir.back() == '/' ? dir + name : dir + "/" + name;
}

}  // namespace skel
