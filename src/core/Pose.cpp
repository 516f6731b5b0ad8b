#include "skeleton/Pose.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/gtc/constants.hpp>

#include "skeleton/Files.h"
#include "skeleton/TextScan.h"

namespace skel {

using text::NumberError;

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

glm::vec3 eulerXYZFromMatrix(const glm::mat3& r) {
    // Column 0 of Rz*Ry*Rx is (cz*cy, sz*cy, -sy); row 2 is (-sy, cy*sx, cy*cx).
    const float cy = std::hypot(r[1][2], r[2][2]);
    const float y = std::atan2(-r[0][2], cy);
    float x, z;
    if (cy > 1e-6f) {
        x = std::atan2(r[1][2], r[2][2]);
        z = std::atan2(r[0][1], r[0][0]);
    } else {
        // cy = 0: only x - z (or x + z) is determined; put it all in z.
        x = 0.0f;
        z = std::atan2(-r[1][0], r[1][1]);
    }
    return glm::vec3(x, y, z) * (180.0f / glm::pi<float>());
}

namespace {

// The joint a .pose line names in fields [0, count - 3): an index, or a name.
// Returns the joint's index, or -1 after filling diag.
int poseJoint(const text::LineScanner& scan, const std::vector<PoseJoint>& joints,
              std::vector<std::pair<std::string_view, int>>& byName, const std::string& file,
              Diagnostic& diag) {
    const int line = scan.lineNumber();
    const std::size_t words = scan.fieldCount() - 3;
    int index = 0;
    const NumberError je = text::parseInt(scan.field(0), index);
    if (je == NumberError::kNone || je == NumberError::kIntOutOfRange ||
        je == NumberError::kNotAnInteger) {
        if (words != 1) {
            fail(&diag, file, line,
                 "expected 4 fields 'joint angleX angleY angleZ', found " +
                     std::to_string(scan.fieldCount()));
            return -1;
        }
        if (je != NumberError::kNone) {
            fail(&diag, file, line,
                 "field 1 (joint) " + text::quoteField(scan.field(0)) + " " + text::describe(je));
            return -1;
        }
        if (index < 0 || static_cast<std::size_t>(index) >= joints.size()) {
            fail(&diag, file, line,
                 "joint index " + std::to_string(index) + " is out of range: the skeleton has " +
                     std::to_string(joints.size()) + " joints (0.." +
                     std::to_string(static_cast<long>(joints.size()) - 1) + ")");
            return -1;
        }
        return index;
    }
    if (words > text::LineScanner::kMaxFields - 3) {
        fail(&diag, file, line,
             "expected 'joint angleX angleY angleZ' with a joint name of at most " +
                 std::to_string(text::LineScanner::kMaxFields - 3) + " words, found " +
                 std::to_string(scan.fieldCount()) + " fields");
        return -1;
    }
    std::string name(scan.field(0));
    for (std::size_t k = 1; k < words; ++k) {
        name += ' ';
        name += scan.field(k);
    }
    if (byName.empty()) {  // The first name in the file: sort the skeleton's once.
        for (std::size_t i = 0; i < joints.size(); ++i) {
            byName.emplace_back(joints[i].name, static_cast<int>(i));
        }
        std::sort(byName.begin(), byName.end());
    }
    const auto hit =
        std::lower_bound(byName.begin(), byName.end(), std::make_pair(std::string_view(name), -1));
    if (hit == byName.end() || hit->first != name) {
        fail(&diag, file, line,
             "joint " + text::quoteField(name) + " is not a joint of the skeleton (" +
                 std::to_string(joints.size()) + " joints; a line may also name one by index)");
        return -1;
    }
    if (hit + 1 != byName.end() && (hit + 1)->first == name) {
        fail(&diag, file, line,
             "joint name " + text::quoteField(name) + " is not unique: joints " +
                 std::to_string(hit->second) + " and " + std::to_string((hit + 1)->second) +
                 " have it; name the joint by index");
        return -1;
    }
    return hit->second;
}

}  // namespace

bool parsePose(std::string_view text, std::string_view fileName,
               const std::vector<PoseJoint>& joints, Pose& out, Diagnostic& diag) {
    const std::string file(fileName);
    Pose pose;
    pose.angles.assign(joints.size(), glm::vec3(0.0f));
    std::vector<std::pair<std::string_view, int>> byName;
    text::LineScanner scan(text, fileName, 4096);
    while (scan.next(diag)) {
        const int line = scan.lineNumber();
        if (scan.fieldCount() < 4) {
            return fail(&diag, file, line,
                        "expected 4 fields 'joint angleX angleY angleZ', found " +
                            std::to_string(scan.fieldCount()));
        }
        const int joint = poseJoint(scan, joints, byName, file, diag);
        if (joint < 0) {
            return false;
        }
        static const char* const kNames[] = {"angleX", "angleY", "angleZ"};
        static const Channel kAxes[] = {Channel::kXrotation, Channel::kYrotation,
                                        Channel::kZrotation};
        const std::size_t first = scan.fieldCount() - 3;
        glm::vec3 angles;
        for (int k = 0; k < 3; ++k) {
            const std::string_view field = scan.field(first + static_cast<std::size_t>(k));
            const NumberError e = text::parseFloat(field, angles[k]);
            if (e != NumberError::kNone) {
                return fail(&diag, file, line,
                            "field " + std::to_string(first + static_cast<std::size_t>(k) + 1) +
                                " (" + kNames[k] + ") " + text::quoteField(field) + " " +
                                text::describe(e));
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
    }
    if (scan.error()) {
        return false;
    }
    out = std::move(pose);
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

std::string formatPose(const Pose& pose) {
    std::string s =
        "# joint angleX angleY angleZ (degrees, composed in each joint's channel order; "
        ".skel joints: R = Rz * Ry * Rx)\n";
    for (std::size_t i = 0; i < pose.angles.size(); ++i) {
        const glm::vec3& a = pose.angles[i];
        s += std::to_string(i) + ' ' + shortestFloat(a.x) + ' ' + shortestFloat(a.y) + ' ' +
             shortestFloat(a.z) + '\n';
    }
    return s;
}

}  // namespace skel
