#include "skeleton/formats/Fields.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

namespace skel::text {

namespace {

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

// from_chars takes no leading '+'; C float syntax does. Strip one, but only in
// front of a digit or '.', so "+-1" and "++1" stay malformed.
std::string_view stripPlus(std::string_view s) {
    if (s.size() >= 2 && s[0] == '+' && (isDigit(s[1]) || s[1] == '.')) {
        s.remove_prefix(1);
    }
    return s;
}

// True when the number `s` (which from_chars found out of range) stands for
// a magnitude below 1: it underflowed rather than overflowed.
bool belowOne(std::string_view s) {
    long exponent = 0;  // Of the first significant digit.
    bool seenPoint = false, seenDigit = false;
    std::size_t i = !s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0;
    for (; i < s.size() && (isDigit(s[i]) || s[i] == '.'); ++i) {
        if (s[i] == '.') {
            seenPoint = true;
        } else if (!seenDigit && s[i] == '0') {
            exponent -= seenPoint ? 1 : 0;
        } else if (!seenDigit) {
            seenDigit = true;
        } else if (!seenPoint) {
            ++exponent;
        }
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        const bool negative = i < s.size() && s[i] == '-';
        if (i < s.size() && (s[i] == '-' || s[i] == '+')) {
            ++i;
        }
        long written = 0;
        for (; i < s.size() && isDigit(s[i]); ++i) {
            written = std::min(written * 10 + (s[i] - '0'), 100'000L);
        }
        exponent += negative ? -written : written;
    }
    return exponent < 0;
}

// The number at the start of `text`; `used` is its length.
template <class T>
NumberError readReal(std::string_view text, T& out, std::size_t& used) {
    const std::string_view s = stripPlus(text);
    const std::size_t plus = text.size() - s.size();
    T value{};
    const auto [ptr, ec] =
        std::from_chars(s.data(), s.data() + s.size(), value, std::chars_format::general);
    used = ec == std::errc::invalid_argument ? 0 : plus + static_cast<std::size_t>(ptr - s.data());
    if (used == 0) {
        return NumberError::kNotANumber;
    }
    if (ec == std::errc::result_out_of_range) {
        if (!belowOne(s.substr(0, used - plus))) {
            return NumberError::kOutOfRange;
        }
        value = s[0] == '-' ? -T(0) : T(0);
    } else if (!std::isfinite(value)) {
        return NumberError::kNotFinite;  // from_chars reads "inf" and "nan" too.
    }
    out = value;
    return NumberError::kNone;
}

template <class T>
NumberError parseReal(std::string_view field, T& out) {
    T value{};
    std::size_t used = 0;
    const NumberError e = readReal(field, value, used);
    if (used != field.size()) {
        return NumberError::kNotANumber;
    }
    if (e == NumberError::kNone) {
        out = value;
    }
    return e;
}

}  // namespace

NumberError parseFloat(std::string_view field, float& out) {
    return parseReal(field, out);
}

NumberError parseFloat(std::string_view field, double& out) {
    return parseReal(field, out);
}

NumberError parseFloatPrefix(std::string_view text, float& out, std::size_t& used) {
    return readReal(text, out, used);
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
