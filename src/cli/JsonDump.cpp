#include "cli/JsonDump.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace skel::cli {

namespace {

// Text gathered into blocks of this size between writes.
constexpr std::size_t kBlockBytes = std::size_t{1} << 20;

// nlohmann's layout: fixed while the decimal point is within these places of
// the first digit (value = 0.DIGITS x 10^point).
constexpr int kMinFixedPoint = -3;
constexpr int kMaxFixedPoint = 15;

char* copy(char* out, const char* from, int count) {
    std::memcpy(out, from, static_cast<std::size_t>(count));
    return out + count;
}

char* zeros(char* out, int count) {
    std::memset(out, '0', static_cast<std::size_t>(count));
    return out + count;
}

// DIGITS x 10^(point - count) in nlohmann's layout.
char* layOut(char* out, const char* digits, int count, int point) {
    if (point >= count && point <= kMaxFixedPoint) {  // 1200.0
        out = zeros(copy(out, digits, count), point - count);
        return copy(out, ".0", 2);
    }
    if (point > 0 && point <= kMaxFixedPoint) {  // 12.5
        out = copy(out, digits, point);
        *out++ = '.';
        return copy(out, digits + point, count - point);
    }
    if (point >= kMinFixedPoint && point <= 0) {  // 0.0012
        out = zeros(copy(out, "0.", 2), -point);
        return copy(out, digits, count);
    }
    *out++ = digits[0];  // 1.25e+20, 1e-05
    if (count > 1) {
        *out++ = '.';
        out = copy(out, digits + 1, count - 1);
    }
    const int exponent = point - 1;
    *out++ = 'e';
    *out++ = exponent < 0 ? '-' : '+';
    const int magnitude = std::abs(exponent);
    if (magnitude < 10) {
        *out++ = '0';
    }
    return std::to_chars(out, out + 3, magnitude).ptr;
}

class Writer {
  public:
    explicit Writer(std::FILE* out) : m_out(out) { m_buf.reserve(kBlockBytes + 4096); }

    void text(std::string_view s) { m_buf.append(s); }
    void integer(long long v) {
        char buf[24];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        m_buf.append(buf, r.ptr);
    }
    void number(float f) {
        char buf[kMaxNumberChars];
        m_buf.append(buf, writeNumber(buf, f));
    }
    // Opens the i-th record of a list with `first` ("{\"index\":"), after a
    // comma unless it is the first.
    void open(std::size_t i, std::string_view first) {
        text(i == 0 ? "" : ",");
        text(first);
    }
    // Ends a record with its matrix; false when a full block fails to write.
    bool close(const glm::mat4& m) {
        text(",\"world\":[");
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                if (c + r > 0) {
                    text(",");
                }
                number(m[c][r]);
            }
        }
        text("]}");
        return flush();
    }
    // Writes the block when it is full (always when `force`).
    bool flush(bool force = false) {
        if (m_buf.size() >= kBlockBytes || (force && !m_buf.empty())) {
            if (std::fwrite(m_buf.data(), 1, m_buf.size(), m_out) != m_buf.size()) {
                return false;
            }
            m_buf.clear();
        }
        return true;
    }

  private:
    std::FILE* m_out;
    std::string m_buf;
};

}  // namespace

char* writeNumber(char* out, float f) {
    if (!std::isfinite(f)) {
        return copy(out, "null", 4);
    }
    if (std::signbit(f)) {
        *out++ = '-';
        f = -f;
    }
    if (f == 0.0f) {
        return copy(out, "0.0", 3);
    }
    // "D.DDDDe+XX": the shortest digits, and the power of ten of the first.
    char sci[kMaxNumberChars];
    const char* end = std::to_chars(sci, sci + sizeof sci, f, std::chars_format::scientific).ptr;
    const char* e =
        static_cast<const char*>(std::memchr(sci, 'e', static_cast<std::size_t>(end - sci)));
    char digits[kMaxNumberChars];
    int count = 0;
    for (const char* p = sci; p < e; ++p) {
        if (*p != '.') {
            digits[count++] = *p;
        }
    }
    int exponent = 0;
    std::from_chars(e + 2, end, exponent);
    return layOut(out, digits, count, (e[1] == '-' ? -exponent : exponent) + 1);
}

bool dumpJson(const SkeletalModel& model, std::FILE* out) {
    Writer w(out);
    w.text("{\"joints\":[");
    for (std::size_t i = 0; i < model.jointCount(); ++i) {
        const Joint& joint = model.joint(i);
        w.open(i, "{\"index\":");
        w.integer(static_cast<long long>(i));
        w.text(",\"name\":");
        // nlohmann escapes the name; bytes that are not UTF-8 become U+FFFD.
        w.text(nlohmann::json(joint.name)
                   .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
        w.text(",\"parent\":");
        w.integer(model.parent(static_cast<int>(i)));
        w.text(joint.endSite ? ",\"end_site\":true" : ",\"end_site\":false");
        if (!w.close(model.jointMatList[i])) {
            return false;
        }
    }
    w.text("],\"bones\":[");
    for (std::size_t k = 0; k < model.boneCount(); ++k) {
        const int child = model.boneChild(k);
        w.open(k, "{\"parent\":");
        w.integer(model.parent(child));
        w.text(",\"child\":");
        w.integer(child);
        if (!w.close(model.boneMatList[k])) {
            return false;
        }
    }
    w.text("]}\n");
    return w.flush(true) && std::fflush(out) == 0;
}

}  // namespace skel::cli
