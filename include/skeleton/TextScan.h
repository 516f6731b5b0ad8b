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
