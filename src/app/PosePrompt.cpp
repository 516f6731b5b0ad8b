#include "app/PosePrompt.h"

#include "skeleton/Pose.h"
#include "skeleton/TextScan.h"

namespace skel::app {

namespace {

// Splits a typed line into fields with the same scanner the files use.
struct Fields {
    std::size_t count = 0;
    std::string_view field[4];
};

Fields split(std::string_view line) {
    Fields f;
    Diagnostic unused;
    text::LineScanner scan(line, "input", 4096);
    if (scan.next(unused)) {
        f.count = scan.fieldCount();
        for (std::size_t i = 0; i < f.count && i < 4; ++i) {
            f.field[i] = scan.field(i);
        }
    }
    return f;
}

}  // namespace

std::string PosePrompt::start(std::size_t jointCount) {
    m_jointCount = jointCount;
    m_joint = -1;
    if (jointCount == 0) {
        m_step = Step::kIdle;
        return "No skeleton is loaded.\n";
    }
    m_step = Step::kJoint;
    return "Enter a joint index (0.." + std::to_string(jointCount - 1) +
           "), optionally followed by angles X Y Z in degrees: ";
}

std::string PosePrompt::anglesQuestion(const glm::vec3& current) const {
    return "Enter angles X Y Z in degrees for joint " + std::to_string(m_joint) + " (now " +
           shortestFloat(current.x) + " " + shortestFloat(current.y) + " " +
           shortestFloat(current.z) + "): ";
}

PosePrompt::Reply PosePrompt::fail(const std::string& why) {
    m_step = Step::kIdle;
    return {why + "; nothing changed. Press 'c' in the window to try again.\n", std::nullopt};
}

PosePrompt::Reply PosePrompt::answer(std::string_view line, const glm::vec3& currentAngles) {
    const Fields f = split(line);
    std::size_t next = 0;
    if (m_step == Step::kJoint) {
        if (f.count != 1 && f.count != 4) {
            return fail("expected a joint index, or an index and three angles; got " +
                        std::to_string(f.count) + " values");
        }
        int joint = 0;
        const text::NumberError e = text::parseInt(f.field[0], joint);
        if (e != text::NumberError::kNone) {
            return fail("joint index " + text::quoteField(f.field[0]) + " " + text::describe(e));
        }
        if (joint < 0 || static_cast<std::size_t>(joint) >= m_jointCount) {
            return fail("joint index " + std::to_string(joint) + " is out of range (0.." +
                        std::to_string(m_jointCount - 1) + ")");
        }
        m_joint = joint;
        if (f.count == 1) {
            m_step = Step::kAngles;
            return {anglesQuestion(currentAngles), std::nullopt};
        }
        next = 1;
    } else if (m_step == Step::kAngles) {
        if (f.count != 3) {
            return fail("expected three angles X Y Z; got " + std::to_string(f.count) + " values");
        }
    } else {
        return {"Press 'c' in the window to change a joint's angles.\n", std::nullopt};
    }
    static const char* const kNames[] = {"X", "Y", "Z"};
    glm::vec3 angles;
    for (int k = 0; k < 3; ++k) {
        const std::string_view field = f.field[next + static_cast<std::size_t>(k)];
        const text::NumberError e = text::parseFloat(field, angles[k]);
        if (e != text::NumberError::kNone) {
            return fail(std::string("angle ") + kNames[k] + " " + text::quoteField(field) + " " +
                        text::describe(e));
        }
    }
    m_step = Step::kIdle;
    return {"Joint " + std::to_string(m_joint) + " set to " + shortestFloat(angles.x) + " " +
                shortestFloat(angles.y) + " " + shortestFloat(angles.z) + ".\n",
            Command{m_joint, angles}};
}

}  // namespace skel::app
