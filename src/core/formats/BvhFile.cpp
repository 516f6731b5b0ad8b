#include "skeleton/formats/BvhFile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

#include "formats/LineFeed.h"
#include "skeleton/formats/Fields.h"

namespace skel {

namespace {

using text::NumberError;

constexpr std::string_view kBom = "\xEF\xBB\xBF";

// Blanks within a line; CR and LF end lines (the line feed's work).
bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}
bool isLineEnd(char c) {
    return c == '\n' || c == '\r';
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

// A count: a whole number, 0 or more ('+' allowed, no '-', not even for 0).
NumberError readCount(std::string_view word, int& out) {
    return !word.empty() && word[0] == '-' ? NumberError::kNotANumber : text::parseInt(word, out);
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

// Walks one line a byte at a time, keeping the column. At the end of the
// text it is an empty line at the text's end position.
class Scanner {
  public:
    Scanner() = default;
    Scanner(std::string_view text, int line, int firstColumn = 1)
        : m_p(text.data()),
          m_end(text.data() + text.size()),
          m_lineStart(m_p),
          m_line(line),
          m_firstColumn(firstColumn) {}

    bool atLineEnd() const { return m_p == m_end; }
    int line() const { return m_line; }
    int column() const { return static_cast<int>(m_p - m_lineStart) + m_firstColumn; }
    const char* pos() const { return m_p; }
    // Moves within the line (to where a peek started).
    void setPos(const char* p) { m_p = p; }
    void skipLine() { m_p = m_end; }
    // The rest of the line, and a step over some of it.
    std::string_view rest() const { return {m_p, static_cast<std::size_t>(m_end - m_p)}; }
    void advance(std::size_t bytes) { m_p += bytes; }

    void skipBlanks() {
        while (m_p < m_end && isBlank(*m_p)) {
            ++m_p;
        }
    }
    // The word at the current position (empty at the line's end).
    Token word() {
        Token t{{}, m_line, column()};
        const char* s = m_p;
        // Any byte above ' ' is a word's; below it, only some are blanks.
        while (m_p < m_end && (static_cast<unsigned char>(*m_p) > ' ' || !isBlank(*m_p))) {
            ++m_p;
        }
        t.text = std::string_view(s, static_cast<std::size_t>(m_p - s));
        return t;
    }
    // The next word on the line; empty at its end.
    Token next() {
        skipBlanks();
        return word();
    }
    // Case-insensitively matches the lower-case `keyword` here and steps over it.
    bool take(std::string_view keyword) {
        if (static_cast<std::size_t>(m_end - m_p) < keyword.size() ||
            !is({m_p, keyword.size()}, keyword)) {
            return false;
        }
        m_p += keyword.size();
        return true;
    }

  private:
    const char* m_p = nullptr;
    const char* m_end = nullptr;
    const char* m_lineStart = nullptr;
    int m_line = 1;
    int m_firstColumn = 1;
};

}  // namespace

namespace bvh {

// The statements of a BVH text, parsed a line at a time as the lines
// arrive. Every statement is a word and the rest of its line (a joint's '{'
// on a later line is a statement of its own, and so is each MOTION header
// line and each row), so nothing of a line is needed once it is parsed.
class LineParser {
  public:
    LineParser(std::string_view fileName, std::size_t textBytes)
        : m_feed(fileName, text::LineRules{0, true, true}), m_textBytes(textBytes) {}

    const std::string& file() const { return m_feed.file(); }

    // The next piece of the text; false on an error (diag filled).
    bool feed(std::string_view piece, Diagnostic& diag);
    // The end of the text: its last line, then the end's own checks.
    bool finish(Diagnostic& diag);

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
    auto onLine() {
        return [this](const text::Line& line, Diagnostic& diag) {
            m_diag = &diag;
            return parseLine(line);
        };
    }
    bool error(int line, int column, std::string message) {
        return fail(m_diag, file(), line, column, std::move(message));
    }
    bool error(const Token& t, std::string message) {
        return error(t.line, t.column, std::move(message));
    }
    void warn(int line, const std::string& message) {
        warnings.push_back(file() + ":" + std::to_string(line) + ": warning: " + message);
    }
    bool endSite(int j) const { return data.endSites[j] != 0; }
    // "joint 'Hips'" or "End Site 'LeftHand_End'", with its line.
    std::string what(int j) const {
        return (endSite(j) ? "End Site " : "joint ") + text::quoteField(data.names[j]) + " (line " +
               std::to_string(data.lines[j]) + ")";
    }

    bool parseLine(const text::Line& line);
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
    void startRows();
    bool row();
    bool afterRows();

    text::LineFeed m_feed;
    std::size_t m_textBytes;  // The whole text's size, 0 if not known.
    Diagnostic* m_diag = nullptr;
    Scanner m_scan;        // On the line being parsed.
    bool m_atEnd = false;  // It is the end of the text.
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

bool LineParser::feed(std::string_view piece, Diagnostic& diag) {
    m_diag = &diag;
    return m_feed.feed(piece, onLine(), diag);
}

bool LineParser::finish(Diagnostic& diag) {
    m_diag = &diag;
    if (!m_feed.finish(onLine(), diag)) {
        return false;
    }
    // At the end, every stage is either complete or an error.
    m_scan = Scanner({}, m_feed.endLine(), m_feed.endColumn());
    m_atEnd = true;
    return statement();
}

// The statements of one line.
bool LineParser::parseLine(const text::Line& line) {
    m_scan = Scanner(line.text, line.number);
    for (;;) {
        m_scan.skipBlanks();
        if (m_scan.atLineEnd() || m_stage == Stage::kDone) {
            return true;
        }
        if (!statement()) {
            return false;
        }
    }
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
        const Token site = m_scan.next();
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
    for (Token w = m_scan.next(); !w.text.empty(); w = m_scan.next()) {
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
        const Token w = m_scan.word();
        const NumberError e = text::parseFloat(w.text, offset[k]);
        if (e != NumberError::kNone) {
            return error(w, "OFFSET value " + quoted(w.text) + " " + text::describe(e));
        }
        if (std::abs(offset[k]) > kMaxCoordinate) {
            return error(w, "OFFSET value " + quoted(w.text) + " is beyond the limit of " +
                                limitText(kMaxCoordinate) + " in absolute value");
        }
    }
    // A fourth number on the line is an error; anything else (a '}') is the
    // next statement.
    m_scan.skipBlanks();
    const char* const peek = m_scan.pos();
    const Token w = m_scan.word();
    float extra = 0.0f;
    if (!w.text.empty() && text::parseFloat(w.text, extra) == NumberError::kNone) {
        return error(w, "OFFSET has more than three numbers: " + quoted(w.text) + " is a fourth");
    }
    m_scan.setPos(peek);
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
    const Token countToken = m_scan.next();
    int count = 0;
    if (readCount(countToken.text, count) != NumberError::kNone || count > kMaxChannels) {
        return error(countToken, "expected the number of channels (0 to 6) after CHANNELS, found " +
                                     quoted(countToken.text));
    }
    ChannelList& list = data.channels[open.joint];
    for (int i = 0; i < count; ++i) {
        const Token name = m_scan.next();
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
        while (channelFromName(m_scan.next().text, c)) {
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
    m_scan.skipBlanks();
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
        ok = !m_scan.atLineEnd() && *m_scan.pos() == ':';
    }
    if (!ok) {
        m_scan.setPos(start);
        const Token w = m_scan.word();
        return error(line, column,
                     std::string("expected '") + shown + "', found " +
                         (m_atEnd ? std::string("the end of the file") : quoted(w.text)));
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
        const Token junk = m_scan.next();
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
    const Token framesToken = m_scan.next();
    int frames = 0;
    const NumberError e = readCount(framesToken.text, frames);
    if (e != NumberError::kNone && e != NumberError::kIntOutOfRange) {
        return error(framesToken,
                     "expected the number of frames (a whole number, 0 or more) after "
                     "'Frames:', found " +
                         quoted(framesToken.text));
    }
    if (e == NumberError::kIntOutOfRange || frames > kMaxFrames) {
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
    if (const Token more = m_scan.next(); !more.text.empty()) {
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
    const Token w = m_scan.word();
    double frameTime = 0.0;
    const NumberError timeError = text::parseFloat(w.text, frameTime);
    if (timeError != NumberError::kNone) {
        return error(w, "Frame Time " + quoted(w.text) + " " + text::describe(timeError));
    }
    if (frameTime < 0.0) {
        return error(w, "Frame Time " + quoted(w.text) +
                            " is negative: it is the seconds from one frame to the next");
    }
    if (frameTime == 0.0) {
        warn(timeToken.line, "Frame Time is 0; using 1/30 s");
        frameTime = 1.0 / 30.0;
    }
    if (const Token more = m_scan.next(); !more.text.empty()) {
        return error(more, "unexpected " + quoted(more.text) + " after the frame time");
    }
    clip.frameTime = frameTime;
    clip.frameCount = m_frames;
    startRows();
    return true;
}

// Before the rows: which channels are positions, and room for the values.
void LineParser::startRows() {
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
}

// The row of values for the next frame.
bool LineParser::row() {
    const int f = m_rows;
    const int channels = clip.channelCount;
    if (m_atEnd) {
        return error(m_framesLine, m_framesColumn,
                     "Frames: says " + std::to_string(m_frames) + ", but the file ends after " +
                         counted(static_cast<std::size_t>(f), "row"));
    }
    // Read in place (rows are most of a file), a word taken only for a message.
    const std::uint8_t* const position = m_position.data();
    const char* p = m_scan.pos();
    const char* const end = p + m_scan.rest().size();
    for (int c = 0; c < channels; ++c) {
        while (p < end && isBlank(*p)) {
            ++p;
        }
        if (p == end) {
            m_scan.setPos(p);
            return error(m_scan.line(), m_scan.column(),
                         "the row for frame " + std::to_string(f) + " has " +
                             counted(static_cast<std::size_t>(c), "value") + "; expected " +
                             std::to_string(channels) + ", one per channel");
        }
        float v = 0.0f;
        std::size_t used = 0;
        NumberError e = text::parseFloatPrefix({p, static_cast<std::size_t>(end - p)}, v, used);
        if (p + used < end && !isBlank(p[used])) {
            e = NumberError::kNotANumber;
        }
        if (e != NumberError::kNone) {
            m_scan.setPos(p);
            const Token w = m_scan.word();
            return error(w, "value " + quoted(w.text) + " in the row for frame " +
                                std::to_string(f) + " " + text::describe(e));
        }
        if (position[c] && std::abs(v) > kMaxCoordinate) {
            m_scan.setPos(p);
            const Token w = m_scan.word();
            return error(w, "position value " + quoted(w.text) + " in the row for frame " +
                                std::to_string(f) + " is beyond the limit of " +
                                limitText(kMaxCoordinate) + " in absolute value");
        }
        p += used;
        clip.values.push_back(v);
    }
    m_scan.setPos(p);
    m_scan.skipBlanks();
    if (!m_scan.atLineEnd()) {
        const Token first = m_scan.word();
        int found = channels + 1;
        while (!m_scan.next().text.empty()) {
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
    if (m_atEnd) {
        if (const int count = m_extraLines; count > 0) {
            warn(m_firstExtraLine,
                 counted(static_cast<std::size_t>(count), "line") + " after the " +
                     counted(static_cast<std::size_t>(m_frames), "row") + " that Frames: says " +
                     (count == 1 ? "is" : "are") + " ignored");
        }
        m_stage = Stage::kDone;
        return true;
    }
    if (m_extraLines++ == 0) {
        m_firstExtraLine = m_scan.line();
    }
    m_scan.skipLine();
    return true;
}

}  // namespace bvh

namespace {

// The first word of `text`, after a byte order mark and any blanks and line
// ends; `more` tells whether a byte follows it.
std::string_view firstWord(std::string_view text, bool& more) {
    if (text.substr(0, kBom.size()) == kBom) {
        text.remove_prefix(kBom.size());
    }
    std::size_t i = 0;
    while (i < text.size() && (isBlank(text[i]) || isLineEnd(text[i]))) {
        ++i;
    }
    std::size_t j = i;
    while (j < text.size() && !isBlank(text[j]) && !isLineEnd(text[j])) {
        ++j;
    }
    more = j < text.size();
    return text.substr(i, j - i);
}

}  // namespace

bool isBvhText(std::string_view text) {
    bool more = false;
    return is(firstWord(text, more), "hierarchy");
}

bool isBvhTextKnown(std::string_view head) {
    if (head.size() < kBom.size() && kBom.substr(0, head.size()) == head) {
        return false;  // Maybe the start of a byte order mark.
    }
    bool more = false;
    const std::string_view word = firstWord(head, more);
    return more || word.size() > std::string_view("hierarchy").size();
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
    return m_lines->feed(piece, diag);
}

bool BvhParser::finish(SkelData& out, Clip& clip, Diagnostic& diag,
                       std::vector<std::string>* warnings) {
    if (!m_lines->finish(diag)) {
        return false;
    }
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

// The joints of `data` as formatBvh writes them: names, channels and End
// Sites where the records have them, defaults where they do not.
struct Joints {
    explicit Joints(const SkelData& d)
        : data(d),
          tree(d.parents),
          named(d.names.size() == d.size()),
          channeled(d.channels.size() == d.size()),
          flagged(d.endSites.size() == d.size()) {}

    std::string name(int j) const { return named ? data.names[j] : "joint" + std::to_string(j); }
    ChannelList channels(int j) const { return channeled ? data.channels[j] : ChannelList{}; }
    // Only a leaf without channels below the root can be an End Site.
    bool endSite(int j, int depth) const {
        return flagged && data.endSites[j] && depth > 0 && channels(j).count == 0 &&
               tree.children(j).empty();
    }

    const SkelData& data;
    const ChildTable tree;
    const bool named, channeled, flagged;
};

// A joint's lines before its children: its keyword and name, '{', OFFSET
// and CHANNELS.
void writeJointHead(const Joints& joints, int j, int depth, std::string& s) {
    const bool end = joints.endSite(j, depth);
    indent(s, depth);
    if (end) {
        s += "End Site";
        const std::string own = joints.name(j);
        const int parent = joints.data.parents[j];
        if (parent < 0 || own != joints.name(parent) + "_End") {
            s += ' ';
            s += own;
        }
    } else {
        s += depth == 0 ? "ROOT " : "JOINT ";
        s += joints.name(j);
    }
    s += '\n';
    indent(s, depth);
    s += "{\n";
    indent(s, depth + 1);
    s += "OFFSET";
    for (int k = 0; k < 3; ++k) {
        s += ' ';
        appendNumber(s, joints.data.offsets[j][k]);
    }
    s += '\n';
    if (!end) {
        const ChannelList list = joints.channels(j);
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

// The HIERARCHY section's joints, depth-first and pre-order from the root;
// returns the joints in the order written.
std::vector<int> writeHierarchy(const Joints& joints, std::string& s) {
    const SkelData& data = joints.data;
    std::vector<int> order;
    order.reserve(data.size());
    // Each stack entry is a joint and its next child to write.
    std::vector<std::pair<int, const int*>> stack;
    if (data.root >= 0 && static_cast<std::size_t>(data.root) < data.size()) {
        stack.emplace_back(data.root, joints.tree.children(data.root).begin());
    }
    bool opened = false;
    while (!stack.empty()) {
        auto& [j, next] = stack.back();
        const int depth = static_cast<int>(stack.size()) - 1;
        if (!opened) {
            opened = true;
            order.push_back(j);
            writeJointHead(joints, j, depth, s);
        }
        if (next != joints.tree.children(j).end()) {
            const int child = *next++;
            stack.emplace_back(child, joints.tree.children(child).begin());
            opened = false;
        } else {
            indent(s, depth);
            s += "}\n";
            stack.pop_back();
        }
    }
    return order;
}

// The MOTION section: each frame's values in the order the joints were
// written, or `Frames: 0` when the clip does not match the joints.
void writeMotion(const Joints& joints, const std::vector<int>& order, const Clip& clip,
                 std::string& s) {
    std::vector<int> firstValue(joints.data.size());  // Where a joint's values start in a row.
    int channelSum = 0;
    for (std::size_t j = 0; j < firstValue.size(); ++j) {
        firstValue[j] = channelSum;
        channelSum += joints.channels(static_cast<int>(j)).count;
    }
    const bool motion = clip.frameCount > 0 && clip.channelCount == channelSum &&
                        clip.values.size() == static_cast<std::size_t>(clip.frameCount) *
                                                  static_cast<std::size_t>(channelSum);
    s += "MOTION\nFrames: ";
    appendNumber(s, motion ? clip.frameCount : 0);
    s += "\nFrame Time: ";
    appendNumber(s, clip.frameTime);
    s += '\n';
    for (int f = 0; motion && f < clip.frameCount; ++f) {
        const float* row = clip.frame(f);
        bool first = true;
        for (const int j : order) {
            const int count = joints.channels(j).count;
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
}

}  // namespace

std::string formatBvh(const SkelData& data, const Clip& clip) {
    const Joints joints(data);
    std::string s;
    s.reserve(data.size() * 96 + clip.values.size() * 12 + 64);
    s += "HIERARCHY\n";
    const std::vector<int> order = writeHierarchy(joints, s);
    writeMotion(joints, order, clip, s);
    return s;
}

}  // namespace skel
