#include "skeleton/formats/SkelFile.h"

#include <algorithm>
#include <cmath>

#include "formats/LineFeed.h"
#include "skeleton/formats/Fields.h"

namespace skel {

namespace {

using text::NumberError;

std::string jointAt(int index, int line) {
    return "joint " + std::to_string(index) + " (line " + std::to_string(line) + ")";
}

// The parent chain from `start` until it repeats, e.g. "4 -> 7 -> 4".
std::string describeCycle(const std::vector<int>& parents, int start) {
    constexpr int kShown = 8;
    std::string s = std::to_string(start);
    int j = parents[start];
    for (int n = 0; n < kShown && j != start; ++n, j = parents[j]) {
        s += " -> " + std::to_string(j);
    }
    return s + (j == start ? " -> " + std::to_string(start) : " -> ...");
}

// Pass 2, the lines together: a joint, a root, every parent a joint.
bool checkParents(const SkelData& out, const std::string& file, Diagnostic& diag) {
    const int n = static_cast<int>(out.parents.size());
    if (n == 0) {
        return fail(&diag, file, 0, "no joint lines: expected lines of 'tx ty tz parent'");
    }
    if (out.root < 0) {
        return fail(&diag, file, 0, "no root joint: exactly one joint must have parent -1");
    }
    for (int i = 0; i < n; ++i) {
        if (out.parents[i] >= n) {
            return fail(&diag, file, out.lines[i],
                        "parent index " + std::to_string(out.parents[i]) +
                            " is out of range: the file has " +
                            counted(static_cast<std::size_t>(n), "joint") + " (0.." +
                            std::to_string(n - 1) + ")");
        }
    }
    return true;
}

// A breadth-first walk from the root: it finds depths, and any joint it does
// not reach hangs off a cycle.
bool findDepths(SkelData& out, const std::string& file, Diagnostic& diag) {
    const int n = static_cast<int>(out.parents.size());
    const ChildTable tree(out.parents);
    out.depths.assign(n, -1);
    out.maxDepth = 0;
    std::vector<int> queue;
    queue.push_back(out.root);
    out.depths[out.root] = 0;
    for (std::size_t q = 0; q < queue.size(); ++q) {
        const int j = queue[q];
        const int depth = out.depths[j] + 1;
        for (const int child : tree.children(j)) {
            if (depth > kMaxDepth) {
                return fail(&diag, file, out.lines[child],
                            jointAt(child, out.lines[child]) + " is at depth " +
                                std::to_string(depth) + ", deeper than the limit of " +
                                std::to_string(kMaxDepth));
            }
            out.depths[child] = depth;
            out.maxDepth = std::max(out.maxDepth, depth);
            queue.push_back(child);
        }
    }
    for (int i = 0; static_cast<int>(queue.size()) != n && i < n; ++i) {
        if (out.depths[i] < 0) {
            return fail(&diag, file, out.lines[i],
                        jointAt(i, out.lines[i]) +
                            " is not connected to the root: its parents form a cycle " +
                            describeCycle(out.parents, i));
        }
    }
    return true;
}

}  // namespace

// The text's lines as they arrive, and the records of those read so far.
struct SkelParser::Lines {
    explicit Lines(std::string_view fileName)
        : file(fileName), feed(fileName, text::LineRules{kMaxLineBytes, false, false}) {}

    bool add(const text::Line& line, Diagnostic& diag);
    bool joint(const text::LineFields& fields, int line, Diagnostic& diag);
    auto onLine() {
        return [this](const text::Line& line, Diagnostic& d) { return add(line, d); };
    }

    std::string file;
    text::LineFeed feed;
    SkelData data;
};

bool parseSkel(std::string_view text, std::string_view fileName, SkelData& out, Diagnostic& diag) {
    SkelParser parser(fileName);
    return parser.feed(text, diag) && parser.finish(out, diag);
}

SkelParser::SkelParser(std::string_view fileName) : m_lines(std::make_unique<Lines>(fileName)) {}

SkelParser::~SkelParser() = default;

bool SkelParser::feed(std::string_view piece, Diagnostic& diag) {
    return m_lines->feed.feed(piece, m_lines->onLine(), diag);
}

bool SkelParser::finish(SkelData& out, Diagnostic& diag) {
    if (!m_lines->feed.finish(m_lines->onLine(), diag)) {
        return false;
    }
    out = std::move(m_lines->data);
    return checkParents(out, m_lines->file, diag) && findDepths(out, m_lines->file, diag);
}

// Pass 1: every line on its own.
bool SkelParser::Lines::add(const text::Line& line, Diagnostic& diag) {
    const text::LineFields fields(line.text);
    if (fields.count() == 0) {
        return true;  // Blank, or a comment.
    }
    if (fields.count() != 4) {
        return fail(&diag, file, line.number,
                    "expected 4 fields 'tx ty tz parent', found " + std::to_string(fields.count()));
    }
    if (data.parents.size() == kMaxJoints) {
        return fail(&diag, file, line.number,
                    "too many joints: the limit is " + std::to_string(kMaxJoints));
    }
    return joint(fields, line.number, diag);
}

// A line of four fields: the next joint.
bool SkelParser::Lines::joint(const text::LineFields& fields, int line, Diagnostic& diag) {
    const int index = static_cast<int>(data.parents.size());
    static const char* const kNames[] = {"tx", "ty", "tz"};
    glm::vec3 offset;
    for (int k = 0; k < 3; ++k) {
        const auto bad = [&](const std::string& why) {
            return fail(&diag, file, line,
                        std::string("field ") + std::to_string(k + 1) + " (" + kNames[k] + ") " +
                            text::quoteField(fields.field(k)) + " " + why);
        };
        const NumberError e = text::parseFloat(fields.field(k), offset[k]);
        if (e != NumberError::kNone) {
            return bad(text::describe(e));
        }
        if (std::abs(offset[k]) > kMaxCoordinate) {
            return bad("is outside the allowed range of -1e6..1e6");
        }
    }
    int parent = 0;
    const NumberError e = text::parseInt(fields.field(3), parent);
    if (e != NumberError::kNone) {
        return fail(
            &diag, file, line,
            "field 4 (parent) " + text::quoteField(fields.field(3)) + " " + text::describe(e));
    }
    if (parent < -1) {
        return fail(&diag, file, line,
                    "parent index " + std::to_string(parent) +
                        " is invalid: use -1 for the root or the index of another joint");
    }
    if (parent == index) {
        return fail(&diag, file, line,
                    "joint " + std::to_string(index) + " names itself as its parent");
    }
    if (parent == -1) {
        if (data.root >= 0) {
            return fail(&diag, file, line,
                        "a second root (parent -1): " + jointAt(data.root, data.lines[data.root]) +
                            " is already the root, and a skeleton has exactly one");
        }
        data.root = index;
    }
    data.offsets.push_back(offset);
    data.parents.push_back(parent);
    data.lines.push_back(line);
    return true;
}

}  // namespace skel
