// Pose: the joint angles of a skeleton, and the .pose text format.
//
// Format: one line per joint,   joint angleX angleY angleZ
//   joint: its index, or its name (a name of several words single-spaced);
//   angles: its X, Y and Z rotation channel values in degrees, composed in
//   the joint's own order; for a .skel joint R = Rz(angleZ) * Ry(angleY) *
//   Rx(angleX) (Blender's "XYZ Euler"). `#` comments and blank lines are
//   allowed; when a joint appears twice the later line wins; joints not
//   listed are at rest. A saved pose starts with a header comment naming its
//   skeleton (PoseOrigin below). Lines and numbers are read as in a .skel
//   file (SkelFile.h, Fields.h).
// Parsing validates the whole file before anything is applied.
#pragma once

#include <cstddef>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "skeleton/formats/Diagnostic.h"
#include "skeleton/model/Channels.h"

namespace skel {

inline constexpr std::size_t kMaxPoseFileBytes = std::size_t{64} << 20;  // 64 MiB

struct Pose {
    // Euler angles in degrees (x, y, z), one per joint, index i = joint i.
    std::vector<glm::vec3> angles;

    bool operator==(const Pose& other) const { return angles == other.angles; }
    bool operator!=(const Pose& other) const { return !(*this == other); }
};

// R = Rz(z) * Ry(y) * Rx(x), angles in degrees.
glm::mat3 eulerXYZDegrees(const glm::vec3& degrees);

// What a .pose file is read against: each joint's name, the channels that
// say which angles it takes, and whether it is an End Site.
struct PoseJoint {
    std::string_view name;
    ChannelList channels = skelChannels();
    bool endSite = false;
};

// Parses .pose text for a skeleton of these joints (index i = joint i). A
// name must be unique in the skeleton; an angle for an axis a joint has no
// channel of must be 0. On failure returns false, fills diag and leaves `out`
// untouched.
bool parsePose(std::string_view text, std::string_view fileName,
               const std::vector<PoseJoint>& joints, Pose& out, Diagnostic& diag);

// The same for a .skel skeleton of jointCount joints, named joint0, joint1...
bool parsePose(std::string_view text, std::string_view fileName, std::size_t jointCount, Pose& out,
               Diagnostic& diag);

// parsePose on text that arrives in pieces, as a file is read: each line is
// checked when it is complete, so a bad line stops the reading there. The
// same pose and messages as parsePose on the whole text. `joints` must
// outlive the parser.
class PoseParser {
  public:
    PoseParser(std::string_view fileName, const std::vector<PoseJoint>& joints);
    PoseParser(const PoseParser&) = delete;
    PoseParser& operator=(const PoseParser&) = delete;
    ~PoseParser();

    // The next piece of the text, cut anywhere; false on an error (diag filled).
    bool feed(std::string_view piece, Diagnostic& diag);
    // The end of the text. On failure fills diag and leaves `out` untouched.
    bool finish(Pose& out, Diagnostic& diag);

  private:
    struct Lines;
    std::unique_ptr<Lines> m_lines;  // The lines read so far.
};

// .pose text for `pose`, one line per joint, numbers in the shortest form that
// reads back to the same float. parsePose(formatPose(p)) == p. Given the name
// of the skeleton the pose is of, the text starts with its header,
// poseHeader(skeleton, pose.angles.size()). Given the joints' names (one
// per joint), each line ends with its joint's name as a comment.
std::string formatPose(const Pose& pose, std::string_view skeleton = {},
                       const std::vector<std::string>* names = nullptr);

// The skeleton a saved pose records in its header, the comment line
//   # pose for NAME (N joints)
// which readers that do not know it skip like any comment.
struct PoseOrigin {
    std::string skeleton;        // NAME, as poseSkeletonName gave it.
    std::size_t jointCount = 0;  // N.
    int line = 0;                // The header's line; 0 when the text has none.
};

// The name a pose records for a skeleton loaded as `source` (a path or a
// name): the file name without its folders, control characters as '?'.
std::string poseSkeletonName(std::string_view source);

// The header line, with its newline, for a skeleton loaded as `source`.
std::string poseHeader(std::string_view source, std::size_t jointCount);

// The header among the comment and blank lines before the first joint line;
// line 0 when there is none (or it is malformed: then it is a comment).
PoseOrigin findPoseOrigin(std::string_view text);

// The shortest decimal text that reads back to exactly `value`.
std::string shortestFloat(float value);

}  // namespace skel
