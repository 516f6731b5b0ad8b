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

// Makes `dir` a folder to write files into: an existing directory (links
// followed), or a new one (its parent must exist). Anything else is refused,
// naming its kind.
bool makeOutputDirectory(const std::string& dir, Diagnostic& diag);

// `dir` and `name` joined by one slash.
std::string joinPath(const std::string& dir, const std::string& name);

}  // namespace skel
