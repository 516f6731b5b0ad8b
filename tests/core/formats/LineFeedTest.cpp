// The line feed every text format reads through, and the number reader
// they share: lines, numbers, line ends, NUL bytes and limits, whole or cut
// into pieces anywhere.
#include "formats/LineFeed.h"

#include <random>
#include <vector>

#include "TestUtil.h"
#include "skeleton/formats/Fields.h"

using skel::Diagnostic;
using skel::text::LineFeed;
using skel::text::LineRules;
using skel::text::NumberError;

namespace {

struct Fed {
    std::vector<std::pair<int, std::string>> lines;
    bool ok = false;
    std::string message;
    int endLine = 0, endColumn = 0;
    bool operator==(const Fed& o) const {
        return lines == o.lines && ok == o.ok && message == o.message && endLine == o.endLine &&
               endColumn == o.endColumn;
    }
};

// `text` fed in pieces of `piece` bytes (0: whole); a line "stop" is an error.
Fed feed(std::string_view text, LineRules rules, std::size_t piece = 0) {
    Fed out;
    LineFeed lines("t", rules);
    const auto onLine = [&](const skel::text::Line& line, Diagnostic& d) {
        out.lines.emplace_back(line.number, std::string(line.text));
        return line.text != "stop" || skel::fail(&d, "t", line.number, "stopped");
    };
    Diagnostic d;
    bool ok = true;
    const std::size_t size = piece == 0 ? std::max<std::size_t>(text.size(), 1) : piece;
    for (std::size_t at = 0; ok && at < text.size(); at += size) {
        ok = lines.feed(text.substr(at, size), onLine, d);
    }
    out.ok = ok && lines.finish(onLine, d);
    out.message = out.ok ? "" : d.str();
    if (out.ok) {
        out.endLine = lines.endLine();
        out.endColumn = lines.endColumn();
    }
    return out;
}

// The lines of a text without NUL bytes, split the plain way.
std::vector<std::pair<int, std::string>> plainLines(std::string_view text, bool cr) {
    std::vector<std::pair<int, std::string>> lines;
    // A last line without an end (a byte order mark alone is one).
    const bool open = !text.empty() && text.back() != '\n' && !(cr && text.back() == '\r');
    if (text.substr(0, 3) == "\xEF\xBB\xBF") {
        text.remove_prefix(3);
    }
    std::string line;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n' || (cr && c == '\r')) {
            lines.emplace_back(static_cast<int>(lines.size()) + 1, line);
            line.clear();
            i += cr && c == '\r' && i + 1 < text.size() && text[i + 1] == '\n' ? 1 : 0;
        } else {
            line += c;
        }
    }
    if (open) {
        lines.emplace_back(static_cast<int>(lines.size()) + 1, line);
    }
    return lines;
}

const LineRules kSkel{4096, false, false};
const LineRules kBvh{0, true, true};

}  // namespace

TEST(LineFeed, LinesEndAtLfOrAlsoAtCrlfAndALoneCr) {
    const std::string text =
        "\xEF\xBB\xBF"
        "a b\r\nc\rd\n\ne";
    EXPECT_EQ(feed(text, kSkel).lines, (std::vector<std::pair<int, std::string>>{
                                           {1, "a b\r"}, {2, "c\rd"}, {3, ""}, {4, "e"}}));
    EXPECT_EQ(feed(text, kBvh).lines, (std::vector<std::pair<int, std::string>>{
                                          {1, "a b"}, {2, "c"}, {3, "d"}, {4, ""}, {5, "e"}}));
}

TEST(LineFeed, TheEndIsAfterTheLastByte) {
    const Fed ended = feed("ab\ncd\n", kBvh);
    EXPECT_EQ(ended.endLine, 3);
    EXPECT_EQ(ended.endColumn, 1);
    const Fed open = feed(
        "\xEF\xBB\xBF"
        "abc",
        kBvh);
    EXPECT_EQ(open.endLine, 1);
    EXPECT_EQ(open.endColumn, 4);  // The byte order mark is not a column.
    const Fed cr = feed("ab\r", kBvh, 1);
    EXPECT_EQ(cr.lines.size(), 1u);
    EXPECT_EQ(cr.endLine, 2);
    const Fed empty = feed("", kSkel);
    EXPECT_TRUE(empty.lines.empty());
    EXPECT_EQ(empty.endLine, 1);
    EXPECT_EQ(empty.endColumn, 1);
}

TEST(LineFeed, PiecesCutAnywhereGiveTheLinesOfTheWholeText) {
    std::mt19937 rng(36);
    const char bytes[] = {'a', ' ', '\n', '\r', '\xEF', '\xBB', '\xBF'};
    for (int trial = 0; trial < 500; ++trial) {
        std::string text = trial % 3 == 0 ? "\xEF\xBB\xBF" : "";
        for (std::size_t n = rng() % 40; n > 0; --n) {
            text += bytes[rng() % sizeof bytes];
        }
        for (const LineRules rules : {kSkel, kBvh}) {
            const Fed whole = feed(text, rules);
            ASSERT_TRUE(whole.ok) << whole.message;
            ASSERT_EQ(whole.lines, plainLines(text, rules.loneCrEndsLine))
                << ::testing::PrintToString(text);
            for (const std::size_t piece : {1, 2, 3, 7}) {
                ASSERT_EQ(feed(text, rules, piece), whole) << ::testing::PrintToString(text);
            }
        }
    }
}

TEST(LineFeed, ANulByteIsAnErrorAfterTheLinesBeforeIts) {
    const std::string text("ab\nc\0d\n", 7);
    for (const std::size_t piece : {0, 1, 2, 4}) {
        const Fed skel = feed(text, kSkel, piece);
        EXPECT_EQ(skel.lines, (std::vector<std::pair<int, std::string>>{{1, "ab"}})) << piece;
        EXPECT_EQ(skel.message, "t:2: error: NUL byte in line: this is not a text file");
        EXPECT_EQ(feed(text, kBvh, piece).message,
                  "t:2:2: error: NUL byte: this is not a text file");
    }
    // An error in a line before the NUL byte's is the error.
    EXPECT_EQ(feed(std::string("stop\n\0", 6), kSkel).message, "t:1: error: stopped");
    // A lone CR before the NUL byte ends its line.
    EXPECT_EQ(feed(std::string("stop\r\0", 6), kBvh).message, "t:1: error: stopped");
    EXPECT_EQ(feed(std::string("ab\r\0", 4), kBvh, 3).message,
              "t:2:1: error: NUL byte: this is not a text file");
    EXPECT_EQ(feed(std::string("\xEF\xBB\xBF  \0", 6), kBvh, 1).message,
              "t:1:3: error: NUL byte: this is not a text file");
}

TEST(LineFeed, ALineOverTheLimitFailsBeforeItEnds) {
    const LineRules rules{8, false, false};
    EXPECT_TRUE(feed("12345678\n12345678", rules).ok);
    EXPECT_TRUE(feed("\xEF\xBB\xBF"
                     "12345678",
                     rules, 1)
                    .ok);  // The mark is not the line's.
    LineFeed lines("t", rules);
    int seen = 0;
    const auto onLine = [&](const skel::text::Line&, Diagnostic&) { return ++seen > 0; };
    Diagnostic d;
    EXPECT_TRUE(lines.feed("ok\n1234", onLine, d));
    EXPECT_FALSE(lines.feed("56789", onLine, d));  // Not ended, and already too long.
    EXPECT_EQ(d.str(), "t:2: error: line is longer than the limit of 8 bytes");
    EXPECT_EQ(seen, 1);
}

TEST(LineFields, SplitsAtBlanksAndDropsAComment) {
    const skel::text::LineFields f(" 1\t-2\r\v3 \f4 # 5 6");
    ASSERT_EQ(f.count(), 4u);
    EXPECT_EQ(f.field(0), "1");
    EXPECT_EQ(f.field(3), "4");
    EXPECT_EQ(skel::text::LineFields("# all comment").count(), 0u);
    EXPECT_EQ(skel::text::LineFields("1 2 3 4 5 6 7 8 9 10").count(), 10u);
}

// One rule for every format: too small for the type reads as a zero of its
// sign; too large is an error; the whole field must be the number.
TEST(Numbers, UnderflowReadsAsZeroOverflowIsAnError) {
    float f = 7.0f;
    EXPECT_EQ(skel::text::parseFloat("1e-50", f), NumberError::kNone);
    EXPECT_EQ(f, 0.0f);
    EXPECT_EQ(skel::text::parseFloat("-1e-50", f), NumberError::kNone);
    EXPECT_TRUE(f == 0.0f && std::signbit(f));
    EXPECT_EQ(skel::text::parseFloat("+0.00001e-45", f), NumberError::kNone);
    EXPECT_EQ(skel::text::parseFloat("1e-40", f), NumberError::kNone);  // Subnormal: kept.
    EXPECT_GT(f, 0.0f);
    f = 7.0f;
    EXPECT_EQ(skel::text::parseFloat("1e39", f), NumberError::kOutOfRange);
    EXPECT_EQ(skel::text::parseFloat("-100000000000000000000000000000000000000000", f),
              NumberError::kOutOfRange);
    EXPECT_EQ(skel::text::parseFloat("1e99x", f), NumberError::kNotANumber);
    EXPECT_EQ(skel::text::parseFloat("1e-99x", f), NumberError::kNotANumber);
    EXPECT_EQ(skel::text::parseFloat("inf", f), NumberError::kNotFinite);
    EXPECT_EQ(f, 7.0f);  // Untouched by errors.
    double d = 7.0;
    EXPECT_EQ(skel::text::parseFloat("1e-400", d), NumberError::kNone);
    EXPECT_EQ(d, 0.0);
    EXPECT_EQ(skel::text::parseFloat("1e39", d), NumberError::kNone);
    EXPECT_EQ(skel::text::parseFloat("1e400", d), NumberError::kOutOfRange);
    int i = 7;
    EXPECT_EQ(skel::text::parseInt("1e-50", i), NumberError::kNotAnInteger);
    EXPECT_EQ(i, 7);
}

TEST(Numbers, APrefixIsReadAsTheWholeFieldIs) {
    float f = 0.0f;
    std::size_t used = 99;
    EXPECT_EQ(skel::text::parseFloatPrefix("+1.5e1 x", f, used), NumberError::kNone);
    EXPECT_EQ(f, 15.0f);
    EXPECT_EQ(used, 6u);
    EXPECT_EQ(skel::text::parseFloatPrefix("1e-50,", f, used), NumberError::kNone);
    EXPECT_EQ(used, 5u);
    EXPECT_EQ(skel::text::parseFloatPrefix("x1", f, used), NumberError::kNotANumber);
    EXPECT_EQ(used, 0u);
    EXPECT_EQ(skel::text::parseFloatPrefix("1e39 ", f, used), NumberError::kOutOfRange);
    EXPECT_EQ(used, 4u);
}
