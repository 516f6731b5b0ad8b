#include "FastDecimal.h"

#include <cstddef>
#include <cstdint>

namespace skel::detail {

namespace {

constexpr int kMaxDigits = 19;                 // 10^19 - 1 < 2^64: m cannot overflow.
constexpr std::uint64_t kMaxExact = 1u << 24;  // Every m up to this is a float.
constexpr int kMaxPower = 10;                  // 10^10 = 2^10 * 5^10, and 5^10 < 2^24.

constexpr float kPowersOfTen[kMaxPower + 1] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f,
                                               1e6f, 1e7f, 1e8f, 1e9f, 1e10f};

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

// A character after which from_chars might have read on, or would not have
// matched the same number.
bool continuesNumber(char c) {
    return isDigit(c) || c == '.' || c == '-' || c == '+' || (c >= 'a' && c <= 'z') ||
           (c >= 'A' && c <= 'Z') || c == '_';
}

}  // namespace

const char* readShortDecimal(const char* p, const char* end, float& value) {
    const bool negative = p < end && *p == '-';
    if (negative) {
        ++p;
    }
    // Every digit goes into m, zeros included. Past kMaxDigits of them m may
    // wrap, and the number is declined; only an m of at most 2^24 is taken.
    std::uint64_t m = 0;
    const char* const digitsStart = p;
    for (; p < end && isDigit(*p); ++p) {
        m = m * 10 + static_cast<std::uint64_t>(*p - '0');
    }
    std::ptrdiff_t digits = p - digitsStart;
    int power = 0;  // Of ten, to apply to m.
    if (p < end && *p == '.') {
        const char* const fractionStart = ++p;
        for (; p < end && isDigit(*p); ++p) {
            m = m * 10 + static_cast<std::uint64_t>(*p - '0');
        }
        power = -static_cast<int>(p - fractionStart);
        digits += p - fractionStart;
    }
    if (digits == 0 || digits > kMaxDigits) {
        return nullptr;
    }
    if (p < end && (*p == 'e' || *p == 'E')) {
        ++p;
        const bool negativeExponent = p < end && *p == '-';
        if (p < end && (*p == '-' || *p == '+')) {
            ++p;
        }
        int exponent = 0;
        int exponentDigits = 0;
        for (; p < end && isDigit(*p); ++p) {
            if (++exponentDigits > 3) {
                return nullptr;
            }
            exponent = exponent * 10 + (*p - '0');
        }
        if (exponentDigits == 0) {
            return nullptr;
        }
        power += negativeExponent ? -exponent : exponent;
    }
    if (p < end && continuesNumber(*p)) {
        return nullptr;
    }
    float v;
    if (m == 0) {
        v = 0.0f;
    } else if (m > kMaxExact || power < -kMaxPower || power > kMaxPower) {
        return nullptr;
    } else if (power < 0) {
        v = static_cast<float>(m) / kPowersOfTen[-power];
    } else {
        v = static_cast<float>(m) * kPowersOfTen[power];
    }
    value = negative ? -v : v;
    return p;
}

}  // namespace skel::detail
