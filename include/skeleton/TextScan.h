// TextScan: the line scanner and number parsing shared by every text input:
// .skel and .pose files, and the window's terminal prompt.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>

#include "skeleton/Diagnostic.h"

namespace skel::text {

// Splits text into lines, stripping a leading UTF-8 BOM, CR before LF and `#`
// comments, and splitting the rest into whitespace-separated fields.
class LineScanner {
  public:
    static constexpr std::size_t kMaxFields = 8;

    LineScanner(std::string_view text, std::string_view fileName, std::size_t maxLineBytes);

    // Advances to the next line with at least one field. Returns false at the
    // end of the text or on an error (then error() is true and diag is filled).
    bool next(Diagnostic& diag);

    // The text from the start of the next line on, and a step over one line
    // of `bytes` (through its newline) that the caller has read on its own:
    // a fast path for lines of a known shape, which leaves every other line
    // to next().
    std::string_view rest() const { return m_text.substr(std::min(m_pos, m_text.size())); }
    void skipLine(std::size_t bytes) {
        m_pos += bytes;
        ++m_line;
    }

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
