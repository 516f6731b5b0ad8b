// readShortDecimal: whenever it reads a number, it gives exactly what
// std::from_chars gives for the same text, bit for bit, and ends where
// from_chars ends; everything it declines is left to from_chars.
#include "FastDecimal.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

namespace {

std::uint32_t bits(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}

// Reads `text` both ways; returns whether the fast path took it. Fails the
// test where the two differ.
bool agrees(const std::string& text) {
    const char* begin = text.data();
    const char* end = begin + text.size();
    float fast = 12345.0f;
    const char* fastEnd = skel::detail::readShortDecimal(begin, end, fast);
    if (!fastEnd) {
        EXPECT_EQ(bits(fast), bits(12345.0f)) << "a declined read changed the value: " << text;
        return false;
    }
    float slow = 0.0f;
    const auto [slowEnd, ec] = std::from_chars(begin, end, slow, std::chars_format::general);
    EXPECT_EQ(ec, std::errc()) << text;
    EXPECT_EQ(bits(fast), bits(slow)) << text << ": " << fast << " against " << slow;
    EXPECT_EQ(fastEnd, slowEnd) << text;
    return true;
}

TEST(FastDecimal, ReadsShortDecimalsAsFromCharsDoes) {
    for (const char* s : {"0",
                          "-0",
                          "0.5",
                          "-0.0123",
                          "7.194e-05",
                          "-7.194e-05",
                          "1e10",
                          "1E-10",
                          "1.5e+3",
                          ".5",
                          "5.",
                          "-.25",
                          "000123.4500",
                          "9999999",
                          "0.0000001",
                          "1234567e-10",
                          "123e9",
                          "3.3 ",
                          "1.5\t",
                          "2\n",
                          "0e999",
                          "-0.000e-999",
                          "0.1",
                          "0.2",
                          "0.3",
                          "12345678",
                          "1.0000000",
                          "16777216e-7",
                          "0.16777216",
                          "1677.7216e-3",
                          "0.00000000000001e10"}) {
        EXPECT_TRUE(agrees(s)) << s;
    }
    float v = 0.0f;
    const std::string negativeZero = "-0.0";
    ASSERT_NE(skel::detail::readShortDecimal(negativeZero.data(),
                                             negativeZero.data() + negativeZero.size(), v),
              nullptr);
    EXPECT_TRUE(std::signbit(v));
}

TEST(FastDecimal, DeclinesWhatItCannotReadExactly) {
    for (const char* s :
         {"",        "-",        ".",         "-.",   "e5",    "1e",     "1e+",
          "1e-",     "16777217", "123456789", "1e11", "1e-11", "123e11", "0.000000000000000000001",
          "1e1000",  "inf",      "nan",       "+1",   "1.5x",  "1..5",   "0x10",
          "1.0e5.3", "1e5e5",    "1-2",       "1+2",  "1_000"}) {
        EXPECT_FALSE(agrees(s)) << s;
    }
}

// Random text of every shape near the path's limits, each followed by what
// may follow a number in a .skel line, or by something that could continue it.
TEST(FastDecimal, RandomTextMatchesFromChars) {
    std::mt19937 rng(7);
    const char* const follows[] = {"", " ", "\t", "\n", "\r\n", ",", "x", ".", "e", "-", "5"};
    auto digits = [&](int n) {
        std::string s;
        for (int i = 0; i < n; ++i) {
            s += static_cast<char>('0' + rng() % 10);
        }
        return s;
    };
    int taken = 0;
    constexpr int kTrials = 300000;
    for (int t = 0; t < kTrials; ++t) {
        std::string s = rng() % 2 ? "-" : "";
        s += digits(static_cast<int>(rng() % 9));
        if (rng() % 3 != 0) {
            s += "." + digits(static_cast<int>(rng() % 13));
        }
        if (rng() % 3 == 0) {
            s += rng() % 2 ? "e" : "E";
            const auto sign = rng() % 3;
            s += sign == 0 ? "" : sign == 1 ? "-" : "+";
            s += digits(1 + static_cast<int>(rng() % 3));
        }
        s += follows[rng() % (sizeof follows / sizeof follows[0])];
        taken += agrees(s) ? 1 : 0;
        if (::testing::Test::HasFailure()) {
            return;
        }
    }
    EXPECT_GT(taken, kTrials / 5) << "the fast path must be exercised";
}

// Every 5-digit mantissa at every power the path takes, and floats printed
// as the project's files and printf print them.
TEST(FastDecimal, MantissasPowersAndPrintedFloats) {
    char buf[64];
    for (int m = 0; m < 100000; m += 7) {
        for (int e = -10; e <= 10; ++e) {
            std::snprintf(buf, sizeof buf, "%de%d", m, e);
            ASSERT_TRUE(agrees(buf)) << buf;
        }
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> any(-2.0f, 2.0f);
    for (int t = 0; t < 200000; ++t) {
        const float f = any(rng) * std::pow(10.0f, static_cast<float>(rng() % 9) - 6.0f);
        for (const char* format : {"%.4g", "%.7g", "%.6f", "%.9g"}) {
            std::snprintf(buf, sizeof buf, format, static_cast<double>(f));
            agrees(buf);
        }
        if (::testing::Test::HasFailure()) {
            return;
        }
    }
}

}  // namespace
