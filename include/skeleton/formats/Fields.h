// Fields: one field of a line of text read as a number, and a field quoted
// for a message. Every text input reads its numbers and words here (.skel,
// BVH and .pose files, and the viewer's pose prompt), so each says the same
// of the same field.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace skel::text {

enum class NumberError {
    kNone,
    kNotANumber,
    kNotFinite,
    kOutOfRange,
    kIntOutOfRange,
    kNotAnInteger
};

// The whole field must be a decimal number in C float syntax (optional sign,
// `+1`, `.5`, `1.`, `1e-007`; no hex). NaN and infinities are kNotFinite;
// magnitudes too large for the type are kOutOfRange. A magnitude too small
// for the type (1e-50 for a float) reads as a zero of its sign, as strtod
// reads it: one rule for every format. On an error `out` is unchanged.
NumberError parseFloat(std::string_view field, float& out);
NumberError parseFloat(std::string_view field, double& out);

// The number `text` starts with, by the same rules, for a reader that walks
// a line itself: sets `used` to the bytes the number takes (0, and
// kNotANumber, when text does not start with one). What follows the number
// is the caller's to check: parseFloat(field) is parseFloatPrefix(field)
// with used == field.size().
NumberError parseFloatPrefix(std::string_view text, float& out, std::size_t& used);

// The whole field must be a decimal integer (optional sign) that fits in an
// int: kIntOutOfRange when it does not, kNotAnInteger for a number that is
// not whole (`1.5`, `1e3`). On an error `out` is unchanged.
NumberError parseInt(std::string_view field, int& out);

// A field quoted for a message: printable ASCII kept, other bytes as \xNN,
// cut to a readable length.
std::string quoteField(std::string_view field);

// What is wrong with a field, for messages: "is not a number", "is outside
// the range of a float", ...
const char* describe(NumberError e);

}  // namespace skel::text
