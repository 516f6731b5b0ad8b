// Reading a short decimal number exactly, faster than std::from_chars
// (private to the core; the .skel loader's plain-line path uses it).
//
// Nearly every number in a .skel file is a short decimal such as "-0.0123"
// or "7.194e-05": m * 10^e, where m, its digits read as one integer, is at
// most 2^24 and the power of ten is within 10 either way. Both m and 10^|e|
// are then floats exactly (5^10 < 2^24). One IEEE multiply
// or divide of two exact floats rounds once, to the float nearest the exact
// result, which is what std::from_chars returns for the same text (Clinger's
// fast path). readShortDecimal does only that, and declines everything
// else, to be read by std::from_chars.
#pragma once

namespace skel::detail {

// Reads -?D*(.D*)?([eE][-+]?D+)? at [p, end) (at least one digit before the
// exponent) when it has at most 19 digits, which read as one integer make
// at most 2^24, its power of ten is within 10 either way, and it ends at
// `end` or before a character that cannot continue a number (anything but a
// digit, '.', 'e', 'E', '-', '+', '_' or a letter). Then sets `value` to
// exactly what std::from_chars(p, end, value) gives and returns the end of
// the number; else returns nullptr and leaves `value` alone.
const char* readShortDecimal(const char* p, const char* end, float& value);

}  // namespace skel::detail
