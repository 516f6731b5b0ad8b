// BvhFile: the BVH motion-capture format, read into plain records (SkelData
// for the hierarchy, Clip for the motion) and written back exactly.
//
// Reading is forgiving where real files differ and strict where they are
// broken:
//   - Keywords in any letter case; LF, CRLF or CR-only line ends; spaces,
//     tabs; a UTF-8 byte order mark; no final newline; `{` on the ROOT/JOINT
//     line; a name after `End Site`; names with spaces (kept single-spaced),
//     colons, dots, dashes (a name is the rest of its line, but for a final
//     `{`, and may not end in a second one).
//   - Numbers in decimal C float syntax (`+1`, `.5`, `1.`, `1e-007`), read
//     as every format reads them (Fields.h): a value too small for a float
//     reads as 0; NaN, infinities, hex and values too large are errors.
//   - `Frames:` and `Frame Time:` with or without blanks around the colon.
//     `Frame Time: 0` reads as 1/30 s with a warning. `Frames: 0`, or no
//     MOTION section at all, is a skeleton at rest (frameCount 0).
//   - Each frame is one line (a row) of exactly one value per channel. Blank
//     lines between and after rows are skipped. Fewer rows than `Frames:`
//     says is an error; lines after the last of them are ignored with a
//     warning (exporters write off-by-one counts; three.js reads the same).
//   - Every joint needs an OFFSET; |offset| and |position channel value| are
//     at most kMaxCoordinate. CHANNELS lists 0 to 6 distinct channels, as many
//     as its count says. An End Site has no channels and no children. One
//     ROOT per file.
//   - Limits (SkelData.h, Clip.h): kMaxFileBytes, kMaxJoints (End Sites
//     count), kMaxDepth, kMaxFrames, kMaxClipValues, each named when hit.
//     The values are reserved once, at what `Frames:` says; a `Frames:` far
//     larger than a text of known size can hold fails without reserving
//     more than the text could fill.
//   - A NUL byte is an error at its line and column, once the lines before
//     its own are parsed: an error in them is the one reported (the lines
//     are read as .skel and .pose lines are, but for the line ends above and
//     no line limit). So is a text longer than kMaxFileBytes, once the
//     pieces before the one that passes it are parsed.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "skeleton/formats/Diagnostic.h"
#include "skeleton/formats/SkelData.h"
#include "skeleton/model/Clip.h"

namespace skel {

namespace bvh {
class LineParser;
}

// True when `text` starts with the word HIERARCHY (any case), after an
// optional UTF-8 byte order mark and any blanks and blank lines.
bool isBvhText(std::string_view text);

// True when `head`, the start of a text, tells isBvhText's answer for the
// whole text: it holds the first word and a byte after it, or more of the
// word than HIERARCHY has.
bool isBvhTextKnown(std::string_view head);

// Parses BVH text. Every joint of the file (ROOT, JOINT, End Site) becomes one
// entry of every SkelData vector in the order written (depth-first pre-order,
// so parents come before children and root == 0); lines are those of the
// ROOT/JOINT/End keywords; an End Site without a name of its own is named
// after its parent plus "_End". `clip` gets channelCount = the sum of the
// joints' channels, and frameCount rows of values.
// On failure returns false, fills diag (file = fileName, a 1-based line and
// byte column) and leaves out, clip and warnings untouched. On success,
// appends to *warnings (when non-null) one complete line per warning,
// "FILE:LINE: warning: WHAT".
bool parseBvh(std::string_view text, std::string_view fileName, SkelData& out, Clip& clip,
              Diagnostic& diag, std::vector<std::string>* warnings = nullptr);

// parseBvh on text that arrives in pieces, as a file is read: each statement
// is parsed as soon as its line is complete, and each MOTION row straight
// into the clip's values, so that only the unfinished last line is kept
// besides the records, and a bad line stops the reading there. Pieces cut
// anywhere give the same records, warnings and messages as parseBvh on the
// whole text.
class BvhParser {
  public:
    // `textBytes` is the whole text's size when it is known (a file's): a
    // `Frames:` count far beyond it then reserves no more values than the
    // text can hold. 0 for a stream, which reserves the count (within
    // kMaxClipValues).
    explicit BvhParser(std::string_view fileName, std::size_t textBytes = 0);
    BvhParser(const BvhParser&) = delete;
    BvhParser& operator=(const BvhParser&) = delete;
    ~BvhParser();

    // The next piece of the text, cut anywhere. False on an error (diag
    // filled); then nothing more is to be fed.
    bool feed(std::string_view piece, Diagnostic& diag);

    // The end of the text: its last line, then the end's own checks. On
    // success moves the records into `out` and `clip` and appends the
    // warnings to *warnings (when non-null), as parseBvh does; on failure
    // fills diag and leaves them untouched.
    bool finish(SkelData& out, Clip& clip, Diagnostic& diag,
                std::vector<std::string>* warnings = nullptr);

  private:
    std::unique_ptr<bvh::LineParser> m_lines;  // The statements parsed so far.
    std::size_t m_bytes = 0;                   // Fed so far.
};

// Writes `data` and `clip` as BVH text that parseBvh reads back to the same
// records and bit-identical values (every number is written as the shortest
// text that reads back exactly). Tab-indented (at most 64 tabs, so a deep
// chain stays linear in size); joints in depth-first pre-order from the root,
// children in index order (index order itself for anything parseBvh produced);
// End Sites as `End Site` blocks; each other joint with its own CHANNELS in
// its order, `CHANNELS 0` when it has none (three.js's loader needs the line).
// Needs a valid tree (SkelData's contract), and per joint a name as parseBvh
// gives them: non-empty, single-spaced, on one line, not ending in the word
// `{` (or no names at all: joints are then written as joint0, joint1, ...),
// a ChannelList (or none at all: no channels), an End Site flag (or none) set
// only on a leaf without channels. The clip must match: channelCount = the sum
// of the channel counts and values.size() = frameCount * channelCount;
// otherwise the MOTION section says `Frames: 0`.
std::string formatBvh(const SkelData& data, const Clip& clip);

}  // namespace skel
