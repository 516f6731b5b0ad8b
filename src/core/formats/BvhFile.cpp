#include "skeleton/formats/BvhFile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

#include "skeleton/formats/TextScan.h"

namespace skel {

namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}
bool isLineEnd(char c) {
    return c == '\n' || c == '\r';
}
bool isDigit(char c) {
    return c >= '0' && c <= '9';
}
char lower(char c) {
    return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}
// `word` equals the lower-case `keyword` in any letter case.
bool is(std::string_view word, std::string_view keyword) {
    if (word.size() != keyword.size()) {
        return false;
    }
    for (std::size_t i = 0; i < word.size(); ++i) {
        if (lower(word[i]) != keyword[i]) {
            return false;
        }
    }
    return true;
}

std::string quoted(std::string_view word) {
    return word.empty() ? std::string("the end of the line") : text::quoteField(word);
}

// A decimal number as C writes it (`+1`, `.5`, `1.`, `2e-007`), or why not.
enum class NumberError { kNone, kNotANumber, kNotFinite, kTooLarge };

// True when the digits of [s, e) (a number from_chars found out of range)
// stand for a magnitude below 1, i.e. it underflowed rather than overflowed.
bool belowOne(const char* s, const char* e) {
    long exponent = 0;  // Of the first significant digit.
    bool seenPoint = false, seenDigit = false;
    const char* p = s;
    if (p < e && (*p == '-' || *p == '+')) {
        ++p;
    }
    for (; p < e && (isDigit(*p) || *p == '.'); ++p) {
        if (*p == '.') {
            seenPoint = true;
        } else if (!seenDigit && *p == '0') {
            exponent -= seenPoint ? 1 : 0;
        } else if (!seenDigit) {
            seenDigit = true;
        } else if (!seenPoint) {
            ++exponent;
        }
    }
    if (p < e && (*p == 'e' || *p == 'E')) {
        ++p;
        const bool negative = p < e && *p == '-';
        if (p < e && (*p == '-' || *p == '+')) {
            ++p;
        }
        long written = 0;
        for (; p < e && isDigit(*p); ++p) {
            written = std::min(written * 10 + (*p - '0'), 100'000L);
        }
        exponent += negative ? -written : written;
    }
    return exponent < 0;
}

// Reads the number at p, which must end at a blank, a line end or `end`.
// On success advances p past it. A magnitude too small for T reads as a
// signed zero, as strtod would give.
template <class T>
NumberError readNumber(const char*& p, const char* end, T& out) {
    const char* s = p;
    if (end - s >= 2 && *s == '+' && (isDigit(s[1]) || s[1] == '.')) {
        ++s;
    }
    T value{};
    const auto [next, ec] = std::from_chars(s, end, value, std::chars_format::general);
    if (ec == std::errc::invalid_argument ||
        (next != end && !isBlank(*next) && !isLineEnd(*next))) {
        return NumberError::kNotANumber;
    }
    if (ec == std::errc::result_out_of_range) {
        if (!belowOne(s, next)) {
            return NumberError::kTooLarge;
        }
        value = *s == '-' ? -T(0) : T(0);
    } else if (!std::isfinite(value)) {
        return NumberError::kNotFinite;
    }
    out = value;
    p = next;
    return NumberError::kNone;
}

// A count: digits only, a '+' allowed in front. kTooLarge when it does not
// fit an int.
NumberError readCount(std::string_view word, int& out) {
    if (word.size() >= 2 && word[0] == '+' && isDigit(word[1])) {
        word.remove_prefix(1);
    }
    if (word.empty() || !isDigit(word[0])) {
        return NumberError::kNotANumber;
    }
    const auto [next, ec] = std::from_chars(word.data(), word.data() + word.size(), out);
    if (next != word.data() + word.size()) {
        return NumberError::kNotANumber;
    }
    return ec == std::errc::result_out_of_range ? NumberError::kTooLarge : NumberError::kNone;
}

const char* describe(NumberError e) {
    switch (e) {
        case NumberError::kNotFinite:
            return "is not a finite number";
        case NumberError::kTooLarge:
            return "is outside the range of a float";
        default:
            return "is not a number";
    }
}

std::string limitText(float limit) {
    char buf[32];
    const auto r =
        std::to_chars(buf, buf + sizeof buf, static_cast<double>(limit), std::chars_format::fixed);
    return std::string(buf, r.ptr);
}

// A word of the text and where it starts (1-based line and byte column).
struct Token {
    std::string_view text;
    int line = 0;
    int column = 0;
};

// Walks the text one byte at a time, keeping the line and column; a line
// ends at LF, CRLF or a lone CR. The text may go on from an earlier one: it
// starts at the start of line `firstLine`.
class Scanner {
  public:
    explicit Scanner(std::string_view text = {}, int firstLine = 1)
        : m_p(text.data()), m_end(text.data() + text.size()), m_lineStart(m_p), m_line(firstLine) {}

    bool atEnd() const { return m_p == m_end; }
    bool atLineEnd() const { return m_p == m_end || isLineEnd(*m_p); }
    int line() const { return m_line; }
    int column() const { return static_cast<int>(m_p - m_lineStart) + 1; }
    const char* pos() const { return m_p; }
    const char* end() const { return m_end; }
    std::size_t remaining() const { return static_cast<std::size_t>(m_end - m_p); }
    // Moves within the current line (to where a peek started, or past a number).
    void setPos(const char* p) { m_p = p; }

    void skipBlanks() {
        while (m_p < m_end && isBlank(*m_p)) {
            ++m_p;
        }
    }
    // At a line end: steps over it.
    void skipLineEnd() {
        if (*m_p++ == '\r' && m_p < m_end && *m_p == '\n') {
            ++m_p;
        }
        ++m_line;
        m_lineStart = m_p;
    }
    // Blanks and line ends.
    void skipSpace() {
        for (;;) {
            skipBlanks();
            if (m_p == m_end || !isLineEnd(*m_p)) {
                return;
            }
            skipLineEnd();
        }
    }
    // To the end of the text, counting its lines.
    void skipAll() {
        while (m_p < m_end) {
            if (isLineEnd(*m_p)) {
                skipLineEnd();
            } else {
                ++m_p;
            }
        }
    }
    // The word at the current position (empty at a line end).
    Token word() {
        Token t{{}, m_line, column()};
        const char* s = m_p;
        while (m_p < m_end && !isBlank(*m_p) && !isLineEnd(*m_p)) {
            ++m_p;
        }
        t.text = std::string_view(s, static_cast<std::size_t>(m_p - s));
        return t;
    }
    // The next word, on any line; empty at the end of the text.
    Token next() {
        skipSpace();
        return word();
    }
    // The next word on the current line; empty at its end.
    Token nextOnLine() {
        skipBlanks();
        return word();
    }
    // Case-insensitively matches the lower-case `keyword` here and steps over it.
    bool take(std::string_view keyword) {
        if (remaining() < keyword.size() || !is({m_p, keyword.size()}, keyword)) {
            return false;
        }
        m_p += keyword.size();
        return true;
    }

  private:
    const char* m_p;
    const char* m_end;
    const char* m_lineStart;
    int m_line;
};

// Where the whole lines of `text` end: after its last line end. A CR at the
// very end may be the first half of a CRLF, so it waits for the next byte.
std::size_t wholeLinesEnd(std::string_view text) {
    if (!text.empty() && text.back() == '\r') {
        text.remove_suffix(1);
    }
    const std::size_t last = text.find_last_of("\r\n");
    return last == std::string_view::npos ? 0 : last + 1;
}

// The length of the first line of `lines` (which holds a line end), with
// its LF, CRLF or CR.
std::size_t firstLineLength(std::string_view lines) {
    std::size_t end = lines.find_first_of("\r\n") + 1;
    if (lines[end - 1] == '\r' && end < lines.size() && lines[end] == '\n') {
        ++end;
    }
    return end;
}

}  // namespace

namespace bvh {

// The statements of a BVH text, parsed from whole lines as they arrive.
// Every statement is a word and the rest of its line (a joint's '{' on a
// later line is a statement of its own, and so is each MOTION header line
// and each row), so a parse of whole lines always ends between statements:
// nothing of those lines is needed again.
class LineParser {
  public:
    LineParser(std::string_view fileName, std::size_t textBytes)
        : m_file(fileName), m_textBytes(textBytes) {}

    const std::string& file() const { return m_file; }

    // Parses `lines`, which follow the lines parsed before: whole lines, but
    // for the text's last when `final`. False on an error (diag filled).
    bool parse(std::string_view lines, bool final, Diagnostic& diag);

    // Fails with the NUL byte that follows `unparsed` (the text after the
    // lines parsed so far).
    bool failNul(std::string_view unparsed, Diagnostic& diag) const;

    SkelData data;
    Clip clip;
    std::vector<std::string> warnings;

  private:
    // What the next statement is.
    enum class Stage {
        kHierarchy,       // The word HIERARCHY.
        kRoot,            // ROOT and its name.
        kBrace,           // The '{' of the joint named on an earlier line.
        kBody,            // OFFSET, CHANNELS, JOINT, End Site or '}' in an open joint.
        kAfterHierarchy,  // MOTION, or the end of the text.
        kFrames,          // Frames: N
        kFrameTime,       // Frame Time: T
        kRows,            // A row of values.
        kAfterRows,       // A line more than Frames: says, or the end of the text.
        kDone,
    };
    enum class Kind { kRoot, kJoint, kEndSite };
    struct Open {
        int joint;
        bool hasOffset = false;
        bool hasChannels = false;
    };
    // A joint whose line has been read, waiting for its '{'.
    struct Named {
        Kind kind = Kind::kRoot;
        int line = 0;  // Of its keyword.
        int column = 0;
        std::string name;
    };

    static const char* keywordText(Kind kind) {
        return kind == Kind::kRoot ? "ROOT" : kind == Kind::kJoint ? "JOINT" : "End Site";
    }
    // The text without a byte order mark, if it is the start of the file.
    std::string_view withoutBom(std::string_view text) const {
        return !m_begun && text.substr(0, kBom.size()) == kBom ? text.substr(kBom.size()) : text;
    }
    bool error(int line, int column, std::string message) {
        return fail(m_diag, m_file, line, column, std::move(message));
    }
    bool error(const Token& t, std::string message) {
        return error(t.line, t.column, std::move(message));
    }
    void warn(int line, const std::string& message) {
        warnings.push_back(m_file + ":" + std::to_string(line) + ": warning: " + message);
    }
    bool endSite(int j) const { return data.endSites[j] != 0; }
    // "joint 'Hips'" or "End Site 'LeftHand_End'", with its line.
    std::string what(int j) const {
        return (endSite(j) ? "End Site " : "joint ") + text::quoteField(data.names[j]) + " (line " +
               std::to_string(data.lines[j]) + ")";
    }

    bool statement();
    bool hierarchy();
    bool rootJoint();
    bool openJoint(const Token& keyword, Kind kind);
    bool brace();
    bool addJoint();
    bool body();
    bool offset(const Token& keyword);
    bool channels(const Token& keyword);
    bool afterHierarchy();
    bool label(std::string_view first, std::string_view second, const char* shown);
    bool frames();
    bool frameTime();
    bool row();
    bool afterRows();

    std::string m_file;
    std::size_t m_textBytes;  // The whole text's size, 0 if not known.
    Diagnostic* m_diag = nullptr;
    Scanner m_scan;
    int m_line = 1;        // The first line of the next lines parsed.
    bool m_begun = false;  // Text has been parsed: a byte order mark is behind.
    Stage m_stage = Stage::kHierarchy;
    std::vector<Open> m_open;
    Named m_named;
    // The motion: what Frames: says and where, the rows read so far, which
    // channels are positions, and the lines after the last row.
    int m_frames = 0;
    int m_framesLine = 0;
    int m_framesColumn = 0;
    int m_rows = 0;
    std::vector<std::uint8_t> m_position;
    int m_extraLines = 0;
    int m_firstExtraLine = 0;
};

bool LineParser::parse(std::string_view lines, bool final, Diagnostic& diag) {
    m_diag = &diag;
    m_scan = Scanner(withoutBom(lines), m_line);
    m_begun = m_begun || !lines.empty();
    for (;;) {
        m_scan.skipSpace();
        if (m_stage == Stage::kDone || (m_scan.atEnd() && !final)) {
            break;
        }
        if (!statement()) {
            return false;
        }
    }
    m_line = m_scan.line();
    return true;
}

bool LineParser::failNul(std::string_view unparsed, Diagnostic& diag) const {
    Scanner scan(withoutBom(unparsed), m_line);
    scan.skipAll();
    return fail(&diag, m_file, scan.line(), scan.column(), "NUL byte: this is not a text file");
}

bool LineParser::statement() {
    switch (m_stage) {
        case Stage::kHierarchy:
            return hierarchy();
        case Stage::kRoot:
            return rootJoint();
        case Stage::kBrace:
            return brace();
        case Stage::kBody:
            return body();
        case Stage::kAfterHierarchy:
            return afterHierarchy();
        case Stage::kFrames:
            return frames();
        case Stage::kFrameTime:
            return frameTime();
        case Stage::kRows:
            return row();
        case Stage::kAfterRows:
            return afterRows();
        case Stage::kDone:
            break;
    }
    return true;
}

bool LineParser::hierarchy() {
    const Token first = m_scan.next();
    if (first.text.empty()) {
        return error(first, "the file is empty: a BVH file starts with HIERARCHY");
    }
    if (is(first.text, "motion")) {
        return error(first, "MOTION before HIERARCHY: a BVH file starts with its HIERARCHY");
    }
    if (!is(first.text, "hierarchy")) {
        return error(first,
                     "expected HIERARCHY at the start of a BVH file, found " + quoted(first.text));
    }
    m_stage = Stage::kRoot;
    return true;
}

bool LineParser::rootJoint() {
    const Token root = m_scan.next();
    if (!is(root.text, "root")) {
        return error(
            root, "expected ROOT after HIERARCHY, found " +
                      (root.text.empty() ? std::string("the end of the file") : quoted(root.text)));
    }
    return openJoint(root, Kind::kRoot);
}

// A statement inside the open joints' braces.
bool LineParser::body() {
    const Token t = m_scan.next();
    const int j = m_open.back().joint;
    if (t.text.empty()) {
        return error(t, "missing '}': " + what(j) + " is not closed at the end of the file");
    }
    if (t.text == "}") {
        if (!m_open.back().hasOffset) {
            return error(t, what(j) + " has no OFFSET");
        }
        m_open.pop_back();
        if (m_open.empty()) {
            m_stage = Stage::kAfterHierarchy;
        }
        return true;
    }
    if (t.text == "{") {
        return error(t, "extra '{' in " + what(j) + ": its block is already open");
    }
    if (is(t.text, "offset")) {
        return offset(t);
    }
    if (is(t.text, "channels")) {
        return channels(t);
    }
    if (is(t.text, "joint") || is(t.text, "end")) {
        if (endSite(j)) {
            return error(t, "an End Site has no children, but " + what(j) + " has " +
                                (is(t.text, "end") ? "an End Site" : "a JOINT"));
        }
        return openJoint(t, is(t.text, "end") ? Kind::kEndSite : Kind::kJoint);
    }
    if (is(t.text, "root")) {
        return error(t, "a second ROOT inside " + what(j) +
                            ": a BVH file holds one skeleton, with one ROOT");
    }
    if (is(t.text, "motion")) {
        return error(t, "missing '}': " + what(j) + " is not closed before MOTION");
    }
    return error(t, "unexpected " + quoted(t.text) + " in " + what(j) +
                        ": expected OFFSET, CHANNELS, JOINT, End Site or '}'");
}

// The line of a ROOT, JOINT or End Site: its name, and its '{' if it is there.
bool LineParser::openJoint(const Token& keyword, Kind kind) {
    const char* const keywordText = LineParser::keywordText(kind);
    if (kind == Kind::kEndSite) {
        const Token site = m_scan.nextOnLine();
        if (!is(site.text, "site")) {
            return error(site, "expected 'Site' after 'End', found " + quoted(site.text));
        }
    }
    // The name is the rest of the line, single-spaced, but for a final '{'.
    std::string name;
    bool braceOnLine = false;
    m_scan.skipBlanks();
    const int nameColumn = m_scan.column();
    int braceColumn = 0;
    for (Token w = m_scan.nextOnLine(); !w.text.empty(); w = m_scan.nextOnLine()) {
        if (braceOnLine) {
            name += name.empty() ? "{" : " {";
            braceOnLine = false;
        }
        if (w.text == "{") {
            braceOnLine = true;
            braceColumn = w.column;
            continue;
        }
        if (!name.empty()) {
            name += ' ';
        }
        name.append(w.text);
    }
    // "JOINT A { {": a name cannot end in the word '{', or it would not read
    // back as written.
    if (braceOnLine &&
        (name == "{" || (name.size() >= 2 && name.compare(name.size() - 2, 2, " {") == 0))) {
        return error(keyword.line, braceColumn,
                     std::string("extra '{' after ") + keywordText + ": its block is already open");
    }
    if (name.empty()) {
        if (kind != Kind::kEndSite) {
            return error(keyword.line, nameColumn,
                         std::string("expected a name after ") + keywordText);
        }
        name = data.names[m_open.back().joint] + "_End";
    }
    m_named = {kind, keyword.line, keyword.column, std::move(name)};
    if (braceOnLine) {
        return addJoint();
    }
    m_stage = Stage::kBrace;
    return true;
}

// The '{' of a joint, on a line after its name.
bool LineParser::brace() {
    const Token brace = m_scan.next();
    if (brace.text != "{") {
        return error(brace, std::string("expected '{' after ") + keywordText(m_named.kind) + " " +
                                text::quoteField(m_named.name) + ", found " +
                                (brace.text.empty() ? std::string("the end of the file")
                                                    : quoted(brace.text)));
    }
    return addJoint();
}

// The joint named in m_named, its block open.
bool LineParser::addJoint() {
    if (data.size() == kMaxJoints) {
        return error(
            m_named.line, m_named.column,
            "too many joints: the limit is " + std::to_string(kMaxJoints) + " (End Sites count)");
    }
    const int depth = static_cast<int>(m_open.size());
    if (depth > kMaxDepth) {
        return error(m_named.line, m_named.column,
                     std::string(keywordText(m_named.kind)) + " " + text::quoteField(m_named.name) +
                         " is nested deeper than the limit of " + std::to_string(kMaxDepth) +
                         " levels");
    }
    const int index = static_cast<int>(data.size());
    data.offsets.emplace_back(0.0f);
    data.parents.push_back(m_open.empty() ? -1 : m_open.back().joint);
    data.lines.push_back(m_named.line);
    data.depths.push_back(depth);
    data.maxDepth = std::max(data.maxDepth, depth);
    data.names.push_back(std::move(m_named.name));
    data.channels.emplace_back();
    data.endSites.push_back(m_named.kind == Kind::kEndSite ? 1 : 0);
    m_open.push_back({index});
    m_stage = Stage::kBody;
    return true;
}

bool LineParser::offset(const Token& keyword) {
    Open& open = m_open.back();
    if (open.hasOffset) {
        return error(keyword, "a second OFFSET in " + what(open.joint));
    }
    open.hasOffset = true;
    glm::vec3& offset = data.offsets[open.joint];
    for (int k = 0; k < 3; ++k) {
        m_scan.skipBlanks();
        if (m_scan.atLineEnd()) {
            return error(m_scan.line(), m_scan.column(),
                         "OFFSET needs three numbers on its line, found " + std::to_string(k));
        }
        const char* p = m_scan.pos();
        const NumberError e = readNumber(p, m_scan.end(), offset[k]);
        if (e != NumberError::kNone) {
            const Token w = m_scan.word();
            return error(w, "OFFSET value " + quoted(w.text) + " " + describe(e));
        }
        if (std::abs(offset[k]) > kMaxCoordinate) {
            const Token w = m_scan.word();
            return error(w, "OFFSET value " + quoted(w.text) + " is beyond the limit of " +
                                limitText(kMaxCoordinate) + " in absolute value");
        }
        m_scan.setPos(p);
    }
    // A fourth number on the line is an error; anything else (a '}') is the
    // next statement.
    m_scan.skipBlanks();
    const char* p = m_scan.pos();
    float extra = 0.0f;
    if (!m_scan.atLineEnd() && readNumber(p, m_scan.end(), extra) == NumberError::kNone) {
        const Token w = m_scan.word();
        return error(w, "OFFSET has more than three numbers: " + quoted(w.text) + " is a fourth");
    }
    return true;
}

bool LineParser::channels(const Token& keyword) {
    Open& open = m_open.back();
    if (endSite(open.joint)) {
        return error(keyword,
                     "an End Site has no channels, but " + what(open.joint) + " has CHANNELS");
    }
    if (open.hasChannels) {
        return error(keyword, "a second CHANNELS in " + what(open.joint));
    }
    open.hasChannels = true;
    const Token countToken = m_scan.nextOnLine();
    int count = 0;
    if (readCount(countToken.text, count) != NumberError::kNone || count > kMaxChannels) {
        return error(countToken, "expected the number of channels (0 to 6) after CHANNELS, found " +
                                     quoted(countToken.text));
    }
    ChannelList& list = data.channels[open.joint];
    for (int i = 0; i < count; ++i) {
        const Token name = m_scan.nextOnLine();
        if (name.text.empty()) {
            return error(name, "CHANNELS says " + std::to_string(count) + " but lists " +
                                   std::to_string(i) + " channel name" + (i == 1 ? "" : "s"));
        }
        Channel c{};
        if (!channelFromName(name.text, c)) {
            return error(name, "unknown channel " + quoted(name.text) +
                                   ": expected Xposition, Yposition, Zposition, Xrotation, "
                                   "Yrotation or Zrotation");
        }
        if (list.has(c)) {
            return error(name, std::string("channel ") + channelName(c) + " is listed twice in " +
                                   what(open.joint));
        }
        list.list[list.count++] = c;
    }
    // More channel names on the line disagree with the count; anything else
    // (a '}') is the next statement.
    m_scan.skipBlanks();
    const char* const peek = m_scan.pos();
    Channel c{};
    Token extra = m_scan.word();
    if (!extra.text.empty() && channelFromName(extra.text, c)) {
        int listed = count + 1;
        while (channelFromName(m_scan.nextOnLine().text, c)) {
            ++listed;
        }
        return error(extra, "CHANNELS says " + std::to_string(count) + " but lists " +
                                std::to_string(listed) + " channel names");
    }
    m_scan.setPos(peek);
    clip.channelCount += count;
    return true;
}

// "Frames:" or "Frame Time:", with any blanks before the colon (and between
// the two words), in any case; `second` may be empty.
bool LineParser::label(std::string_view first, std::string_view second, const char* shown) {
    m_scan.skipSpace();
    const char* const start = m_scan.pos();
    const int line = m_scan.line();
    const int column = m_scan.column();
    bool ok = m_scan.take(first);
    if (ok && !second.empty()) {
        m_scan.skipBlanks();
        ok = m_scan.take(second);
    }
    if (ok) {
        m_scan.skipBlanks();
        ok = !m_scan.atEnd() && *m_scan.pos() == ':';
    }
    if (!ok) {
        m_scan.setPos(start);
        const Token w = m_scan.word();
        return error(line, column,
                     std::string("expected '") + shown + "', found " +
                         (m_scan.atEnd() && w.text.empty() ? std::string("the end of the file")
                                                           : quoted(w.text)));
    }
    m_scan.setPos(m_scan.pos() + 1);
    return true;
}

bool LineParser::afterHierarchy() {
    const Token t = m_scan.next();
    if (t.text.empty()) {
        m_stage = Stage::kDone;  // A skeleton at rest.
        return true;
    }
    if (is(t.text, "motion")) {
        // The MOTION line holds nothing else.
        const Token junk = m_scan.nextOnLine();
        if (!junk.text.empty()) {
            return error(junk, "unexpected " + quoted(junk.text) + " after MOTION");
        }
        m_stage = Stage::kFrames;
        return true;
    }
    if (is(t.text, "root")) {
        return error(t, "a second ROOT: a BVH file holds one skeleton, and ROOT " +
                            text::quoteField(data.names[0]) + " (line " +
                            std::to_string(data.lines[0]) + ") is it");
    }
    if (t.text == "}") {
        return error(t, "extra '}': every joint is already closed");
    }
    return error(t, "unexpected " + quoted(t.text) +
                        " after the hierarchy: expected MOTION or the end of the file");
}

bool LineParser::frames() {
    if (!label("frames", "", "Frames:")) {
        return false;
    }
    const Token framesToken = m_scan.nextOnLine();
    int frames = 0;
    const NumberError e = readCount(framesToken.text, frames);
    if (e == NumberError::kNotANumber) {
        return error(framesToken,
                     "expected the number of frames (a whole number, 0 or more) after "
                     "'Frames:', found " +
                         quoted(framesToken.text));
    }
    if (e == NumberError::kTooLarge || frames > kMaxFrames) {
        return error(framesToken, "Frames: " + std::string(framesToken.text) +
                                      " is more than the limit of " + std::to_string(kMaxFrames) +
                                      " frames");
    }
    const std::size_t values =
        static_cast<std::size_t>(frames) * static_cast<std::size_t>(clip.channelCount);
    if (values > kMaxClipValues) {
        return error(framesToken, std::to_string(frames) + " frames of " +
                                      std::to_string(clip.channelCount) + " channels are " +
                                      std::to_string(values) + " values, more than the limit of " +
                                      std::to_string(kMaxClipValues));
    }
    if (const Token more = m_scan.nextOnLine(); !more.text.empty()) {
        return error(more, "unexpected " + quoted(more.text) + " after the frame count");
    }
    m_frames = frames;
    m_framesLine = framesToken.line;
    m_framesColumn = framesToken.column;
    m_stage = Stage::kFrameTime;
    return true;
}

bool LineParser::frameTime() {
    if (!label("frame", "time", "Frame Time:")) {
        return false;
    }
    m_scan.skipBlanks();
    const Token timeToken{{}, m_scan.line(), m_scan.column()};
    if (m_scan.atLineEnd()) {
        return error(timeToken, "expected the seconds per frame after 'Frame Time:'");
    }
    const char* p = m_scan.pos();
    double frameTime = 0.0;
    const NumberError timeError = readNumber(p, m_scan.end(), frameTime);
    if (timeError != NumberError::kNone) {
        const Token w = m_scan.word();
        return error(w, "Frame Time " + quoted(w.text) + " " + describe(timeError));
    }
    if (frameTime < 0.0) {
        const Token w = m_scan.word();
        return error(w, "Frame Time " + quoted(w.text) +
                            " is negative: it is the seconds from one frame to the next");
    }
    m_scan.setPos(p);
    if (frameTime == 0.0) {
        warn(timeToken.line, "Frame Time is 0; using 1/30 s");
        frameTime = 1.0 / 30.0;
    }
    if (const Token more = m_scan.nextOnLine(); !more.text.empty()) {
        return error(more, "unexpected " + quoted(more.text) + " after the frame time");
    }
    clip.frameTime = frameTime;
    clip.frameCount = m_frames;

    // Position channels are held to the offsets' limit, so world positions
    // stay finite; rotations take any finite angle.
    const int channels = clip.channelCount;
    m_position.reserve(static_cast<std::size_t>(channels));
    for (const ChannelList& list : data.channels) {
        for (const Channel c : list) {
            m_position.push_back(isRotation(c) ? 0 : 1);
        }
    }
    // The values are reserved once, at what Frames: says (within
    // kMaxClipValues), so that they never grow by copying; when the text's
    // size is known, at no more than it can hold (a value takes at least two
    // bytes, a digit and a blank).
    std::size_t values = static_cast<std::size_t>(m_frames) * static_cast<std::size_t>(channels);
    if (m_textBytes > 0) {
        values = std::min(values, m_textBytes / 2 + 1);
    }
    clip.values.reserve(values);
    m_stage = channels > 0 && m_frames > 0 ? Stage::kRows : Stage::kAfterRows;
    return true;
}

// The row of values for the next frame.
bool LineParser::row() {
    const int f = m_rows;
    const int channels = clip.channelCount;
    if (m_scan.atEnd()) {
        return error(m_framesLine, m_framesColumn,
                     "Frames: says " + std::to_string(m_frames) + ", but the file ends after " +
                         std::to_string(f) + " row" + (f == 1 ? "" : "s"));
    }
    const std::uint8_t* const position = m_position.data();
    const char* p = m_scan.pos();
    const char* const end = m_scan.end();
    for (int c = 0; c < channels; ++c) {
        while (p < end && isBlank(*p)) {
            ++p;
        }
        if (p == end || isLineEnd(*p)) {
            m_scan.setPos(p);
            return error(m_scan.line(), m_scan.column(),
                         "the row for frame " + std::to_string(f) + " has " + std::to_string(c) +
                             " value" + (c == 1 ? "" : "s") + "; expected " +
                             std::to_string(channels) + ", one per channel");
        }
        float v = 0.0f;
        const char* const start = p;
        const NumberError e = readNumber(p, end, v);
        if (e != NumberError::kNone) {
            m_scan.setPos(start);
            const Token w = m_scan.word();
            return error(w, "value " + quoted(w.text) + " in the row for frame " +
                                std::to_string(f) + " " + describe(e));
        }
        if (position[c] && std::abs(v) > kMaxCoordinate) {
            m_scan.setPos(start);
            const Token w = m_scan.word();
            return error(w, "position value " + quoted(w.text) + " in the row for frame " +
                                std::to_string(f) + " is beyond the limit of " +
                                limitText(kMaxCoordinate) + " in absolute value");
        }
        clip.values.push_back(v);
    }
    m_scan.setPos(p);
    m_scan.skipBlanks();
    if (!m_scan.atLineEnd()) {
        const Token first = m_scan.word();
        int found = channels + 1;
        while (!m_scan.nextOnLine().text.empty()) {
            ++found;
        }
        return error(first, "the row for frame " + std::to_string(f) + " has " +
                                std::to_string(found) + " values; expected " +
                                std::to_string(channels) + ", one per channel");
    }
    if (++m_rows == m_frames) {
        m_stage = Stage::kAfterRows;
    }
    return true;
}

// Lines after the last row are ignored, with a warning at the end.
bool LineParser::afterRows() {
    if (m_scan.atEnd()) {
        if (const int count = m_extraLines; count > 0) {
            warn(m_firstExtraLine, std::to_string(count) + " line" + (count == 1 ? "" : "s") +
                                       " after the " + std::to_string(m_frames) + " row" +
                                       (m_frames == 1 ? "" : "s") + " that Frames: says " +
                                       (count == 1 ? "is" : "are") + " ignored");
        }
        m_stage = Stage::kDone;
        return true;
    }
    if (m_extraLines++ == 0) {
        m_firstExtraLine = m_scan.line();
    }
    while (!m_scan.atLineEnd()) {
        m_scan.setPos(m_scan.pos() + 1);
    }
    return true;
}

}  // namespace bvh

bool isBvhText(std::string_view text) {
    if (text.substr(0, kBom.size()) == kBom) {
        text.remove_prefix(kBom.size());
    }
    Scanner scan(text);
    return is(scan.next().text, "hierarchy");
}

bool isBvhTextKnown(std::string_view head) {
    if (head.size() < kBom.size() && kBom.substr(0, head.size()) == head) {
        return false;  // Maybe the start of a byte order mark.
    }
    if (head.substr(0, kBom.size()) == kBom) {
        head.remove_prefix(kBom.size());
    }
    Scanner scan(head);
    const std::string_view word = scan.next().text;
    return !scan.atEnd() || word.size() > std::string_view("hierarchy").size();
}

bool parseBvh(std::string_view text, std::string_view fileName, SkelData& out, Clip& clip,
              Diagnostic& diag, std::vector<std::string>* warnings) {
    BvhParser parser(fileName, text.size());
    return parser.feed(text, diag) && parser.finish(out, clip, diag, warnings);
}

BvhParser::BvhParser(std::string_view fileName, std::size_t textBytes)
    : m_lines(std::make_unique<bvh::LineParser>(fileName, textBytes)) {}

BvhParser::~BvhParser() = default;

bool BvhParser::feed(std::string_view piece, Diagnostic& diag) {
    m_bytes += piece.size();
    if (m_bytes > kMaxFileBytes) {
        return fail(
            &diag, m_lines->file(), 0,
            "the file is larger than the limit of " + std::to_string(kMaxFileBytes >> 20) + " MiB");
    }
    // Text has no NUL byte: the text before one is parsed, then it is the error.
    const std::size_t nul = piece.find('\0');
    if (!parseLines(piece.substr(0, nul), diag)) {
        return false;
    }
    if (nul != std::string_view::npos) {
        return m_lines->failNul(m_kept, diag);
    }
    return true;
}

// Parses the whole lines `text` completes and keeps the rest for later.
bool BvhParser::parseLines(std::string_view text, Diagnostic& diag) {
    if (!text.empty() && !m_kept.empty() && m_kept.back() == '\r' && text[0] != '\n') {
        // The kept line ended in a lone CR.
        if (!m_lines->parse(m_kept, false, diag)) {
            return false;
        }
        m_kept.clear();
    }
    const std::size_t end = wholeLinesEnd(text);
    if (end == 0) {
        m_kept.append(text);
        return true;
    }
    std::string_view lines = text.substr(0, end);
    if (!m_kept.empty()) {
        // The line begun in an earlier piece ends in this one.
        const std::size_t first = firstLineLength(lines);
        m_kept.append(lines.substr(0, first));
        if (!m_lines->parse(m_kept, false, diag)) {
            return false;
        }
        lines.remove_prefix(first);
    }
    if (!lines.empty() && !m_lines->parse(lines, false, diag)) {
        return false;
    }
    m_kept.assign(text.substr(end));
    return true;
}

bool BvhParser::finish(SkelData& out, Clip& clip, Diagnostic& diag,
                       std::vector<std::string>* warnings) {
    if (!m_lines->parse(m_kept, true, diag)) {
        return false;
    }
    m_kept.clear();
    bvh::LineParser& parsed = *m_lines;
    parsed.data.root = 0;
    out = std::move(parsed.data);
    clip = std::move(parsed.clip);
    if (warnings) {
        warnings->insert(warnings->end(), parsed.warnings.begin(), parsed.warnings.end());
    }
    return true;
}

// ---------------------------------------------------------------------------
// Writing

namespace {

// Deeper joints are written at this indentation, so that the text of a deep
// chain stays linear in its length; readers ignore indentation.
constexpr int kMaxIndent = 64;

template <class T>
void appendNumber(std::string& s, T v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    s.append(buf, r.ptr);
}

void indent(std::string& s, int depth) {
    s.append(static_cast<std::size_t>(std::min(depth, kMaxIndent)), '\t');
}

}  // namespace

std::string formatBvh(const SkelData& data, const Clip& clip) {
    const int n = static_cast<int>(data.size());
    const bool named = data.names.size() == data.size();
    const bool channeled = data.channels.size() == data.size();
    const bool flagged = data.endSites.size() == data.size();
    const auto name = [&](int j) { return named ? data.names[j] : "joint" + std::to_string(j); };
    const auto channelsOf = [&](int j) { return channeled ? data.channels[j] : ChannelList{}; };

    // Children in index order (compressed rows), and where each joint's
    // values start within a frame.
    std::vector<int> childStart(static_cast<std::size_t>(n) + 1, 0), children(data.size());
    std::vector<int> firstValue(data.size());
    int channelSum = 0;
    for (int j = 0; j < n; ++j) {
        if (data.parents[j] >= 0) {
            ++childStart[data.parents[j] + 1];
        }
        firstValue[j] = channelSum;
        channelSum += channelsOf(j).count;
    }
    for (int j = 0; j < n; ++j) {
        childStart[j + 1] += childStart[j];
    }
    {
        std::vector<int> fill(childStart.begin(), childStart.end() - 1);
        for (int j = 0; j < n; ++j) {
            if (data.parents[j] >= 0) {
                children[fill[data.parents[j]]++] = j;
            }
        }
    }

    const bool motion = clip.frameCount > 0 && clip.channelCount == channelSum &&
                        clip.values.size() == static_cast<std::size_t>(clip.frameCount) *
                                                  static_cast<std::size_t>(channelSum);
    std::string s;
    s.reserve(data.size() * 96 + (motion ? clip.values.size() * 12 : 0) + 64);
    s += "HIERARCHY\n";

    // Depth-first, pre-order: each stack entry is a joint and its next child.
    std::vector<int> order;
    order.reserve(data.size());
    std::vector<std::pair<int, int>> stack;
    if (data.root >= 0 && data.root < n) {
        stack.emplace_back(data.root, childStart[data.root]);
    }
    bool opened = false;
    while (!stack.empty()) {
        auto& [j, next] = stack.back();
        const int depth = static_cast<int>(stack.size()) - 1;
        if (!opened) {
            opened = true;
            order.push_back(j);
            // Only a leaf without channels below the root can be an End Site.
            const bool end = flagged && data.endSites[j] && depth > 0 && channelsOf(j).count == 0 &&
                             childStart[j] == childStart[j + 1];
            indent(s, depth);
            if (end) {
                s += "End Site";
                const std::string own = name(j);
                const int parent = data.parents[j];
                if (parent < 0 || own != name(parent) + "_End") {
                    s += ' ';
                    s += own;
                }
            } else {
                s += depth == 0 ? "ROOT " : "JOINT ";
                s += name(j);
            }
            s += '\n';
            indent(s, depth);
            s += "{\n";
            indent(s, depth + 1);
            s += "OFFSET";
            for (int k = 0; k < 3; ++k) {
                s += ' ';
                appendNumber(s, data.offsets[j][k]);
            }
            s += '\n';
            if (!end) {
                const ChannelList list = channelsOf(j);
                indent(s, depth + 1);
                s += "CHANNELS ";
                appendNumber(s, static_cast<int>(list.count));
                for (const Channel c : list) {
                    s += ' ';
                    s += channelName(c);
                }
                s += '\n';
            }
        }
        if (next < childStart[j + 1]) {
            const int child = children[next++];
            stack.emplace_back(child, childStart[child]);
            opened = false;
        } else {
            indent(s, depth);
            s += "}\n";
            stack.pop_back();
        }
    }

    s += "MOTION\nFrames: ";
    appendNumber(s, motion ? clip.frameCount : 0);
    s += "\nFrame Time: ";
    appendNumber(s, clip.frameTime);
    s += '\n';
    for (int f = 0; motion && f < clip.frameCount; ++f) {
        const float* row = clip.frame(f);
        bool first = true;
        for (const int j : order) {
            const int count = channelsOf(j).count;
            for (int c = 0; c < count; ++c) {
                if (!first) {
                    s += ' ';
                }
                first = false;
                appendNumber(s, row[firstValue[j] + c]);
            }
        }
        s += '\n';
    }
    return s;
}

}  // namespace skel
