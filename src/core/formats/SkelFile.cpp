#include "skeleton/formats/SkelFile.h"

#include <algorithm>
#include <cmath>

#include "skeleton/formats/TextScan.h"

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

}  // namespace

bool parseSkel(std::string_view text, std::string_view fileName, SkelData& out, Diagnostic& diag) {
    SkelParser parser(fileName);
    return parser.feed(text, diag) && parser.finish(out, diag);
}

SkelParser::SkelParser(std::string_view fileName)
    : m_file(fileName), m_lines(fileName, kMaxLineBytes) {}

bool SkelParser::feed(std::string_view piece, Diagnostic& diag) {
    return m_lines.feed(
        piece, [this](const text::LineScanner& scan, Diagnostic& d) { return addLine(scan, d); },
        diag);
}

// Pass 1: every line on its own.
bool SkelParser::addLine(const text::LineScanner& scan, Diagnostic& diag) {
    const std::string& file = m_file;
    SkelData& out = m_data;
    const int line = scan.lineNumber();
    if (scan.fieldCount() != 4) {
        return fail(
            &diag, file, line,
            "expected 4 fields 'tx ty tz parent', found " + std::to_string(scan.fieldCount()));
    }
    const int index = static_cast<int>(out.parents.size());
    if (out.parents.size() == kMaxJoints) {
        return fail(&diag, file, line,
                    "too many joints: the limit is " + std::to_string(kMaxJoints));
    }
    static const char* const kNames[] = {"tx", "ty", "tz"};
    glm::vec3 offset;
    for (int k = 0; k < 3; ++k) {
        const NumberError e = text::parseFloat(scan.field(k), offset[k]);
        if (e != NumberError::kNone) {
            return fail(&diag, file, line,
                        std::string("field ") + std::to_string(k + 1) + " (" + kNames[k] + ") " +
                            text::quoteField(scan.field(k)) + " " + text::describe(e));
        }
        if (std::abs(offset[k]) > kMaxCoordinate) {
            return fail(&diag, file, line,
                        std::string("field ") + std::to_string(k + 1) + " (" + kNames[k] + ") " +
                            text::quoteField(scan.field(k)) +
                            " is outside the allowed range of -1e6..1e6");
        }
    }
    int parent = 0;
    const NumberError e = text::parseInt(scan.field(3), parent);
    if (e != NumberError::kNone) {
        return fail(
            &diag, file, line,
            "field 4 (parent) " + text::quoteField(scan.field(3)) + " " + text::describe(e));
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
        if (out.root >= 0) {
            return fail(&diag, file, line,
                        "a second root (parent -1): " + jointAt(out.root, out.lines[out.root]) +
                            " is already the root, and a skeleton has exactly one");
        }
        out.root = index;
    }
    out.offsets.push_back(offset);
    out.parents.push_back(parent);
    out.lines.push_back(line);
    return true;
}

bool SkelParser::finish(SkelData& out, Diagnostic& diag) {
    if (!m_lines.finish(
            [this](const text::LineScanner& scan, Diagnostic& d) { return addLine(scan, d); },
            diag)) {
        return false;
    }
    out = std::move(m_data);
    const std::string& file = m_file;

    // Pass 2: the lines together.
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
                            " is out of range: the file has " + std::to_string(n) + " joints (0.." +
                            std::to_string(n - 1) + ")");
        }
    }

    // Children in compressed rows (file order within each parent), then a
    // breadth-first walk from the root: it finds depths, and any joint it does
    // not reach hangs off a cycle.
    std::vector<int> first;
    first.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int i = 0; i < n; ++i) {
        if (out.parents[i] >= 0) {
            ++first[out.parents[i] + 1];
        }
    }
    for (int i = 0; i < n; ++i) {
        first[i + 1] += first[i];
    }
    std::vector<int> children;
    children.resize(static_cast<std::size_t>(n - 1));
    {
        std::vector<int> fill;
        fill.assign(first.begin(), first.end() - 1);
        for (int i = 0; i < n; ++i) {
            if (out.parents[i] >= 0) {
                children[fill[out.parents[i]]++] = i;
            }
        }
    }
    out.depths.assign(n, -1);
    out.maxDepth = 0;
    std::vector<int> queue;
    queue.push_back(out.root);
    out.depths[out.root] = 0;
    for (std::size_t q = 0; q < queue.size(); ++q) {
        const int j = queue[q];
        for (int c = first[j]; c < first[j + 1]; ++c) {
            const int child = children[c];
            const int depth = out.depths[j] + 1;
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
    if (static_cast<int>(queue.size()) != n) {
        for (int i = 0; i < n; ++i) {
            if (out.depths[i] < 0) {
                return fail(&diag, file, out.lines[i],
                            jointAt(i, out.lines[i]) +
                                " is not connected to the root: its parents form a cycle " +
                                describeCycle(out.parents, i));
            }
        }
    }
    return true;
}

}  // namespace skel
