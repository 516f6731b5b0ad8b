#include "skeleton/SkelFile.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "FastDecimal.h"
#include "FileBytes.h"
#include "HugePages.h"
#include "SkelParse.h"
#include "skeleton/TextScan.h"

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

bool isBlank(char c) {
    return c == ' ' || c == '\t';
}

// The line nearly every .skel line is: "tx ty tz parent" in plain decimal,
// separated by spaces or tabs, ended by a newline (or CRLF, or the end of the
// text), each number within its limits. Reads such a line in one pass and
// returns its length through the newline; returns 0 for any other line
// (blank, a comment, a '+' sign, a bad or out-of-range number, too many
// fields, over kMaxLineBytes...), which LineScanner then reads and, if it
// is wrong, describes. The values are exactly what that path would give: the
// same std::from_chars over the same characters, as a number cannot run on
// into the blank after it, or for a short decimal readShortDecimal, which
// gives what from_chars does.
std::size_t readPlainJointLine(std::string_view rest, glm::vec3& offset, int& parent) {
    const char* const begin = rest.data();
    const char* const end = begin + rest.size();
    const char* p = begin;
    for (int k = 0; k < 3; ++k) {
        while (p < end && isBlank(*p)) {
            ++p;
        }
        // A short decimal directly, anything else through from_chars: the
        // same value either way (FastDecimal.h).
        const char* next = detail::readShortDecimal(p, end, offset[k]);
        if (!next) {
            const auto r = std::from_chars(p, end, offset[k], std::chars_format::general);
            if (r.ec != std::errc()) {
                return 0;
            }
            next = r.ptr;
        }
        if (next == end || !isBlank(*next) || !std::isfinite(offset[k]) ||
            std::abs(offset[k]) > kMaxCoordinate) {
            return 0;
        }
        p = next;
    }
    while (p < end && isBlank(*p)) {
        ++p;
    }
    const auto [next, ec] = std::from_chars(p, end, parent);
    if (ec != std::errc()) {
        return 0;
    }
    p = next;
    while (p < end && (isBlank(*p) || *p == '\r')) {
        ++p;
    }
    if (p < end && *p != '\n') {
        return 0;
    }
    if (static_cast<std::size_t>(p - begin) > kMaxLineBytes) {
        return 0;
    }
    return static_cast<std::size_t>(p - begin) + (p < end ? 1 : 0);
}

// Pass 2's way for a file that names every parent before its children (as
// nearly every file does; the root is then joint 0): each depth follows from
// its parent's, in file order, and there can be no cycle. Returns false, with
// out.depths unspecified, for any other file, or for one with a joint deeper
// than kMaxDepth, which the breadth-first walk then finds and names.
bool depthsInFileOrder(SkelData& out) {
    const std::size_t n = out.parents.size();
    if (out.root != 0) {
        return false;
    }
    detail::reserveLarge(out.depths, n);
    out.depths.resize(n);
    out.depths[0] = 0;
    int maxDepth = 0;
    for (std::size_t i = 1; i < n; ++i) {
        const int parent = out.parents[i];
        if (parent >= static_cast<int>(i)) {
            return false;
        }
        const int depth = out.depths[static_cast<std::size_t>(parent)] + 1;
        if (depth > kMaxDepth) {
            return false;
        }
        out.depths[i] = depth;
        maxDepth = std::max(maxDepth, depth);
    }
    out.maxDepth = maxDepth;
    return true;
}

}  // namespace

bool parseSkel(std::string_view text, std::string_view fileName, SkelData& out, Diagnostic& diag) {
    return detail::parseSkel(text, fileName, out, diag, detail::LineReading::kPlainLinesFast);
}

bool detail::parseSkel(std::string_view text, std::string_view fileName, SkelData& out,
                       Diagnostic& diag, LineReading reading) {
    const std::string file(fileName);
    const bool plainLinesFast = reading == LineReading::kPlainLinesFast;
    out = SkelData{};
    text::LineScanner scan(text, fileName, kMaxLineBytes);
    // Room for the most joints the text can hold, reserved once: the
    // shortest joint line, "0 0 0 0\n", has 8 bytes. That costs address
    // space only, as nothing past the joints read is touched; counting the
    // lines first took 8 ms of a 10^6-joint file's load.
    const std::size_t capacity = std::min<std::size_t>(text.size() / 8 + 1, kMaxJoints);
    detail::reserveLarge(out.offsets, capacity);
    detail::reserveLarge(out.parents, capacity);
    detail::reserveLarge(out.lines, capacity);

    // The checks that need the joint's index, whichever way its line was read.
    const auto addJoint = [&](int line, const glm::vec3& offset, int parent) {
        const int index = static_cast<int>(out.parents.size());
        if (out.parents.size() == kMaxJoints) {
            return fail(&diag, file, line,
                        "too many joints: the limit is " + std::to_string(kMaxJoints));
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
    };

    // Pass 1: every line on its own; plain lines fast, the others (and every
    // error message) through the scanner.
    for (;;) {
        glm::vec3 offset;
        int parent = 0;
        if (const std::size_t bytes =
                plainLinesFast ? readPlainJointLine(scan.rest(), offset, parent) : 0) {
            scan.skipLine(bytes);
            if (!addJoint(scan.lineNumber(), offset, parent)) {
                return false;
            }
            continue;
        }
        if (!scan.next(diag)) {
            break;
        }
        const int line = scan.lineNumber();
        if (scan.fieldCount() != 4) {
            return fail(
                &diag, file, line,
                "expected 4 fields 'tx ty tz parent', found " + std::to_string(scan.fieldCount()));
        }
        // Before the fields: a file past the limit is told of the limit.
        if (out.parents.size() == kMaxJoints) {
            return fail(&diag, file, line,
                        "too many joints: the limit is " + std::to_string(kMaxJoints));
        }
        static const char* const kNames[] = {"tx", "ty", "tz"};
        for (int k = 0; k < 3; ++k) {
            const NumberError e = text::parseFloat(scan.field(k), offset[k]);
            if (e != NumberError::kNone) {
                return fail(&diag, file, line,
                            std::string("field ") + std::to_string(k + 1) + " (" + kNames[k] +
                                ") " + text::quoteField(scan.field(k)) + " " + text::describe(e));
            }
            if (std::abs(offset[k]) > kMaxCoordinate) {
                return fail(&diag, file, line,
                            std::string("field ") + std::to_string(k + 1) + " (" + kNames[k] +
                                ") " + text::quoteField(scan.field(k)) +
                                " is outside the allowed range of -1e6..1e6");
            }
        }
        const NumberError e = text::parseInt(scan.field(3), parent);
        if (e != NumberError::kNone) {
            return fail(
                &diag, file, line,
                "field 4 (parent) " + text::quoteField(scan.field(3)) + " " + text::describe(e));
        }
        if (!addJoint(line, offset, parent)) {
            return false;
        }
    }
    if (scan.error()) {
        return false;
    }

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

    if (depthsInFileOrder(out)) {
        return true;
    }

    // Children in compressed rows (file order within each parent), then a
    // breadth-first walk from the root: it finds depths, and any joint it does
    // not reach hangs off a cycle.
    std::vector<int> first;
    detail::reserveLarge(first, static_cast<std::size_t>(n) + 1);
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
    detail::reserveLarge(children, static_cast<std::size_t>(n - 1));
    children.resize(static_cast<std::size_t>(n - 1));
    {
        std::vector<int> fill;
        detail::reserveLarge(fill, static_cast<std::size_t>(n));
        fill.assign(first.begin(), first.end() - 1);
        for (int i = 0; i < n; ++i) {
            if (out.parents[i] >= 0) {
                children[fill[out.parents[i]]++] = i;
            }
        }
    }
    detail::reserveLarge(out.depths, static_cast<std::size_t>(n));
    out.depths.assign(n, -1);
    out.maxDepth = 0;
    std::vector<int> queue;
    detail::reserveLarge(queue, static_cast<std::size_t>(n));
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
