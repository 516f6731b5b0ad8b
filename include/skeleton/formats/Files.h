// Files: reading an input, and writing an output so that a failure never
// leaves a half-written file and nothing that is not a file is replaced.
//
// Inputs: "-" and /dev/stdin are standard input, read as a stream whatever it
// is; so are pipes (process substitution's /dev/fd/63). A regular file is
// read too; the limit is enforced as the bytes arrive. Anything else (a
// directory, a device such as /dev/zero or /dev/null) is refused without
// reading it. The core's loaders read an input a chunk at a time
// (src/core/formats/InputReader.h) and parse it as it comes.
//
// Outputs: "-", and any path that is the process's standard output
// (/dev/stdout), write to standard output. A symbolic link is followed to its
// final target, which is then written as a path would be. A regular file or
// a new path is written atomically (a temporary file in the target's folder,
// then renamed over it, keeping an existing file's permissions). The null
// device is written into (its bytes are discarded; it stays the device).
// Any other existing path that is not a regular file (directory, FIFO,
// socket, other device) is refused, naming its kind.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "skeleton/formats/Diagnostic.h"

namespace skel {

// The name of standard input and output in messages ("-" on the command line).
inline constexpr const char* kStdinName = "<stdin>";
inline constexpr const char* kStdoutName = "<stdout>";

// The name an input path goes by in messages: kStdinName for "-".
std::string inputName(const std::string& path);

// Reads a whole input of at most maxBytes into `out`, bytes as they are:
// what is text is for the parsers to say (they reject NUL bytes). On failure
// fills `diag` (naming the input by inputName), leaves `out` as it was and
// reads no further.
bool readFile(const std::string& path, std::size_t maxBytes, std::string& out, Diagnostic& diag);

// True when writing `path` writes to standard output ("-", /dev/stdout, or
// a path naming the very file, pipe or terminal that standard output is).
bool isStandardOutput(const std::string& path);

// Writes `contents` to `path` by the rules above. On failure fills `diag`
// naming `path` as given, and any old file is left as it was.
bool writeFileAtomically(const std::string& path, std::string_view contents, Diagnostic& diag);

// An output written in pieces, by the rules above (writeFileAtomically is
// open, one write, commit). open() follows links and refuses what is not a
// file; a regular file or new path is written as a temporary file beside its
// target (an existing file's permissions already set), which commit() renames
// over it. Until commit() succeeds the target is as it was, and the
// destructor, or discard(), removes the temporary file: a failed or
// interrupted writer leaves nothing behind. Standard output and the null
// device are written into directly; commit() then only closes. Every failure
// fills `diag` naming the path as given, as writeFileAtomically does.
class OutputFile {
  public:
    OutputFile() = default;
    ~OutputFile();  // discard()
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    bool open(const std::string& path, Diagnostic& diag);
    // The descriptor written to, -1 when not open.
    int fd() const { return m_fd; }
    // True when the output is a file of its own (the temporary one), which
    // can be sought in; false for standard output and the null device.
    bool seekable() const { return !m_temp.empty(); }
    // Writes all of `bytes`, through short writes and signals.
    bool write(std::string_view bytes, Diagnostic& diag);
    bool commit(Diagnostic& diag);
    // Closes, and removes the temporary file if any. Safe to call twice.
    void discard();

  private:
    std::string m_path;    // As given, for messages.
    std::string m_target;  // Links followed.
    std::string m_temp;    // "" when writing into standard output or a device.
    int m_fd = -1;
    bool m_ownsFd = false;
};

// Makes `dir` a folder to write files into: an existing directory (links
// followed), or a new one (its parent must exist). Anything else is refused,
// naming its kind.
bool makeOutputDirectory(const std::string& dir, Diagnostic& diag);

// `dir` and `name` joined by one slash.
std::string joinPath(const std::string& dir, const std::string& name);

}  // namespace skel
