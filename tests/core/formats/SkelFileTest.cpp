// The .skel format: what is accepted, and every way a file is rejected, with
// the line and the words of the message.
#include "skeleton/formats/SkelFile.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>

#include "TestUtil.h"

using skel::Diagnostic;
using skel::SkelData;

namespace {

SkelData parseOk(const std::string& text) {
    SkelData data;
    Diagnostic diag;
    EXPECT_TRUE(skel::parseSkel(text, "t.skel", data, diag)) << diag.str();
    return data;
}

Diagnostic parseFail(const std::string& text) {
    SkelData data;
    Diagnostic diag;
    EXPECT_FALSE(skel::parseSkel(text, "t.skel", data, diag)) << "accepted: " << text;
    EXPECT_EQ(diag.file, "t.skel");
    return diag;
}

// Expects a rejection at `line` whose message contains `words`.
void expectError(const std::string& text, int line, const std::string& words) {
    const Diagnostic d = parseFail(text);
    EXPECT_EQ(d.line, line) << d.str();
    EXPECT_NE(d.message.find(words), std::string::npos) << "message: " << d.str();
}

}  // namespace

TEST(SkelFile, ParsesJointsInFileOrder) {
    const SkelData d = parseOk("0 0.24 0.5 -1\n0 -0.1 0 0\n0.1 0 0 1\n");
    ASSERT_EQ(d.size(), 3u);
    EXPECT_EQ(d.root, 0);
    EXPECT_EQ(d.parents, (std::vector<int>{-1, 0, 1}));
    EXPECT_EQ(d.offsets[0], glm::vec3(0, 0.24f, 0.5f));
    EXPECT_EQ(d.offsets[2], glm::vec3(0.1f, 0, 0));
    EXPECT_EQ(d.lines, (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(d.depths, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(d.maxDepth, 2);
}

TEST(SkelFile, AcceptsTabsCrlfCommentsBlankLinesBomAndNoFinalNewline) {
    const SkelData d =
        parseOk("\xEF\xBB\xBF# a comment line\r\n\r\n  0\t0  0 -1   # root\r\n\t\n1 2 3\t0");
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d.offsets[1], glm::vec3(1, 2, 3));
    EXPECT_EQ(d.lines, (std::vector<int>{3, 5}));
}

TEST(SkelFile, AcceptsAnyCFloatSyntax) {
    const SkelData d = parseOk("+1e-1 .5 1. -1\n-0 1E2 -.25 0\n");
    EXPECT_EQ(d.offsets[0], glm::vec3(0.1f, 0.5f, 1.0f));
    EXPECT_EQ(d.offsets[1], glm::vec3(-0.0f, 100.0f, -0.25f));
    EXPECT_TRUE(std::signbit(d.offsets[1].x));
}

TEST(SkelFile, AcceptsForwardReferencesToParents) {
    // Joint 0's parent is joint 2, which is the root on the last line.
    const SkelData d = parseOk("0 1 0 1\n0 1 0 2\n0 0 0 -1\n");
    EXPECT_EQ(d.root, 2);
    EXPECT_EQ(d.depths, (std::vector<int>{2, 1, 0}));
}

TEST(SkelFile, RejectsEmptyInput) {
    expectError("", 0, "no joint lines");
    expectError("# only a comment\n\n   \n", 0, "no joint lines");
    expectError("\xEF\xBB\xBF", 0, "no joint lines");
}

TEST(SkelFile, RejectsWrongFieldCounts) {
    expectError("0 0 0 -1\n1 2 0\n", 2, "expected 4 fields 'tx ty tz parent', found 3");
    expectError("0 0 0 -1 7\n", 1, "found 5");
    expectError("0 0 0 -1\n1\n", 2, "found 1");
    expectError("0 0 0 -1\n1 2 3 4 5 6 7 8 9 10 11\n", 2, "found 11");
}

TEST(SkelFile, RejectsFieldsThatAreNotWhollyNumbers) {
    expectError("0.2abc 0 0 -1\n", 1, "field 1 (tx) '0.2abc' is not a number");
    expectError("0 0x1 0 -1\n", 1, "field 2 (ty) '0x1' is not a number");
    expectError("0 0 1,2 -1\n", 1, "field 3 (tz) '1,2' is not a number");
    expectError("0 0 0 -1\n0 0 0 zero\n", 2, "field 4 (parent) 'zero' is not a number");
    expectError("++1 0 0 -1\n", 1, "is not a number");
    expectError("- 0 0 -1\n", 1, "is not a number");
    expectError("1e 0 0 -1\n", 1, "is not a number");
}

TEST(SkelFile, RejectsNonFiniteAndOutOfRangeValues) {
    expectError("nan 0 0 -1\n", 1, "'nan' is not a finite number");
    expectError("0 inf 0 -1\n", 1, "'inf' is not a finite number");
    expectError("0 0 -INFINITY -1\n", 1, "is not a finite number");
    expectError("0 0 1e39 -1\n", 1, "'1e39' is outside the range of a float");
    expectError("0 0 -1e39 -1\n", 1, "is outside the range of a float");
    expectError("0 0 0 -1\n1e7 0 0 0\n", 2,
                "field 1 (tx) '1e7' is outside the allowed range of -1e6..1e6");
    parseOk("-1e6 1e6 0 -1\n");
}

TEST(SkelFile, RejectsBadParents) {
    expectError("0 0 0 -1\n0 0 0 1.5\n", 2, "'1.5' is not an integer");
    expectError("0 0 0 -1\n0 0 0 0.0\n", 2, "is not an integer");
    expectError("0 0 0 -1\n0 0 0 -2\n", 2, "parent index -2 is invalid");
    expectError("0 0 0 -1\n0 0 0 2\n", 2, "parent index 2 is out of range: the file has 2 joints");
    expectError("0 0 0 -1\n0 0 0 99999999999\n", 2, "outside the range of an int");
    expectError("0 0 0 -1\n0 0 0 1\n", 2, "joint 1 names itself as its parent");
}

TEST(SkelFile, RejectsZeroOrSeveralRoots) {
    expectError("0 0 0 1\n0 0 0 0\n", 0, "no root joint");
    expectError("0 0 0 -1\n0 0 0 0\n\n0 0 0 -1\n", 4,
                "a second root (parent -1): joint 0 (line 1) is already the root");
}

TEST(SkelFile, RejectsCyclesAndUnreachableJoints) {
    // 1 -> 2 -> 1 is a cycle hanging nowhere; 3 hangs off it.
    expectError("0 0 0 -1\n0 0 0 2\n0 0 0 1\n0 0 0 2\n", 2,
                "joint 1 (line 2) is not connected to the root: its parents form a cycle 1 -> 2 "
                "-> 1");
    const Diagnostic d = parseFail("0 0 0 -1\n0 0 0 3\n0 0 0 1\n0 0 0 2\n");
    EXPECT_NE(d.message.find("1 -> 3 -> 2 -> 1"), std::string::npos) << d.str();
}

TEST(SkelFile, RejectsNulBytesAndBinaryGarbageOnTheirLine) {
    expectError(std::string("0 0 0 -1\n0 0\0 0 0\n", 18), 2, "NUL byte");
    expectError("0 0 0 -1\n\x89PNG\x1a\x0b 0 0 0\n", 2, "'\\x89PNG\\x1A' is not a number");
}

TEST(SkelFile, RejectsAbsurdlyLongLines) {
    const std::string longLine(skel::kMaxLineBytes + 1, ' ');
    expectError("0 0 0 -1\n" + longLine + "\n", 2, "longer than the limit of 4096 bytes");
    // Exactly at the limit is fine.
    std::string ok = "0 0 0 -1";
    ok.resize(skel::kMaxLineBytes, ' ');
    parseOk(ok);
}

TEST(SkelParser, PiecesGiveTheWholeTextsRecordsAndMessages) {
    const std::string longLine(skel::kMaxLineBytes + 1, '1');
    const std::string texts[] = {
        "\xEF\xBB\xBF# a comment line\r\n\r\n  0\t0  0 -1   # root\r\n\t\n1 2 3\t0",
        "0 0.24 0.5 -1\n0 -0.1 0 0\n0.1 0 0 1\n",
        "1 0 0 1\n0 0 0 -1\n",
        "0 0 0 -1\n0 0 x 0\n",
        "0 0 0 -1\n0 0 0 -1\n",
        "0 0 0 -1\n0 0 0 5\n",
        "0 0 0 -1\n0 0 0 2\n0 0 0 1\n",
        std::string("0 0 0 -1\n0 0\0 0 0\n", 18),
        "0 0 0 -1\n" + longLine + "\n0 0 0 0\n",
        "0 0 0 -1\n" + longLine,
        "\xEF\xBB\xBF" + std::string(skel::kMaxLineBytes - 5, ' ') + "0 0 0 -1",
        "",
        "\xEF\xBB",
    };
    for (const std::string& text : texts) {
        SkelData whole;
        Diagnostic wholeDiag;
        const bool ok = skel::parseSkel(text, "t.skel", whole, wholeDiag);
        for (const std::size_t size : {1, 2, 3, 5, 64, 4097}) {
            skel::SkelParser parser("t.skel");
            SkelData pieces;
            Diagnostic diag;
            bool fed = true;
            for (std::size_t at = 0; fed && at < text.size(); at += size) {
                fed = parser.feed(std::string_view(text).substr(at, size), diag);
            }
            EXPECT_EQ(fed && parser.finish(pieces, diag), ok) << size << ": " << text.substr(0, 40);
            EXPECT_EQ(diag.str(), wholeDiag.str()) << size;
            if (ok) {
                EXPECT_EQ(pieces.parents, whole.parents);
                EXPECT_EQ(pieces.offsets, whole.offsets);
                EXPECT_EQ(pieces.lines, whole.lines);
                EXPECT_EQ(pieces.depths, whole.depths);
                EXPECT_EQ(pieces.root, whole.root);
            }
        }
    }
}

TEST(SkelParser, ALineFailsAsSoonAsItIsOverTheLimit) {
    skel::SkelParser parser("t.skel");
    Diagnostic d;
    ASSERT_TRUE(parser.feed("0 0 0 -1\n", d));
    ASSERT_TRUE(parser.feed(std::string(skel::kMaxLineBytes, '1'), d)) << d.str();
    EXPECT_FALSE(parser.feed("1", d));  // Its end not yet seen.
    EXPECT_EQ(d.str(), "t.skel:2: error: line is longer than the limit of 4096 bytes");
}

TEST(SkelFile, LongFieldsAreQuotedShortly) {
    const Diagnostic d = parseFail(std::string(200, 'x') + " 0 0 -1\n");
    EXPECT_LT(d.message.size(), 100u) << d.message;
    EXPECT_NE(d.message.find("...'"), std::string::npos);
}

TEST(SkelFile, RejectsChainsDeeperThanTheLimit) {
    std::string text = "0 0 0 -1\n";
    for (int i = 1; i <= skel::kMaxDepth + 1; ++i) {
        text += "0 0.001 0 " + std::to_string(i - 1) + "\n";
    }
    expectError(text, skel::kMaxDepth + 2, "deeper than the limit of 16384");
}

// Parents before children or in any order: each depth is the number of
// parent links to the root.
TEST(SkelFile, DepthsCountTheLinksToTheRootInAnyFileOrder) {
    std::mt19937 rng(11);
    int inOrder = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const int n = 1 + static_cast<int>(rng() % 60);
        std::vector<int> parents(n, -1);  // Parent before child: joint k's is below k.
        for (int k = 1; k < n; ++k) {
            parents[k] = rng() % 2 ? k - 1 : static_cast<int>(rng() % k);
        }
        std::vector<int> file(n);  // Creation order -> file index.
        std::iota(file.begin(), file.end(), 0);
        if (trial % 2) {
            std::shuffle(file.begin(), file.end(), rng);
        }
        std::vector<int> fileParents(n);
        for (int k = 0; k < n; ++k) {
            fileParents[file[k]] = parents[k] < 0 ? -1 : file[parents[k]];
        }
        std::string text;
        for (int i = 0; i < n; ++i) {
            text += "0 1 0 " + std::to_string(fileParents[i]) + "\n";
        }
        const SkelData d = parseOk(text);
        ASSERT_EQ(d.size(), static_cast<std::size_t>(n));
        int maxDepth = 0;
        bool parentsFirst = true;
        for (int i = 0; i < n; ++i) {
            int links = 0;
            for (int j = fileParents[i]; j >= 0; j = fileParents[j]) {
                ++links;
            }
            EXPECT_EQ(d.depths[i], links) << text;
            maxDepth = std::max(maxDepth, links);
            parentsFirst = parentsFirst && fileParents[i] < i;
        }
        EXPECT_EQ(d.maxDepth, maxDepth) << text;
        inOrder += parentsFirst;
    }
    EXPECT_GT(inOrder, 150) << "too few files with every parent first";
}

TEST(SkelFile, DiagnosticFormat) {
    Diagnostic d{"m.skel", 12, "bad thing"};
    EXPECT_EQ(d.str(), "m.skel:12: error: bad thing");
    d.line = 0;
    EXPECT_EQ(d.str(), "m.skel: error: bad thing");
}

// The rule of Fields.h, as every format has it: a value too small for a
// float reads as a zero of its sign, one too large is an error.
TEST(SkelFile, AValueTooSmallForAFloatReadsAsZero) {
    const SkelData d = parseOk("1e-50 -1e-50 2 -1\n");
    EXPECT_EQ(d.offsets[0], glm::vec3(0, 0, 2));
    EXPECT_TRUE(std::signbit(d.offsets[0].y));
    expectError("1e-50 0 1e39 -1\n", 1, "field 3 (tz) '1e39' is outside the range of a float");
}
