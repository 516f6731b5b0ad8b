// LineFeed: the lines of a text that arrives in pieces, the one line reader
// of .skel, BVH and .pose (private to the core).
//
// A piece may be cut anywhere. feed() hands each line of it that has ended
// to `onLine`, numbered as in the whole text, and keeps the line that has
// not ended for the next piece; finish() hands on that last line. For every
// format:
//   - a UTF-8 byte order mark at the start of the text is not part of line 1;
//   - a line ends at LF (and, with loneCrEndsLine, at CRLF or a lone CR, which
//     are then not part of it); otherwise a CR is a byte of its line;
//   - a NUL byte is the text's error, reported once the lines before its own
//     are handed on (an error in them comes first): `NUL byte in line: this
//     is not a text file` at its line, or `NUL byte: this is not a text
//     file` at its line and column when the format names columns;
//   - a line longer than maxLineBytes fails as soon as it is, without its end.
// onLine(const Line&, Diagnostic&) returns false to stop (diag filled); a
// false from feed() or finish() means nothing more is to be fed.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>

#include "skeleton/formats/Diagnostic.h"

namespace skel::text {

// What differs between formats.
struct LineRules {
    std::size_t maxLineBytes = 0;  // Longest line without its end; 0 for no limit.
    bool loneCrEndsLine = false;   // CRLF and a lone CR end a line too.
    bool columns = false;          // Messages name a column.
};

// One line of the text, without its line end.
struct Line {
    std::string_view text;
    int number = 0;  // 1-based.
};

class LineFeed {
  public:
    LineFeed(std::string_view fileName, LineRules rules) : m_file(fileName), m_rules(rules) {}

    template <class OnLine>
    bool feed(std::string_view piece, OnLine&& onLine, Diagnostic& diag);
    template <class OnLine>
    bool finish(OnLine&& onLine, Diagnostic& diag);

    // After finish(): the line and column just past the text's last byte
    // (column 1 of the line after a final line end).
    int endLine() const { return m_endLine; }
    int endColumn() const { return m_endColumn; }
    const std::string& file() const { return m_file; }

  private:
    template <class OnLine>
    bool lines(const char* p, const char* end, OnLine& onLine, Diagnostic& diag);
    template <class OnLine>
    bool endPartial(std::size_t endBytes, OnLine& onLine, Diagnostic& diag);
    template <class OnLine>
    bool emit(std::string_view text, OnLine& onLine, Diagnostic& diag);
    bool keep(const char* p, const char* end, Diagnostic& diag);
    bool pendingCr() const {
        return m_rules.loneCrEndsLine && !m_partial.empty() && m_partial.back() == '\r';
    }
    std::string_view partialLine() const;  // m_partial without a BOM or pending CR.
    bool failNul(Diagnostic& diag) const;
    bool failLength(int line, Diagnostic& diag) const;

    std::string m_file;
    LineRules m_rules;
    std::string m_partial;  // The line begun and not yet ended.
    int m_lines = 0;        // The lines before it.
    int m_endLine = 1;
    int m_endColumn = 1;
};

template <class OnLine>
bool LineFeed::feed(std::string_view piece, OnLine&& onLine, Diagnostic& diag) {
    const std::size_t nul = piece.find('\0');
    const std::string_view body = piece.substr(0, nul);
    if (!lines(body.data(), body.data() + body.size(), onLine, diag)) {
        return false;
    }
    if (nul == std::string_view::npos) {
        return true;
    }
    // A CR just before the NUL byte ended its line alone.
    return (!pendingCr() || endPartial(1, onLine, diag)) && failNul(diag);
}

template <class OnLine>
bool LineFeed::finish(OnLine&& onLine, Diagnostic& diag) {
    if (pendingCr()) {
        if (!endPartial(1, onLine, diag)) {
            return false;
        }
    } else if (!m_partial.empty()) {
        const int column = static_cast<int>(partialLine().size()) + 1;
        if (!endPartial(0, onLine, diag)) {
            return false;
        }
        m_endLine = m_lines;
        m_endColumn = column;
        return true;
    }
    m_endLine = m_lines + 1;
    m_endColumn = 1;
    return true;
}

// Hands on the lines that [p, end) ends, and keeps the rest.
template <class OnLine>
bool LineFeed::lines(const char* p, const char* end, OnLine& onLine, Diagnostic& diag) {
    const bool cr = m_rules.loneCrEndsLine;
    if (p < end && pendingCr()) {
        // The kept line ended in a CR: alone, or the first half of a CRLF.
        if (!endPartial(1, onLine, diag)) {
            return false;
        }
        p += *p == '\n' ? 1 : 0;
    }
    // The next LF at or after p, found once (a text of lone CRs is not
    // searched for LFs once per line), and a CR searched for before it only.
    const auto find = [](const char* from, const char* to, char c) {
        const void* hit = std::memchr(from, c, static_cast<std::size_t>(to - from));
        return hit ? static_cast<const char*>(hit) : to;
    };
    const char* lf = nullptr;
    while (p < end) {
        lf = !lf || lf < p ? find(p, end, '\n') : lf;
        const char* const e = cr ? find(p, lf, '\r') : lf;
        if (e == end || (*e == '\r' && e + 1 == end)) {
            break;  // Not ended yet (a final CR may be half of a CRLF).
        }
        const char* const next = e + (*e == '\r' && e[1] == '\n' ? 2 : 1);
        if (!m_partial.empty()) {
            // The line begun in an earlier piece ends here.
            if (!keep(p, e, diag) || !endPartial(0, onLine, diag)) {
                return false;
            }
        } else if (!emit(std::string_view(p, static_cast<std::size_t>(e - p)), onLine, diag)) {
            return false;
        }
        p = next;
    }
    return keep(p, end, diag);
}

// Hands on the kept line, less its last `endBytes` (a line end kept).
template <class OnLine>
bool LineFeed::endPartial(std::size_t endBytes, OnLine& onLine, Diagnostic& diag) {
    m_partial.resize(m_partial.size() - endBytes);
    const bool ok = emit(m_partial, onLine, diag);
    m_partial.clear();
    return ok;
}

template <class OnLine>
bool LineFeed::emit(std::string_view text, OnLine& onLine, Diagnostic& diag) {
    ++m_lines;
    if (m_lines == 1 && text.substr(0, 3) == "\xEF\xBB\xBF") {
        text.remove_prefix(3);
    }
    if (m_rules.maxLineBytes > 0 && text.size() > m_rules.maxLineBytes) {
        return failLength(m_lines, diag);
    }
    return onLine(Line{text, m_lines}, diag);
}

// Splits a line into whitespace-separated fields, less a `#` comment: the
// fields of a .skel or .pose line. Blanks are space, tab, CR, VT and FF.
class LineFields {
  public:
    static constexpr std::size_t kMaxFields = 8;

    explicit LineFields(std::string_view line);

    // How many fields the line has; only the first kMaxFields are kept.
    std::size_t count() const { return m_count; }
    std::string_view field(std::size_t i) const { return m_fields[i]; }

  private:
    std::size_t m_count = 0;
    std::string_view m_fields[kMaxFields];
};

}  // namespace skel::text
