// TextScan: the line scanner and number parsing shared by every text input:
// .skel and .pose files, and the window's terminal prompt.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>

#include "skeleton/formats/Diagnostic.h"

namespace skel::text {

// Splits text into lines, stripping a leading UTF-8 BOM, CR before LF and `#`
// comments, and splitting the rest into whitespace-separated fields.
class LineScanner {
  public:
    static constexpr std::size_t kMaxFields = 8;

    // `text` follows `linesBefore` lines of the same file (numbering goes on
    // from there); a byte order mark is stripped only at the file's start.
    LineScanner(std::string_view text, std::string_view fileName, std::size_t maxLineBytes,
                int linesBefore = 0);

    // Advances to the next line with at least one field. Returns false at the
    // end of the text or on an error (then error() is true and diag is filled).
    bool next(Diagnostic& diag);

    bool error() const { return m_error; }
    int lineNumber() const { return m_line; }
    std::size_t fieldCount() const { return m_count; }
    std::string_view field(std::size_t i) const { return m_fields[i]; }

  private:
    std::string_view m_text;
    std::string_view m_file;
    std::size_t m_maxLine;
    std::size_t m_pos = 0;
    int m_line = 0;
    bool m_error = false;
    std::size_t m_count = 0;
    std::string_view m_fields[kMaxFields];
};

// The lines of a text that arrives in pieces cut anywhere (a file read a
// chunk at a time): feed() hands each piece's complete lines to `onLine`
// through one LineScanner, numbered as in the whole text, and keeps the line
// that has not ended for the next piece; finish() hands on that last line. A
// line longer than the limit fails as soon as it is, without its end.
// onLine(const LineScanner&, Diagnostic&) returns false to stop (diag filled).
class LineFeed {
  public:
    LineFeed(std::string_view fileName, std::size_t maxLineBytes)
        : m_file(fileName), m_maxLine(maxLineBytes) {}

    template <class OnLine>
    bool feed(std::string_view piece, OnLine&& onLine, Diagnostic& diag);
    template <class OnLine>
    bool finish(OnLine&& onLine, Diagnostic& diag);

  private:
    template <class OnLine>
    bool scan(std::string_view lines, OnLine& onLine, Diagnostic& diag);

    std::string m_file;
    std::size_t m_maxLine;
    std::string m_partial;  // The line begun and not yet ended.
    int m_lines = 0;        // The lines before it.
};

template <class OnLine>
bool LineFeed::feed(std::string_view piece, OnLine&& onLine, Diagnostic& diag) {
    if (const std::size_t end = piece.rfind('\n'); end != std::string_view::npos) {
        std::string_view lines = piece.substr(0, end + 1);
        if (!m_partial.empty()) {
            // The line begun in an earlier piece ends in this one.
            const std::size_t first = lines.find('\n') + 1;
            m_partial.append(lines.substr(0, first));
            lines.remove_prefix(first);
            if (!scan(m_partial, onLine, diag)) {
                return false;
            }
            m_partial.clear();
        }
        if (!scan(lines, onLine, diag)) {
            return false;
        }
        piece.remove_prefix(end + 1);
    }
    // An unended line is kept up to a few bytes past the limit, enough to
    // know it is over (a byte order mark aside).
    const std::size_t kept = m_maxLine + 4;
    m_partial.append(piece.substr(0, kept - std::min(m_partial.size(), kept)));
    const bool bom = m_lines == 0 && m_partial.compare(0, 3, "\xEF\xBB\xBF") == 0;
    if (m_partial.size() - (bom ? 3 : 0) > m_maxLine) {
        scan(m_partial, onLine, diag);  // Fails it: the length is the scanner's first check.
        return false;
    }
    return true;
}

template <class OnLine>
bool LineFeed::finish(OnLine&& onLine, Diagnostic& diag) {
    const bool ok = m_partial.empty() || scan(m_partial, onLine, diag);
    m_partial.clear();
    return ok;
}

template <class OnLine>
bool LineFeed::scan(std::string_view lines, OnLine& onLine, Diagnostic& diag) {
    LineScanner scanner(lines, m_file, m_maxLine, m_lines);
    while (scanner.next(diag)) {
        if (!onLine(scanner, diag)) {
            return false;
        }
    }
    m_lines = scanner.lineNumber();
    return !scanner.error();
}

enum class NumberError {
    kNone,
    kNotANumber,
    kNotFinite,
    kOutOfRange,
    kIntOutOfRange,
    kNotAnInteger
};

// The whole field must be a decimal float (optional sign, C float syntax, no
// hex). NaN and infinities are rejected, as are values outside float range.
NumberError parseFloat(std::string_view field, float& out);

// The whole field must be a decimal integer that fits in an int.
NumberError parseInt(std::string_view field, int& out);

// A field quoted for a message: printable ASCII kept, other bytes as \xNN,
// cut to a readable length.
std::string quoteField(std::string_view field);

// "is not a number" etc., for messages.
const char* describe(NumberError e);

}  // namespace skel::text
