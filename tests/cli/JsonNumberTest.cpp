// dump's numbers (writeNumber): the shortest decimal that reads back to the
// float, in nlohmann::json's layout, checked on many random floats.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "cli/JsonDump.h"

namespace {

std::string text(float f) {
    char buf[skel::cli::kMaxNumberChars];
    return std::string(buf, skel::cli::writeNumber(buf, f));
}

// Whether the whole of `s` reads as the float f, bit for bit (-0 is not 0).
bool readsBackTo(const std::string& s, float f) {
    float read = 0.0f;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), read);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() &&
           std::memcmp(&read, &f, sizeof f) == 0;
}

// The significant digits of a decimal ("-0.00125" -> "125", "1.5e+20" -> "15").
std::string significand(const std::string& s) {
    std::string digits;
    for (const char c : s.substr(0, s.find('e'))) {
        if (c >= '0' && c <= '9' && !(digits.empty() && c == '0')) {
            digits += c;
        }
    }
    while (digits.size() > 1 && digits.back() == '0') {
        digits.pop_back();
    }
    return digits;
}

// Whether a decimal of `count` significant digits reads back to f: the one
// nearest to f, and the one either side of it.
bool someDecimalOfReadsBack(float f, int count) {
    const float magnitude = std::fabs(f);
    char nearest[64];
    std::snprintf(nearest, sizeof nearest, "%.*e", count - 1, static_cast<double>(magnitude));
    const std::string s = nearest;
    const int exponent = std::stoi(s.substr(s.find('e') + 1));
    std::string digits = significand(s);
    digits.resize(static_cast<std::size_t>(count), '0');
    const long long m = std::stoll(digits);
    long long low = 1;  // 10^(count - 1): the least of `count` digits
    for (int i = 1; i < count; ++i) {
        low *= 10;
    }
    for (long long candidate : {m - 1, m, m + 1}) {
        int e = exponent;
        if (candidate < low) {  // 9.99e4 below 1.00e5
            candidate = low * 10 - 1;
            --e;
        } else if (candidate >= low * 10) {  // 1.00e6 above 9.99e5
            candidate = low;
            ++e;
        }
        const std::string c = std::to_string(candidate);
        const std::string decimal = c.substr(0, 1) + "." + c.substr(1) + "e" + std::to_string(e);
        if (readsBackTo(decimal, magnitude)) {
            return true;
        }
    }
    return false;
}

}  // namespace

TEST(CliDumpNumber, LaysOutLikeNlohmann) {
    const std::pair<float, const char*> cases[] = {
        {0.0f, "0.0"},
        {-0.0f, "-0.0"},
        {1.0f, "1.0"},
        {-2.0f, "-2.0"},
        {1200.0f, "1200.0"},
        {0.25f, "0.25"},
        {0.24f, "0.24"},
        {0.0012f, "0.0012"},
        {1e-4f, "0.0001"},
        {9.9e-5f, "9.9e-05"},
        {1e14f, "100000000000000.0"},
        {1e15f, "1e+15"},
        {-1.5e-7f, "-1.5e-07"},
        {3.0e20f, "3e+20"},
        {std::numeric_limits<float>::max(), "3.4028235e+38"},
        {std::numeric_limits<float>::denorm_min(), "1e-45"},
        {std::numeric_limits<float>::infinity(), "null"},
        {-std::numeric_limits<float>::infinity(), "null"},
        {std::numeric_limits<float>::quiet_NaN(), "null"},
    };
    for (const auto& [f, expected] : cases) {
        EXPECT_EQ(text(f), expected);
    }
}

// Any finite float: its text reads back to it, no decimal of one digit fewer
// does, and nlohmann::json writes the double of that text the same way,
// unless nlohmann's Grisu2 finds no shortest digits for it (then its text is
// longer, for the same double).
TEST(CliDumpNumber, ShortestRoundTripInNlohmannsLayout) {
    std::mt19937 random(36);
    int longerInNlohmann = 0;
    int checked = 0;
    for (int i = 0; i < 300000; ++i) {
        const auto bits = static_cast<std::uint32_t>(random());
        float f = 0.0f;
        std::memcpy(&f, &bits, sizeof f);
        if (!std::isfinite(f)) {
            continue;
        }
        ++checked;
        const std::string ours = text(f);
        ASSERT_TRUE(readsBackTo(ours, f)) << ours;
        const int digits = static_cast<int>(significand(ours).size());
        if (digits > 1) {
            ASSERT_FALSE(someDecimalOfReadsBack(f, digits - 1)) << ours;
        }
        double d = 0.0;
        std::from_chars(ours.data(), ours.data() + ours.size(), d);
        const std::string theirs = nlohmann::json(d).dump();
        if (theirs.size() == ours.size()) {
            ASSERT_EQ(ours, theirs);
        } else {
            ASSERT_GT(theirs.size(), ours.size()) << ours;
            ASSERT_EQ(nlohmann::json::parse(theirs).get<double>(), d) << ours;
            ++longerInNlohmann;
        }
    }
    // Grisu2 misses the shortest for under 1% of floats, most of them
    // above 1e6.
    EXPECT_LT(longerInNlohmann, checked / 100);
}
