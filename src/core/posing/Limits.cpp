#include "skeleton/posing/Limits.h"

#include <algorithm>
#include <limits>

#include "formats/LineFeed.h"
#include "skeleton/formats/Fields.h"
#include "skeleton/formats/Files.h"
#include "skeleton/model/JointNames.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel {

using text::NumberError;

namespace {

constexpr std::size_t kMaxLimitsLineBytes = 4096;
constexpr float kMaxLimitDegrees = 360.0f;
constexpr const char* kShape = "'joint axis min max'";

// The 1-based column of `field` within `line` (a view into it).
int columnOf(const text::Line& line, std::string_view field) {
    return static_cast<int>(field.data() - line.text.data()) + 1;
}

// The text's lines, checked as they arrive, and the limits read so far.
struct LimitsReader {
    LimitsReader(std::string_view fileName, const std::vector<PoseJoint>& skeleton)
        : file(fileName), joints(skeleton) {
        const float inf = std::numeric_limits<float>::infinity();
        limits.min.assign(skeleton.size(), glm::vec3(-inf));
        limits.max.assign(skeleton.size(), glm::vec3(inf));
    }

    bool add(const text::Line& line, Diagnostic& diag);
    int joint(const text::Line& line, const text::LineFields& fields, Diagnostic& diag);
    bool number(const text::Line& line, const text::LineFields& fields, std::size_t k,
                const char* what, float& out, Diagnostic& diag);

    std::string file;
    const std::vector<PoseJoint>& joints;
    JointLimits limits;
    JointNames byName;  // Made at the first name.
};

// The joint fields [0, count - 3) name: an index, or a name of several words.
// Returns its index, or -1 after filling diag.
int LimitsReader::joint(const text::Line& line, const text::LineFields& fields, Diagnostic& diag) {
    const std::size_t words = fields.count() - 3;
    const int column = columnOf(line, fields.field(0));
    int index = 0;
    if (words == 1 && text::parseInt(fields.field(0), index) == NumberError::kNone) {
        if (index < 0 || static_cast<std::size_t>(index) >= joints.size()) {
            fail(&diag, file, line.number, column,
                 "joint index " + std::to_string(index) + " is out of range: the skeleton has " +
                     counted(joints.size(), "joint"));
            return -1;
        }
        return index;
    }
    if (words > text::LineFields::kMaxFields - 3) {
        fail(&diag, file, line.number, column,
             std::string("expected ") + kShape + " with a joint name of at most " +
                 std::to_string(text::LineFields::kMaxFields - 3) + " words");
        return -1;
    }
    const char* begin = fields.field(0).data();
    const std::string_view last = fields.field(words - 1);
    const std::string name(begin, static_cast<std::size_t>(last.data() + last.size() - begin));
    if (byName.size() != joints.size()) {
        std::vector<std::string_view> names;
        for (const PoseJoint& j : joints) {
            names.push_back(j.name);
        }
        byName = JointNames(std::move(names));
    }
    const NameMatch hit = byName.find(name);
    if (!hit.unique()) {
        fail(&diag, file, line.number, column,
             "joint " + text::quoteField(name) +
                 (hit.found() ? " is not unique in the skeleton; name it by index"
                              : " is not a joint of the skeleton"));
        return -1;
    }
    return hit.first;
}

bool LimitsReader::number(const text::Line& line, const text::LineFields& fields, std::size_t k,
                          const char* what, float& out, Diagnostic& diag) {
    const std::string_view field = fields.field(k);
    const NumberError e = text::parseFloat(field, out);
    if (e != NumberError::kNone) {
        return fail(&diag, file, line.number, columnOf(line, field),
                    std::string(what) + " " + text::quoteField(field) + " " + text::describe(e));
    }
    if (out < -kMaxLimitDegrees || out > kMaxLimitDegrees) {
        return fail(
            &diag, file, line.number, columnOf(line, field),
            std::string(what) + " " + text::quoteField(field) + " is outside [-360, 360] degrees");
    }
    return true;
}

bool LimitsReader::add(const text::Line& line, Diagnostic& diag) {
    const text::LineFields fields(line.text);
    if (fields.count() == 0) {
        return true;  // Blank, or a comment.
    }
    if (fields.count() < 4) {
        return fail(&diag, file, line.number, columnOf(line, fields.field(0)),
                    std::string("expected 4 fields ") + kShape + ", found " +
                        std::to_string(fields.count()));
    }
    const int j = joint(line, fields, diag);
    if (j < 0) {
        return false;
    }
    const std::size_t first = fields.count() - 3;
    const std::string_view axisField = fields.field(first);
    const char a = axisField.size() == 1 ? axisField[0] : '?';
    const int axis = a == 'x' || a == 'X'   ? 0
                     : a == 'y' || a == 'Y' ? 1
                     : a == 'z' || a == 'Z' ? 2
                                            : -1;
    if (axis < 0) {
        return fail(&diag, file, line.number, columnOf(line, axisField),
                    "axis " + text::quoteField(axisField) + " is not x, y or z");
    }
    const Channel channel = static_cast<Channel>(static_cast<int>(Channel::kXrotation) + axis);
    if (!joints[j].channels.has(channel)) {
        return fail(&diag, file, line.number, columnOf(line, axisField),
                    "joint " + std::to_string(j) + " (" + std::string(joints[j].name) + ") " +
                        (joints[j].endSite ? std::string("is an End Site, which cannot turn")
                                           : std::string("has no ") + channelName(channel) +
                                                 " channel to limit"));
    }
    float lo = 0.0f, hi = 0.0f;
    if (!number(line, fields, first + 1, "min", lo, diag) ||
        !number(line, fields, first + 2, "max", hi, diag)) {
        return false;
    }
    if (lo > hi) {
        return fail(&diag, file, line.number, columnOf(line, fields.field(first + 1)),
                    "min " + shortestFloat(lo) + " is greater than max " + shortestFloat(hi));
    }
    limits.min[j][axis] = lo;
    limits.max[j][axis] = hi;
    return true;
}

}  // namespace

glm::vec3 JointLimits::clamp(int joint, const glm::vec3& angles) const {
    if (joint < 0 || static_cast<std::size_t>(joint) >= min.size()) {
        return angles;
    }
    const std::size_t j = static_cast<std::size_t>(joint);
    glm::vec3 out = angles;
    for (int a = 0; a < 3; ++a) {
        out[a] = std::min(std::max(out[a], min[j][a]), max[j][a]);
    }
    return out;
}

bool parseLimits(std::string_view text, std::string_view fileName,
                 const std::vector<PoseJoint>& joints, JointLimits& out, Diagnostic& diag) {
    LimitsReader reader(fileName, joints);
    text::LineFeed feed(fileName, text::LineRules{kMaxLimitsLineBytes, false, true});
    const auto onLine = [&reader](const text::Line& line, Diagnostic& d) {
        return reader.add(line, d);
    };
    if (!feed.feed(text, onLine, diag) || !feed.finish(onLine, diag)) {
        return false;
    }
    out = std::move(reader.limits);
    return true;
}

bool loadLimits(const std::string& path, const SkeletalModel& model, JointLimits& out,
                Diagnostic& diag) {
    std::string text;
    if (!readFile(path, kMaxLimitsFileBytes, text, diag)) {
        return false;
    }
    std::vector<PoseJoint> joints;
    for (std::size_t i = 0; i < model.jointCount(); ++i) {
        const Joint& j = model.joint(i);
        joints.push_back({j.name, j.channels, j.endSite});
    }
    return parseLimits(text, inputName(path), joints, out, diag);
}

}  // namespace skel
