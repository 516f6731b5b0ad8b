// Files.h: what is read as a stream, what is refused, and what a write does to
// each kind of path.
#include "skeleton/formats/Files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <thread>

#include <tuple>

#include "TestUtil.h"
#include "formats/InputReader.h"
#include "skeleton/model/SkeletalModel.h"

namespace fs = std::filesystem;
using namespace std::string_literals;
using skel::Diagnostic;

namespace {

// Descriptor `fd` replaced by the read or write end of a pipe for the scope.
class PipedFd {
  public:
    explicit PipedFd(int fd) : m_fd(fd), m_saved(::dup(fd)) {
        int ends[2];
        EXPECT_EQ(::pipe(ends), 0);
        m_read = ends[0];
        m_write = ends[1];
        ::dup2(fd == STDIN_FILENO ? m_read : m_write, fd);
    }
    ~PipedFd() {
        ::dup2(m_saved, m_fd);
        ::close(m_saved);
        closeWrite();
        ::close(m_read);
    }
    int read() const { return m_read; }
    int write() const { return m_write; }
    void closeWrite() {
        if (m_write >= 0) {
            ::close(m_write);
            m_write = -1;
        }
    }
    // Restores the descriptor early (the pipe's end there closes with it).
    void restore() { ::dup2(m_saved, m_fd); }

  private:
    int m_fd, m_saved, m_read = -1, m_write = -1;
};

std::string drain(int fd) {
    std::string s;
    char buf[4096];
    for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) {
        s.append(buf, static_cast<std::size_t>(n));
    }
    return s;
}

bool isCharDevice(const std::string& path) {
    struct stat st;
    return ::lstat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

}  // namespace

TEST(ReadInput, ReadsARegularFile) {
    const std::string path = skeltest::writeTmp("a.skel", "0 0 0 -1\n");
    std::string text;
    Diagnostic d;
    ASSERT_TRUE(skel::readFile(path, 100, text, d)) << d.str();
    EXPECT_EQ(text, "0 0 0 -1\n");
}

TEST(ReadInput, RefusesWhatIsNotAFileWithoutReadingIt) {
    std::string text = "unchanged";
    Diagnostic d;
    EXPECT_FALSE(skel::readFile(skeltest::tmpDir(), 100, text, d));
    EXPECT_EQ(d.str(), skeltest::tmpDir() +
                           ": error: cannot read: it is a directory, not a "
                           "regular file");
    // A device that never ends is refused at once, not read to the limit.
    EXPECT_FALSE(skel::readFile("/dev/zero", std::size_t{1} << 40, text, d));
    EXPECT_EQ(d.str(),
              "/dev/zero: error: cannot read: it is a character device, not a regular "
              "file");
    EXPECT_FALSE(skel::readFile(skeltest::tmpPath("missing"), 100, text, d));
    EXPECT_EQ(d.message, "cannot open file: no such file");
    EXPECT_FALSE(skel::readFile("", 100, text, d));
    EXPECT_EQ(text, "unchanged");
}

TEST(ReadInput, OverTheLimitIsRefusedBeforeReading) {
    const std::string path = skeltest::writeTmp("big.skel", std::string(101, '0'));
    std::string text;
    Diagnostic d;
    EXPECT_FALSE(skel::readFile(path, 100, text, d));
    EXPECT_EQ(d.message, "file is 101 bytes, over the limit of 100");
    EXPECT_TRUE(skel::readFile(path, 101, text, d)) << d.str();
}

TEST(ReadInput, BytesAreReadAsTheyAre) {
    // What is text is the parsers' to say: the reader hands on NUL bytes.
    const std::string bytes("a\nb\n\nc\0d\n", 9);
    const std::string path = skeltest::writeTmp("nul.skel", bytes);
    std::string text;
    Diagnostic d;
    EXPECT_TRUE(skel::readFile(path, 100, text, d)) << d.str();
    EXPECT_EQ(text, bytes);
}

TEST(ReadInput, ChunksAreTheBytesOfTheInput) {
    const std::string bytes("a\nb\nc\0d\n", 8);
    const std::string path = skeltest::writeTmp("nul2.skel", bytes);
    skel::InputReader in;
    Diagnostic d;
    ASSERT_TRUE(in.open(path, 100, d)) << d.str();
    EXPECT_EQ(in.sizeHint(), 8u);
    std::string_view chunk;
    ASSERT_TRUE(in.read(chunk, d)) << d.str();
    EXPECT_EQ(chunk, bytes);
    ASSERT_TRUE(in.read(chunk, d)) << d.str();
    EXPECT_TRUE(chunk.empty());
}

// A NUL byte is found in one place, the line feed, whatever the input: a
// file, a stream or a text in memory get the same message.
TEST(LoadInput, ANulByteIsTheSameErrorFromAFileAStreamOrAText) {
    const std::string skel = "0 0 0 -1\n0 1 0 0\n\n0 2\0 0 0\n"s;
    const std::string skelPath = skeltest::writeTmp("nul3.skel", skel);
    const std::string bvh = "HIERARCHY\nROOT A\n{\n  OFF\0SET 0 0 0\n}\n"s;
    const std::string bvhPath = skeltest::writeTmp("nul3.bvh", bvh);
    const std::string skelError = ":4: error: NUL byte in line: this is not a text file";
    const std::string bvhError = ":4:6: error: NUL byte: this is not a text file";
    for (const auto& [text, path, error] :
         {std::tuple{skel, skelPath, skelError}, std::tuple{bvh, bvhPath, bvhError}}) {
        SkeletalModel model;
        Diagnostic d;
        EXPECT_FALSE(model.loadSkeleton(path.c_str(), &d));
        EXPECT_EQ(d.str(), path + error);
        EXPECT_FALSE(model.loadSkeletonFromText(text, "t", &d));
        EXPECT_EQ(d.str(), "t" + error);
        PipedFd in(STDIN_FILENO);
        ASSERT_EQ(::write(in.write(), text.data(), text.size()), static_cast<ssize_t>(text.size()));
        in.closeWrite();
        EXPECT_FALSE(model.loadSkeleton("-", &d));
        EXPECT_EQ(d.str(), "<stdin>" + error);
    }
}

TEST(LoadInput, AHugeFileOfZerosStopsAtTheFirstChunk) {
    // 400 MB of NUL bytes, sparse: reading it whole would take seconds.
    const std::string path = skeltest::tmpPath("zeros.skel");
    {
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ASSERT_GE(fd, 0);
        ASSERT_EQ(::ftruncate(fd, 400 << 20), 0);
        ::close(fd);
    }
    SkeletalModel model;
    Diagnostic d;
    EXPECT_FALSE(model.loadSkeleton(path.c_str(), &d));
    EXPECT_EQ(d.str(), path + ":1: error: NUL byte in line: this is not a text file");
    fs::remove(path);
}

TEST(ReadInput, APipeIsReadAsAStreamWithinTheLimit) {
    int ends[2];
    ASSERT_EQ(::pipe(ends), 0);
    std::thread writer([w = ends[1]] {
        const std::string s = "0 0 0 -1\n";
        EXPECT_EQ(::write(w, s.data(), s.size()), static_cast<ssize_t>(s.size()));
        ::close(w);
    });
    const std::string path = "/dev/fd/" + std::to_string(ends[0]);  // As <(...) gives.
    std::string text;
    Diagnostic d;
    EXPECT_TRUE(skel::readFile(path, 100, text, d)) << d.str();
    writer.join();
    ::close(ends[0]);
    EXPECT_EQ(text, "0 0 0 -1\n");

    ASSERT_EQ(::pipe(ends), 0);
    const std::string flood(3000, 'x');  // Fits the pipe's buffer: no writer to wait for.
    ASSERT_EQ(::write(ends[1], flood.data(), flood.size()), 3000);
    ::close(ends[1]);
    EXPECT_FALSE(skel::readFile("/dev/fd/" + std::to_string(ends[0]), 2500, text, d));
    ::close(ends[0]);
    EXPECT_EQ(d.message, "input is over the limit of 2500 bytes");
}

TEST(ReadInput, DashAndDevStdinAreStandardInput) {
    for (const char* path : {"-", "/dev/stdin"}) {
        PipedFd in(STDIN_FILENO);
        const std::string s = "1 2 3 -1\n";
        ASSERT_EQ(::write(in.write(), s.data(), s.size()), static_cast<ssize_t>(s.size()));
        in.closeWrite();
        std::string text;
        Diagnostic d;
        EXPECT_TRUE(skel::readFile(path, 100, text, d)) << path << ": " << d.str();
        EXPECT_EQ(text, s) << path;
    }
}

TEST(WriteOutput, WritesAndReplacesAtomicallyKeepingPermissions) {
    const std::string path = skeltest::tmpPath("out.txt");
    fs::remove(path);
    Diagnostic d;
    ASSERT_TRUE(skel::writeFileAtomically(path, "first\n", d)) << d.str();
    ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
    ASSERT_TRUE(skel::writeFileAtomically(path, "second\n", d)) << d.str();
    EXPECT_EQ(skeltest::readAll(path), "second\n");
    EXPECT_EQ(fs::status(path).permissions(),
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    for (const auto& e : fs::directory_iterator(skeltest::tmpDir())) {
        EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
    }
}

// OutputFile, written in pieces: the target is as it was until commit(),
// and an output given up (destroyed, or discarded) leaves no file behind.
TEST(WriteOutput, AnOutputInPiecesAppearsOnlyWhenCommitted) {
    const std::string fresh = skeltest::tmpPath("fresh.txt");
    fs::remove(fresh);  // Left by an earlier run.
    const std::string old = skeltest::writeTmp("old.txt", "old");
    const auto files = [] {
        return std::distance(fs::directory_iterator(skeltest::tmpDir()), fs::directory_iterator{});
    };
    for (const std::string& path : {fresh, old}) {
        Diagnostic d;
        {
            skel::OutputFile out;
            ASSERT_TRUE(out.open(path, d)) << d.str();
            EXPECT_TRUE(out.seekable());
            ASSERT_TRUE(out.write("new ", d) && out.write("bytes", d)) << d.str();
            EXPECT_EQ(files(), 2);  // old.txt and the temporary file.
        }
        skel::OutputFile discarded;
        ASSERT_TRUE(discarded.open(path, d) && discarded.write("x", d));
        discarded.discard();
        discarded.discard();
        EXPECT_FALSE(discarded.write("x", d));
    }
    EXPECT_FALSE(fs::exists(fresh));
    EXPECT_EQ(skeltest::readAll(old), "old");
    EXPECT_EQ(files(), 1);
    skel::OutputFile out;
    Diagnostic d;
    ASSERT_TRUE(out.open(fresh, d) && out.write("new ", d) && out.write("bytes", d)) << d.str();
    EXPECT_FALSE(fs::exists(fresh));
    ASSERT_TRUE(out.commit(d)) << d.str();
    EXPECT_EQ(skeltest::readAll(fresh), "new bytes");
    EXPECT_EQ(files(), 2);
    // Standard output is written into directly, and cannot be sought in.
    skel::OutputFile stdoutFile;
    ASSERT_TRUE(stdoutFile.open("-", d));
    EXPECT_FALSE(stdoutFile.seekable());
    EXPECT_EQ(stdoutFile.fd(), STDOUT_FILENO);
    EXPECT_TRUE(stdoutFile.commit(d));
}

TEST(WriteOutput, ASymlinkIsWrittenThroughAndKept) {
    const std::string real = skeltest::writeTmp("real.txt", "old\n");
    fs::create_directories(skeltest::tmpPath("links"));
    const std::string link = skeltest::tmpPath("links/link.txt");
    const std::string chain = skeltest::tmpPath("chain.txt");
    fs::remove(link);
    fs::remove(chain);
    fs::create_symlink("../real.txt", link);  // Relative to the link's folder.
    fs::create_symlink(link, chain);
    Diagnostic d;
    ASSERT_TRUE(skel::writeFileAtomically(chain, "new\n", d)) << d.str();
    EXPECT_TRUE(fs::is_symlink(chain));
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(skeltest::readAll(real), "new\n");
    // A dangling link makes its target.
    const std::string dangling = skeltest::tmpPath("dangling.txt");
    fs::remove(dangling);
    fs::remove(skeltest::tmpPath("made.txt"));
    fs::create_symlink("made.txt", dangling);
    ASSERT_TRUE(skel::writeFileAtomically(dangling, "made\n", d)) << d.str();
    EXPECT_TRUE(fs::is_symlink(dangling));
    EXPECT_EQ(skeltest::readAll(skeltest::tmpPath("made.txt")), "made\n");
    // A loop is an error, not a hang.
    const std::string loop = skeltest::tmpPath("loop.txt");
    fs::remove(loop);
    fs::create_symlink("loop.txt", loop);
    EXPECT_FALSE(skel::writeFileAtomically(loop, "x", d));
    EXPECT_EQ(d.file, loop);
}

TEST(WriteOutput, RefusesADirectoryAFifoAndDevicesByKind) {
    const std::string dir = skeltest::tmpPath("a-dir");
    fs::create_directories(dir);
    Diagnostic d;
    EXPECT_FALSE(skel::writeFileAtomically(dir, "x", d));
    EXPECT_EQ(d.str(), dir + ": error: is a directory, not a file");
    EXPECT_TRUE(fs::is_directory(dir));

    // A FIFO with no reader: refused without opening it (which would block).
    const std::string fifo = skeltest::tmpPath("fifo");
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    EXPECT_FALSE(skel::writeFileAtomically(fifo, "x", d));
    EXPECT_EQ(d.str(), fifo + ": error: is a FIFO (named pipe), not a file");
    EXPECT_TRUE(fs::is_fifo(fifo));

    EXPECT_FALSE(skel::writeFileAtomically("/dev/full", "x", d));
    EXPECT_EQ(d.str(), "/dev/full: error: is a character device, not a file");
    EXPECT_TRUE(isCharDevice("/dev/full"));

    EXPECT_FALSE(skel::writeFileAtomically("", "x", d));
    EXPECT_EQ(d.message, "cannot write: no file name given");
}

TEST(WriteOutput, TheNullDeviceIsWrittenIntoAndStays) {
    Diagnostic d;
    EXPECT_TRUE(skel::writeFileAtomically("/dev/null", "discarded", d)) << d.str();
    EXPECT_TRUE(isCharDevice("/dev/null"));
    // A null device of our own, where one can be made (as root): the same.
    const std::string own = skeltest::tmpPath("null");
    fs::remove(own);
    if (::mknod(own.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
        EXPECT_TRUE(skel::writeFileAtomically(own, "discarded", d)) << d.str();
        EXPECT_TRUE(isCharDevice(own));
        fs::remove(own);
    }
}

TEST(WriteOutput, DashAndDevStdoutAreStandardOutput) {
    for (const char* path : {"-", "/dev/stdout"}) {
        PipedFd out(STDOUT_FILENO);
        EXPECT_TRUE(skel::isStandardOutput(path)) << path;
        Diagnostic d;
        EXPECT_TRUE(skel::writeFileAtomically(path, "to stdout\n", d)) << path << ": " << d.str();
        out.restore();
        out.closeWrite();
        EXPECT_EQ(drain(out.read()), "to stdout\n") << path;
    }
    EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
    EXPECT_FALSE(skel::isStandardOutput(skeltest::tmpPath("x")));
    EXPECT_FALSE(skel::isStandardOutput(""));
}

// Missing, oversized and unreachable inputs, as a .skel loader meets them.
TEST(ReadFile, RejectsMissingFilesDirectoriesAndOversizedFiles) {
    std::string text = "unchanged";
    Diagnostic diag;
    EXPECT_FALSE(skel::readFile(skeltest::tmpPath("no-such.skel"), 100, text, diag));
    EXPECT_EQ(diag.str(),
              skeltest::tmpPath("no-such.skel") + ": error: cannot open file: no such file");
    EXPECT_FALSE(skel::readFile(skeltest::tmpDir(), 100, text, diag));
    EXPECT_NE(diag.message.find("is a directory"), std::string::npos);
    const std::string big = skeltest::writeTmp("big.skel", std::string(101, '0'));
    EXPECT_FALSE(skel::readFile(big, 100, text, diag));
    EXPECT_NE(diag.message.find("over the limit of 100"), std::string::npos);
    EXPECT_FALSE(skel::readFile("/dev/null", 100, text, diag));
    EXPECT_NE(diag.message.find("not a regular file"), std::string::npos);
    EXPECT_EQ(text, "unchanged");
}

TEST(ReadFile, RejectsDanglingLinksAndPathsThroughFiles) {
    const std::string link = skeltest::tmpPath("dangling.skel");
    fs::remove(link);
    fs::create_symlink(skeltest::tmpPath("nothing-here"), link);
    std::string text;
    Diagnostic diag;
    EXPECT_FALSE(skel::readFile(link, 100, text, diag));
    EXPECT_NE(diag.message.find("no such file"), std::string::npos) << diag.str();
    const std::string file = skeltest::writeTmp("plain.skel", "0 0 0 -1\n");
    EXPECT_FALSE(skel::readFile(file + "/inner.skel", 100, text, diag));
    EXPECT_EQ(diag.file, file + "/inner.skel");
}
