#include "skeleton/formats/Pose.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <system_error>

#include "formats/LineFeed.h"
#include "skeleton/formats/Fields.h"
#include "skeleton/model/JointNames.h"

namespace skel {

using text::NumberError;

constexpr std::size_t kMaxPoseLineBytes = 4096;

glm::mat3 eulerXYZDegrees(const glm::vec3& degrees) {
    const glm::vec3 r = degrees * (glm::pi<float>() / 180.0f);
    const float cx = std::cos(r.x), sx = std::sin(r.x);
    const float cy = std::cos(r.y), sy = std::sin(r.y);
    const float cz = std::cos(r.z), sz = std::sin(r.z);
    // Columns of Rz * Ry * Rx (GLM matrices are column-major).
    return glm::mat3(glm::vec3(cz * cy, sz * cy, -sy),
                     glm::vec3(cz * sy * sx - sz * cx, sz * sy * sx + cz * cx, cy * sx),
                     glm::vec3(cz * sy * cx + sz * sx, sz * sy * cx - cz * sx, cy * cx));
}

namespace {

// The joint a .pose line names in fields [0, count - 3): an index, or a name.
// Returns the joint's index, or -1 after filling diag.
int poseJoint(const text::LineFields& fields, int line, const std::vector<PoseJoint>& joints,
              JointNames& byName, const std::string& file, Diagnostic& diag) {
    const std::size_t words = fields.count() - 3;
    int index = 0;
    const NumberError je = text::parseInt(fields.field(0), index);
    if (je == NumberError::kNone || je == NumberError::kIntOutOfRange ||
        je == NumberError::kNotAnInteger) {
        if (words != 1) {
            fail(&diag, file, line,
                 "expected 4 fields 'joint angleX angleY angleZ', found " +
                     std::to_string(fields.count()));
            return -1;
        }
        if (je != NumberError::kNone) {
            fail(&diag, file, line,
                 "field 1 (joint) " + text::quoteField(fields.field(0)) + " " + text::describe(je));
            return -1;
        }
        if (index < 0 || static_cast<std::size_t>(index) >= joints.size()) {
            fail(&diag, file, line,
                 "joint index " + std::to_string(index) + " is out of range: the skeleton has " +
                     counted(joints.size(), "joint") + " (0.." +
                     std::to_string(static_cast<long>(joints.size()) - 1) + ")");
            return -1;
        }
        return index;
    }
    if (words > text::LineFields::kMaxFields - 3) {
        fail(&diag, file, line,
             "expected 'joint angleX angleY angleZ' with a joint name of at most " +
                 std::to_string(text::LineFields::kMaxFields - 3) + " words, found " +
                 std::to_string(fields.count()) + " fields");
        return -1;
    }
    std::string name(fields.field(0));
    for (std::size_t k = 1; k < words; ++k) {
        name += ' ';
        name += fields.field(k);
    }
    if (byName.size() != joints.size()) {  // The first name in the file: sort the skeleton's once.
        std::vector<std::string_view> names;
        names.reserve(joints.size());
        for (const PoseJoint& j : joints) {
            names.push_back(j.name);
        }
        byName = JointNames(std::move(names));
    }
    const NameMatch hit = byName.find(name);
    if (!hit.found()) {
        fail(&diag, file, line,
             "joint " + text::quoteField(name) + " is not a joint of the skeleton (" +
                 counted(joints.size(), "joint") + "; a line may also name one by index)");
        return -1;
    }
    if (!hit.unique()) {
        fail(&diag, file, line,
             "joint name " + text::quoteField(name) + " is not unique: joints " +
                 std::to_string(hit.first) + " and " + std::to_string(hit.second) +
                 " have it; name the joint by index");
        return -1;
    }
    return hit.first;
}

}  // namespace

// The text's lines as they arrive, and the pose of those read so far.
struct PoseParser::Lines {
    Lines(std::string_view fileName, const std::vector<PoseJoint>& skeleton)
        : file(fileName),
          joints(skeleton),
          feed(fileName, text::LineRules{kMaxPoseLineBytes, false, false}) {
        pose.angles.assign(skeleton.size(), glm::vec3(0.0f));
    }

    bool add(const text::Line& line, Diagnostic& diag);
    auto onLine() {
        return [this](const text::Line& line, Diagnostic& d) { return add(line, d); };
    }

    std::string file;
    const std::vector<PoseJoint>& joints;
    text::LineFeed feed;
    Pose pose;
    JointNames byName;  // Made at the first name.
};

bool parsePose(std::string_view text, std::string_view fileName,
               const std::vector<PoseJoint>& joints, Pose& out, Diagnostic& diag) {
    PoseParser parser(fileName, joints);
    return parser.feed(text, diag) && parser.finish(out, diag);
}

PoseParser::PoseParser(std::string_view fileName, const std::vector<PoseJoint>& joints)
    : m_lines(std::make_unique<Lines>(fileName, joints)) {}

PoseParser::~PoseParser() = default;

bool PoseParser::feed(std::string_view piece, Diagnostic& diag) {
    return m_lines->feed.feed(piece, m_lines->onLine(), diag);
}

bool PoseParser::finish(Pose& out, Diagnostic& diag) {
    if (!m_lines->feed.finish(m_lines->onLine(), diag)) {
        return false;
    }
    out = std::move(m_lines->pose);
    return true;
}

bool PoseParser::Lines::add(const text::Line& text, Diagnostic& diag) {
    const text::LineFields fields(text.text);
    const int line = text.number;
    if (fields.count() == 0) {
        return true;  // Blank, or a comment.
    }
    if (fields.count() < 4) {
        return fail(&diag, file, line,
                    "expected 4 fields 'joint angleX angleY angleZ', found " +
                        std::to_string(fields.count()));
    }
    const int joint = poseJoint(fields, line, joints, byName, file, diag);
    if (joint < 0) {
        return false;
    }
    static const char* const kNames[] = {"angleX", "angleY", "angleZ"};
    static const Channel kAxes[] = {Channel::kXrotation, Channel::kYrotation, Channel::kZrotation};
    const std::size_t first = fields.count() - 3;
    glm::vec3 angles;
    for (int k = 0; k < 3; ++k) {
        const std::string_view field = fields.field(first + static_cast<std::size_t>(k));
        const NumberError e = text::parseFloat(field, angles[k]);
        if (e != NumberError::kNone) {
            return fail(&diag, file, line,
                        "field " + std::to_string(first + static_cast<std::size_t>(k) + 1) + " (" +
                            kNames[k] + ") " + text::quoteField(field) + " " + text::describe(e));
        }
        const PoseJoint& j = joints[joint];
        if (angles[k] != 0.0f && !j.channels.has(kAxes[k])) {
            return fail(&diag, file, line,
                        "joint " + std::to_string(joint) + " (" + std::string(j.name) + ") " +
                            (j.endSite ? std::string("is an End Site, which cannot turn")
                                       : std::string("has no ") + channelName(kAxes[k]) +
                                             " channel, so " + kNames[k] + " must be 0"));
        }
    }
    pose.angles[joint] = angles;
    return true;
}

bool parsePose(std::string_view text, std::string_view fileName, std::size_t jointCount, Pose& out,
               Diagnostic& diag) {
    std::vector<std::string> names(jointCount);
    std::vector<PoseJoint> joints(jointCount);
    for (std::size_t i = 0; i < jointCount; ++i) {
        names[i] = "joint" + std::to_string(i);
        joints[i].name = names[i];
    }
    return parsePose(text, fileName, joints, out, diag);
}

std::string shortestFloat(float value) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, value);
    return std::string(buf, res.ptr);
}

std::string poseSkeletonName(std::string_view source) {
    const std::size_t slash = source.find_last_of('/');
    std::string name(slash == std::string_view::npos ? source : source.substr(slash + 1));
    for (char& c : name) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
            c = '?';  // A newline would end the comment.
        }
    }
    return name;
}

std::string poseHeader(std::string_view source, std::size_t jointCount) {
    return "# pose for " + poseSkeletonName(source) + " (" + counted(jointCount, "joint") + ")\n";
}

namespace {

// "# pose for NAME (N joints)" (or "1 joint"), trailing blanks trimmed.
bool readHeader(std::string_view line, PoseOrigin& out) {
    const std::string_view kStart = "# pose for ";
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r')) {
        line.remove_suffix(1);
    }
    if (line.substr(0, kStart.size()) != kStart || line.empty() || line.back() != ')') {
        return false;
    }
    const std::size_t open = line.rfind(" (");
    if (open == std::string_view::npos || open < kStart.size()) {
        return false;
    }
    std::string_view count = line.substr(open + 2, line.size() - open - 3);
    const std::size_t space = count.find(' ');
    if (space == std::string_view::npos) {
        return false;
    }
    const std::string_view noun = count.substr(space + 1);
    count = count.substr(0, space);
    std::size_t n = 0;
    const auto res = std::from_chars(count.data(), count.data() + count.size(), n);
    if (res.ec != std::errc() || res.ptr != count.data() + count.size() ||
        noun != (n == 1 ? "joint" : "joints")) {
        return false;
    }
    out.skeleton = std::string(line.substr(kStart.size(), open - kStart.size()));
    out.jointCount = n;
    return true;
}

}  // namespace

PoseOrigin findPoseOrigin(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") {
        text.remove_prefix(3);
    }
    int number = 0;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
        ++number;
        const std::size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string_view::npos) {
            continue;
        }
        if (line[first] != '#') {
            break;  // A joint line: the header comes before them.
        }
        PoseOrigin origin;
        if (readHeader(line.substr(first), origin)) {
            origin.line = number;
            return origin;
        }
    }
    return {};
}

std::string formatPose(const Pose& pose, std::string_view skeleton,
                       const std::vector<std::string>* names) {
    std::string s = skeleton.empty() ? std::string() : poseHeader(skeleton, pose.angles.size());
    s += "# joint angleX angleY angleZ (degrees, composed in each joint's channel order; "
         ".skel joints: R = Rz * Ry * Rx)\n";
    for (std::size_t i = 0; i < pose.angles.size(); ++i) {
        const glm::vec3& a = pose.angles[i];
        s += std::to_string(i) + ' ' + shortestFloat(a.x) + ' ' + shortestFloat(a.y) + ' ' +
             shortestFloat(a.z);
        if (names && i < names->size() && !(*names)[i].empty()) {
            s += "  # " + (*names)[i];
        }
        s += '\n';
    }
    return s;
}

}  // namespace skel
