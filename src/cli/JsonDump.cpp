#include "cli/JsonDump.h"

#include <array>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace skel::cli {

namespace {

// Text gathered into blocks of this size between writes.
constexpr std::size_t kBlockBytes = std::size_t{1} << 20;

class Writer {
  public:
    explicit Writer(std::FILE* out) : m_out(out) { m_buf.reserve(kBlockBytes + 4096); }

    void text(std::string_view s) { m_buf.append(s); }
    void integer(long long v) {
        char buf[24];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        m_buf.append(buf, r.ptr);
    }
    // As nlohmann::json's dump() of std::stod(shortestFloat(f)).
    void number(float f) {
        char shortest[32];
        const auto s = std::to_chars(shortest, shortest + sizeof shortest, f);
        double d = 0.0;
        std::from_chars(shortest, s.ptr, d);
        if (!std::isfinite(d)) {
            text("null");
            return;
        }
        std::array<char, 64> buf;
        char* end = nlohmann::detail::to_chars(buf.data(), buf.data() + buf.size(), d);
        m_buf.append(buf.data(), end);
    }
    void matrix(const glm::mat4& m) {
        text("[");
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                if (c + r > 0) {
                    text(",");
                }
                number(m[c][r]);
            }
        }
        text("]");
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

bool dumpJson(const SkeletalModel& model, std::FILE* out) {
    Writer w(out);
    w.text("{\"joints\":[");
    for (std::size_t i = 0; i < model.jointCount(); ++i) {
        const Joint& joint = model.joint(i);
        w.text(i == 0 ? "{\"index\":" : ",{\"index\":");
        w.integer(static_cast<long long>(i));
        w.text(",\"name\":");
        // nlohmann escapes the name; bytes that are not UTF-8 become U+FFFD.
        w.text(nlohmann::json(joint.name)
                   .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
        w.text(",\"parent\":");
        w.integer(model.parent(static_cast<int>(i)));
        w.text(joint.endSite ? ",\"end_site\":true" : ",\"end_site\":false");
        w.text(",\"world\":");
        w.matrix(model.jointMatList[i]);
        w.text("}");
        if (!w.flush()) {
            return false;
        }
    }
    w.text("],\"bones\":[");
    for (std::size_t k = 0; k < model.boneCount(); ++k) {
        const int child = model.boneChild(k);
        w.text(k == 0 ? "{\"parent\":" : ",{\"parent\":");
        w.integer(model.parent(child));
        w.text(",\"child\":");
        w.integer(child);
        w.text(",\"world\":");
        w.matrix(model.boneMatList[k]);
        w.text("}");
        if (!w.flush()) {
            return false;
        }
    }
    w.text("]}\n");
    return w.flush(true) && std::fflush(out) == 0;
}

}  // namespace skel::cli
