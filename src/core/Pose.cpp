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

bool parsePose(std::string_view text, std::string_view fileName, std::size_t jointCount, Pose& out,
               Diagnostic& diag) {
    const std::string file(fileName);
    Pose pose;
    pose.angles.assign(jointCount, glm::vec3(0.0f));
    text::LineScanner scan(text, fileName, 4096);
    while (scan.next(diag)) {
        const int line = scan.lineNumber();
        if (scan.fieldCount() != 4) {
            return fail(&diag, file, line,
                        "expected 4 fields 'joint angleX angleY angleZ', found " +
                            std::to_string(scan.fieldCount()));
        }
        int joint = 0;
        const NumberError je = text::parseInt(scan.field(0), joint);
        if (je != NumberError::kNone) {
            return fail(
                &diag, file, line,
                "field 1 (joint) " + text::quoteField(scan.field(0)) + " " + text::describe(je));
        }
        if (joint < 0 || static_cast<std::size_t>(joint) >= jointCount) {
            return fail(&diag, file, line,
                        "joint index " + std::to_string(joint) +
                            " is out of range: the skeleton has " + std::to_string(jointCount) +
                            " joints (0.." + std::to_string(static_cast<long>(jointCount) - 1) +
                            ")");
        }
        static const char* const kNames[] = {"angleX", "angleY", "angleZ"};
        glm::vec3 angles;
        for (int k = 0; k < 3; ++k) {
            const NumberError e = text::parseFloat(scan.field(k + 1), angles[k]);
            if (e != NumberError::kNone) {
                return fail(&diag, file, line,
                            "field " + std::to_string(k + 2) + " (" + kNames[k] + ") " +
                                text::quoteField(scan.field(k + 1)) + " " + text::describe(e));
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

std::string shortestFloat(float value) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, value);
    return std::string(buf, res.ptr);
}

std::string formatPose(const Pose& pose) {
    std::string s = "# joint angleX angleY angleZ (degrees, R = Rz * Ry * Rx)\n";
    for (std::size_t i = 0; i < pose.angles.size(); ++i) {
        const glm::vec3& a = pose.angles[i];
        s += std::to_string(i) + ' ' + shortestFloat(a.x) + ' ' + shortestFloat(a.y) + ' ' +
             shortestFloat(a.z) + '\n';
    }
    return s;
}

}  // namespace skel
