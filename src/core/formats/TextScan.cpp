#include "skeleton/formats/TextScan.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace skel::text {

namespace {

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// from_chars takes no leading '+'; C float syntax does. Strip one, but only in
// front of a digit or '.', so "+-1" and "++1" stay malformed.
std::string_view stripPlus(std::string_view s) {
    if (s.size() >= 2 && s[0] == '+' &&
        (std::isdigit(static_cast<unsigned char>(s[1])) || s[1] == '.')) {
        s.remove_prefix(1);
    }
    return s;
}

}  // namespace

LineScanner::LineScanner(std::string_view text, std::string_view fileName, std::size_t maxLineBytes,
                         int linesBefore)
    : m_text(text), m_file(fileName), m_maxLine(maxLineBytes), m_line(linesBefore) {
    if (linesBefore == 0 && m_text.substr(0, 3) == "\xEF\xBB\xBF") {
        m_pos = 3;
    }
}

bool LineScanner::next(Diagnostic& diag) {
    while (!m_error && m_pos < m_text.size()) {
        ++m_line;
        const std::size_t end = std::min(m_text.find('\n', m_pos), m_text.size());
        std::string_view line = m_text.substr(m_pos, end - m_pos);
        m_pos = end + 1;

        if (line.size() > m_maxLine) {
            m_error = true;
            fail(&diag, std::string(m_file), m_line,
                 "line is longer than the limit of " + std::to_string(m_maxLine) + " bytes");
            return false;
        }
        if (line.find('\0') != std::string_view::npos) {
            m_error = true;
            fail(&diag, std::string(m_file), m_line, "NUL byte in line: this is not a text file");
            return false;
        }
        line = line.substr(0, line.find('#'));

        m_count = 0;
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && isSpace(line[i])) {
                ++i;
            }
            if (i == line.size()) {
                break;
            }
            const std::size_t start = i;
            while (i < line.size() && !isSpace(line[i])) {
                ++i;
            }
            if (m_count < kMaxFields) {
                m_fields[m_count] = line.substr(start, i - start);
            }
            ++m_count;
        }
        if (m_count > 0) {
            return true;
        }
    }
    return false;
}

NumberError parseFloat(std::string_view field, float& out) {
    const std::string_view s = stripPlus(field);
    // from_chars also reads "inf" and "nan"; name those precisely.
    float value = 0.0f;
    const auto [ptr, ec] =
        std::from_chars(s.data(), s.data() + s.size(), value, std::chars_format::general);
    if (ec == std::errc::result_out_of_range) {
        return NumberError::kOutOfRange;
    }
    if (ec != std::errc() || ptr != s.data() + s.size()) {
        return NumberError::kNotANumber;
    }
    if (!std::isfinite(value)) {
        return NumberError::kNotFinite;
    }
    out = value;
    return NumberError::kNone;
}

NumberError parseInt(std::string_view field, int& out) {
    const std::string_view s = stripPlus(field);
    int value = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec == std::errc::result_out_of_range) {
        return NumberError::kIntOutOfRange;
    }
    if (ec != std::errc() || ptr != s.data() + s.size()) {
        float f = 0.0f;
        return parseFloat(field, f) == NumberError::kNone ? NumberError::kNotAnInteger
                                                          : NumberError::kNotANumber;
    }
    out = value;
    return NumberError::kNone;
}

std::string quoteField(std::string_view field) {
    constexpr std::size_t kShown = 32;
    std::string q = "'";
    for (std::size_t i = 0; i < field.size() && i < kShown; ++i) {
        const unsigned char c = static_cast<unsigned char>(field[i]);
        if (c >= 0x20 && c < 0x7f) {
            q += static_cast<char>(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", c);
            q += buf;
        }
    }
    if (field.size() > kShown) {
        q += "...";
    }
    return q + "'";
}

const char* describe(NumberError e) {
    switch (e) {
        case NumberError::kNone:
            return "is valid";
        case NumberError::kNotANumber:
            return "is not a number";
        case NumberError::kNotFinite:
            return "is not a finite number";
        case NumberError::kOutOfRange:
            return "is outside the range of a float";
        case NumberError::kIntOutOfRange:
            return "is outside the range of an int";
        case NumberError::kNotAnInteger:
            return "is not an integer";
    }
    return "is invalid";
}

}  // namespace skel::text
