// SkelFile: the .skel text format, parsed and validated into plain records.
//
// Format (one joint per line):   tx ty tz parent
//   - tx ty tz: the joint's translation relative to its parent (floats, any C
//     float syntax: `+1e-1`, `.5`, `1.`, `-0`; a value too small for a float
//     reads as 0, as in every format: Fields.h); for the root, its world
//     position.
//   - parent: zero-based index of the parent joint among the joint lines, or -1
//     for the one root. A parent may come after its child in the file.
//   - Fields are separated by spaces or tabs. Blank lines and `#` comments (to
//     the end of the line) are ignored; CRLF, a missing final newline and a
//     UTF-8 byte order mark are accepted. A line ends at LF only, and a NUL
//     byte is an error at its line.
//
// Parsing only produces records; SkeletalModel builds the Joint tree from them.
// Nothing here allocates without bound: the limits below are enforced and named
// in the error messages.
#pragma once

#include <cstddef>
#include <memory>
#include <string_view>

#include "skeleton/formats/Diagnostic.h"
#include "skeleton/formats/SkelData.h"

namespace skel {

inline constexpr std::size_t kMaxLineBytes = 4096;

// Parses and validates .skel text. On failure returns false, fills diag
// (file = fileName) and leaves `out` unspecified.
bool parseSkel(std::string_view text, std::string_view fileName, SkelData& out, Diagnostic& diag);

// parseSkel on text that arrives in pieces, as a file is read: each line is
// checked when it is complete, and a line over kMaxLineBytes as soon as it
// is, so a bad line stops the reading there. The same records and messages
// as parseSkel on the whole text.
class SkelParser {
  public:
    explicit SkelParser(std::string_view fileName);
    SkelParser(const SkelParser&) = delete;
    SkelParser& operator=(const SkelParser&) = delete;
    ~SkelParser();

    // The next piece of the text, cut anywhere. False on an error (diag
    // filled); then nothing more is to be fed.
    bool feed(std::string_view piece, Diagnostic& diag);

    // The end of the text: its last line, then the checks of all the lines
    // together. On failure fills diag and leaves `out` unspecified.
    bool finish(SkelData& out, Diagnostic& diag);

  private:
    struct Lines;
    std::unique_ptr<Lines> m_lines;  // The lines read so far.
};

}  // namespace skel
