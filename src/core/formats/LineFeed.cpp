#include "formats/LineFeed.h"

namespace skel::text {

namespace {

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

}  // namespace

// Keeps [p, end) as (more of) the line not yet ended: up to a few bytes past
// the limit, enough to know that it is over (a byte order mark aside).
bool LineFeed::keep(const char* p, const char* end, Diagnostic& diag) {
    std::size_t bytes = static_cast<std::size_t>(end - p);
    if (m_rules.maxLineBytes > 0) {
        const std::size_t kept = m_rules.maxLineBytes + 4;
        bytes = std::min(bytes, kept - std::min(m_partial.size(), kept));
    }
    m_partial.append(p, bytes);
    if (m_rules.maxLineBytes > 0 && partialLine().size() > m_rules.maxLineBytes) {
        return failLength(m_lines + 1, diag);
    }
    return true;
}

std::string_view LineFeed::partialLine() const {
    std::string_view line = m_partial;
    if (m_lines == 0 && line.substr(0, 3) == "\xEF\xBB\xBF") {
        line.remove_prefix(3);
    }
    if (pendingCr()) {
        line.remove_suffix(1);
    }
    return line;
}

bool LineFeed::failNul(Diagnostic& diag) const {
    const int line = m_lines + 1;
    if (m_rules.columns) {
        return fail(&diag, m_file, line, static_cast<int>(partialLine().size()) + 1,
                    "NUL byte: this is not a text file");
    }
    return fail(&diag, m_file, line, "NUL byte in line: this is not a text file");
}

bool LineFeed::failLength(int line, Diagnostic& diag) const {
    return fail(
        &diag, m_file, line,
        "line is longer than the limit of " + std::to_string(m_rules.maxLineBytes) + " bytes");
}

LineFields::LineFields(std::string_view line) {
    line = line.substr(0, line.find('#'));
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isBlank(line[i])) {
            ++i;
        }
        if (i == line.size()) {
            break;
        }
        const std::size_t start = i;
        while (i < line.size() && !isBlank(line[i])) {
            ++i;
        }
        if (m_count < kMaxFields) {
            m_fields[m_count] = line.substr(start, i - start);
        }
        ++m_count;
    }
}

}  // namespace skel::text
