#include "app/PosePrompt.h"

#include <cmath>

#include "skeleton/formats/Diagnostic.h"
#include "skeleton/formats/Fields.h"
#include "skeleton/formats/Pose.h"
#include "skeleton/model/JointNames.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel::app {

namespace {

const char* const kAxisNames[] = {"X", "Y", "Z"};
const char* const kChannelNames[] = {"Xrotation", "Yrotation", "Zrotation"};

// Whitespace as `std::cin >>` skips it.
bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i])) {
            ++i;
        }
        const std::size_t begin = i;
        while (i < line.size() && !isSpace(line[i])) {
            ++i;
        }
        if (i > begin) {
            out.push_back(line.substr(begin, i - begin));
        }
    }
    return out;
}

std::string range(std::size_t jointCount) {
    return "0.." + std::to_string(jointCount - 1);
}

}  // namespace

std::vector<PosePrompt::JointInfo> promptJoints(const SkeletalModel& model) {
    static const Channel kAxes[] = {Channel::kXrotation, Channel::kYrotation, Channel::kZrotation};
    std::vector<PosePrompt::JointInfo> joints(model.jointCount());
    for (std::size_t i = 0; i < joints.size(); ++i) {
        const ::Joint& j = model.joint(i);
        joints[i].name = j.name;
        for (int k = 0; k < 3; ++k) {
            joints[i].axes[k] = j.channels.has(kAxes[k]);
        }
        joints[i].endSite = j.endSite;
        joints[i].angles = model.jointAngles(static_cast<int>(i));
    }
    return joints;
}

std::string PosePrompt::start(std::vector<JointInfo> joints) {
    if (active()) {
        if (m_reminded) {
            return "";
        }
        m_reminded = true;
        return "Still waiting for the terminal (an empty line cancels). " + question();
    }
    m_joints = std::move(joints);
    m_joint = -1;
    m_angleCount = 0;
    m_tokens = 0;
    m_reminded = false;
    if (m_joints.empty()) {
        return "No skeleton is loaded.\n";
    }
    m_step = Step::kJoint;
    return question();
}

std::string PosePrompt::start(std::size_t jointCount) {
    std::vector<JointInfo> joints(jointCount);
    for (std::size_t i = 0; i < jointCount; ++i) {
        joints[i].name = "joint" + std::to_string(i);
    }
    return start(std::move(joints));
}

void PosePrompt::cancel() {
    m_step = Step::kIdle;
    m_joint = -1;
}

std::string PosePrompt::label(int joint) const {
    const std::string& name = m_joints[static_cast<std::size_t>(joint)].name;
    const std::string index = std::to_string(joint);
    return "joint " + index + (name == "joint" + index ? "" : " (" + name + ")");
}

// What the current question asks for: "angles Y Z", "angle Z".
std::string PosePrompt::wanted() const {
    std::string axes;
    for (int k = m_angleCount; k < 3; ++k) {
        axes += std::string(" ") + kAxisNames[k];
    }
    return (m_angleCount == 2 ? "angle" : "angles") + axes;
}

std::string PosePrompt::question() const {
    if (m_step == Step::kJoint) {
        return "Enter a joint index (" + range(m_joints.size()) +
               ") or name, optionally followed by angles X Y Z in degrees: ";
    }
    const JointInfo& j = m_joints[static_cast<std::size_t>(m_joint)];
    const std::string name = j.name == "joint" + std::to_string(m_joint) ? "" : j.name + "; ";
    return "Enter " + wanted() + " in degrees for joint " + std::to_string(m_joint) + " (" + name +
           "now " + shortestFloat(j.angles.x) + " " + shortestFloat(j.angles.y) + " " +
           shortestFloat(j.angles.z) + "): ";
}

std::string PosePrompt::status() const {
    switch (m_step) {
        case Step::kJoint:
            return "waiting for the terminal: joint index or name";
        case Step::kAngles:
            return "waiting for the terminal: " + wanted() + " for " + label(m_joint);
        case Step::kIdle:
            break;
    }
    return "";
}

PosePrompt::Reply PosePrompt::fail(const std::string& why) {
    cancel();
    return {why + "; nothing changed. Press 'c' in the window to try again.\n", std::nullopt};
}

// Resolves a joint name through the core's lookup; false with `why` when
// no joint or more than one has it.
bool PosePrompt::findByName(std::string_view token, int& joint, std::string& why) const {
    std::vector<std::string_view> names;
    names.reserve(m_joints.size());
    for (const JointInfo& j : m_joints) {
        names.emplace_back(j.name);
    }
    const NameMatch match = JointNames(std::move(names)).find(token);
    if (match.unique()) {
        joint = match.first;
        return true;
    }
    if (match.found()) {
        why = "joint name " + text::quoteField(token) + " is not unique: joints " +
              std::to_string(match.first) + " and " + std::to_string(match.second) +
              " have it; give the index";
        return false;
    }
    why = "no joint is named " + text::quoteField(token) + " (give an index " +
          range(m_joints.size()) + " or a name, e.g. " + text::quoteField(m_joints[0].name);
    for (std::size_t i = 0; i < m_joints.size(); ++i) {
        const std::string& name = m_joints[i].name;
        if (name.size() > token.size() && name.compare(0, token.size(), token) == 0 &&
            name[token.size()] == ' ') {
            why += "; a name with spaces, such as " + text::quoteField(name) +
                   ", is given by its index " + std::to_string(i);
            break;
        }
    }
    why += ")";
    return false;
}

// Resolves the joint token (an index, or else a name); false with `why`.
bool PosePrompt::setJoint(std::string_view token, std::string& why) {
    const std::size_t n = m_joints.size();
    int joint = -1;
    const text::NumberError e = text::parseInt(token, joint);
    if (e == text::NumberError::kIntOutOfRange || e == text::NumberError::kNotAnInteger) {
        why = "joint index " + text::quoteField(token) + " " + text::describe(e);
        return false;
    }
    if (e == text::NumberError::kNone) {
        if (joint < 0 || static_cast<std::size_t>(joint) >= n) {
            why = "joint index " + std::to_string(joint) + " is out of range (" + range(n) + ")";
            return false;
        }
    } else if (!findByName(token, joint, why)) {
        return false;
    }
    const JointInfo& j = m_joints[static_cast<std::size_t>(joint)];
    if (!j.axes[0] && !j.axes[1] && !j.axes[2]) {
        why = label(joint) +
              (j.endSite ? " is an End Site, which cannot turn" : " has no rotation channels");
        return false;
    }
    m_joint = joint;
    return true;
}

std::optional<PosePrompt::Reply> PosePrompt::take(std::string_view token) {
    ++m_tokens;
    if (m_step == Step::kJoint) {
        std::string why;
        if (!setJoint(token, why)) {
            return fail(why);
        }
        m_step = Step::kAngles;
        m_angleCount = 0;
        m_angles = glm::vec3(0.0f);
        return std::nullopt;
    }
    const text::NumberError e = text::parseFloat(token, m_angles[m_angleCount]);
    if (e != text::NumberError::kNone) {
        return fail(std::string("angle ") + kAxisNames[m_angleCount] + " " +
                    text::quoteField(token) + " " + text::describe(e));
    }
    ++m_angleCount;
    return std::nullopt;
}

PosePrompt::Reply PosePrompt::finish() {
    const JointInfo& j = m_joints[static_cast<std::size_t>(m_joint)];
    glm::vec3 angles(0.0f);
    std::string wraps;
    for (int k = 0; k < 3; ++k) {
        angles[k] = wrapDegrees(m_angles[k]);
        if (angles[k] != 0.0f && !j.axes[k]) {
            return fail(label(m_joint) + " has no " + kChannelNames[k] + " channel, so angle " +
                        kAxisNames[k] + " must be 0");
        }
        if (angles[k] != m_angles[k]) {
            wraps += std::string(wraps.empty() ? "" : ", ") + kAxisNames[k] + " " +
                     shortestFloat(m_angles[k]) + " -> " + shortestFloat(angles[k]);
        }
    }
    const Command command{m_joint, angles};
    std::string text = "J" + label(m_joint).substr(1) + " set to " + shortestFloat(angles.x) + " " +
                       shortestFloat(angles.y) + " " + shortestFloat(angles.z);
    if (!wraps.empty()) {
        text += " (wrapped into (-180, 180]: " + wraps + ")";
    }
    cancel();
    return {text + ".\n", command};
}

PosePrompt::Reply PosePrompt::answer(std::string_view line) {
    if (!active()) {
        return {"Press 'c' in the window to change a joint's angles.\n", std::nullopt};
    }
    m_reminded = false;
    const std::vector<std::string_view> words = tokens(line);
    if (words.empty()) {
        if (m_step == Step::kJoint || m_angleCount == 0) {
            cancel();
            return {"Cancelled; nothing changed.\n", std::nullopt};
        }
        return {question(), std::nullopt};
    }
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (m_step == Step::kAngles && m_angleCount == 3) {
            return fail("expected a joint and three angles X Y Z; got " +
                        skel::counted(m_tokens + words.size() - i, "value"));
        }
        if (std::optional<Reply> ended = take(words[i])) {
            return *ended;
        }
    }
    if (m_step == Step::kAngles && m_angleCount == 3) {
        return finish();
    }
    return {question(), std::nullopt};
}

}  // namespace skel::app
