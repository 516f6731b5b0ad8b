// PosePrompt: the 'c' key's terminal dialogue (section 3.3), as a pure state
// machine. start() asks for a joint index; the answer may be the index alone
// (then it asks for the three angles) or all four numbers on one line. Each
// answer returns the text to print and, once complete and valid, the joint
// and angles to apply with setJointTransform. Bad input ends the dialogue
// with a message and changes nothing.
#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace skel::app {

class PosePrompt {
  public:
    struct Command {
        int joint;
        glm::vec3 angles;  // degrees
    };
    struct Reply {
        std::string text;                // To print (ends without a newline when it asks).
        std::optional<Command> command;  // Set when the dialogue completed validly.
    };

    // Starts the dialogue for a skeleton of jointCount joints; `current`
    // gives a joint's present angles for the second question.
    std::string start(std::size_t jointCount);
    Reply answer(std::string_view line, const glm::vec3& currentAngles);
    void cancel() { m_step = Step::kIdle; }

    bool active() const { return m_step != Step::kIdle; }
    // The joint chosen at the first question (valid while asking for angles).
    int pendingJoint() const { return m_joint; }

  private:
    enum class Step { kIdle, kJoint, kAngles };
    Reply fail(const std::string& why);
    std::string anglesQuestion(const glm::vec3& current) const;

    Step m_step = Step::kIdle;
    std::size_t m_jointCount = 0;
    int m_joint = -1;
};

}  // namespace skel::app
