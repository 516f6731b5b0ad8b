#include "FastDecimal.h"

#include <cstdint>

namespace skel::detail {

namespace {

constexpr int kMaxDigits = 7;  // 10^7 - 1 < 2^24: every such m is a float.
constexpr int kMaxPower = 10;  // 10^10 = 2^10 * 5^10, and 5^10 < 2^24.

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
    std::uint32_t m = 0;
    int significant = 0;  // Digits from the first non-zero one.
    int power = 0;        // Of ten, to apply to m.
    int digits = 0;       // Of the mantissa, zeros included.
    for (; p < end && isDigit(*p); ++p, ++digits) {
        if (m != 0 || *p != '0') {
            if (++significant > kMaxDigits) {
                return nullptr;
            }
            m = m * 10 + static_cast<std::uint32_t>(*p - '0');
        }
    }
    if (p < end && *p == '.') {
        for (++p; p < end && isDigit(*p); ++p, ++digits) {
            if (m != 0 || *p != '0') {
                if (++significant > kMaxDigits) {
                    return nullptr;
                }
                m = m * 10 + static_cast<std::uint32_t>(*p - '0');
            }
            if (--power < -kMaxPower - 3) {  // Leading zeros past any exponent's help.
                return nullptr;
            }
        }
    }
    if (digits == 0) {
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
    } else if (power < -kMaxPower || power > kMaxPower) {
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
