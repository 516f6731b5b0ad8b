// PosePrompt: the 'c' key's terminal dialogue (section 3.3), as a pure state
// machine fed one typed line at a time.
//
// It reads whitespace-separated tokens across lines as `std::cin >>` does:
// a joint, then its angles X Y Z in degrees, in any split over lines ("6"
// "-45" "0" "0", or "6 -45 0 0", or "6" "-45 0 0", or "6 -45" "0 0"). After
// each line that leaves the dialogue unfinished it asks for what is still
// missing. The joint is an index or a joint's name (one word; a name with
// spaces is given by index); an unknown or shared name, a bad number, a
// non-finite angle, a joint that cannot turn (an End Site, no rotation
// channels), a nonzero angle for an axis without a channel, or a token past
// the fourth ends the dialogue with a message that names the token, and
// changes nothing. An empty line while nothing has been typed for the
// current question cancels it; an empty line in the middle of the angles asks
// for the rest again. Angles are wrapped into (-180, 180] (1000 becomes -80)
// and the reply says so, so the panel's sliders show what was set.
//
// The window:
//   'c'          text = start(promptJoints(model)); print it when not empty.
//                While a dialogue is active, start() does not restart it: the
//                first repeat returns a one-line reminder with the current
//                question, later repeats "" until a line is answered.
//   each line    Reply r = answer(line); print r.text; when r.command is set,
//                apply it (setJointTransform) as one undoable change.
//   stdin ends,  cancel().
//   new model
//   the panel    shows status() while active(): "waiting for the terminal:
//                joint index or name", "... angles X Y Z for joint 3 (LeftLeg)".
#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "skeleton/model/Channels.h"

class SkeletalModel;

namespace skel::app {

class PosePrompt {
  public:
    // What the dialogue knows of one joint of the skeleton (index i = joint i).
    struct JointInfo {
        std::string name;                   // Its name; a .skel joint's is joint0, joint1...
        bool axes[3] = {true, true, true};  // It has an X, Y, Z rotation channel.
        bool endSite = false;               // A BVH End Site (it has no channels).
        glm::vec3 angles{0.0f};             // Its angles now, which the question shows.
    };
    struct Command {
        int joint;
        glm::vec3 angles;  // Degrees, each in (-180, 180].
    };
    struct Reply {
        std::string text;                // To print (ends without a newline when it asks).
        std::optional<Command> command;  // Set when the dialogue completed validly.
    };

    // Starts the dialogue for a skeleton of these joints and returns the
    // question; while one is active, see the top of this file.
    std::string start(std::vector<JointInfo> joints);
    // The same for joint0..joint(n-1), each with three axes, at rest.
    std::string start(std::size_t jointCount);
    Reply answer(std::string_view line);
    void cancel();

    bool active() const { return m_step != Step::kIdle; }
    // "waiting for the terminal: ..." while active, "" otherwise.
    std::string status() const;
    // The joint chosen, once it is known (-1 before).
    int pendingJoint() const { return m_joint; }

  private:
    enum class Step { kIdle, kJoint, kAngles };
    Reply fail(const std::string& why);
    Reply finish();
    // Takes one token; returns a reply when the dialogue ended with it.
    std::optional<Reply> take(std::string_view token);
    bool setJoint(std::string_view token, std::string& why);
    bool findByName(std::string_view token, int& joint, std::string& why) const;
    std::string label(int joint) const;
    std::string question() const;
    std::string wanted() const;

    Step m_step = Step::kIdle;
    std::vector<JointInfo> m_joints;
    int m_joint = -1;
    int m_angleCount = 0;      // Angles taken so far for m_joint.
    std::size_t m_tokens = 0;  // Tokens taken in this dialogue.
    glm::vec3 m_angles{0.0f};  // As typed.
    bool m_reminded = false;   // start() repeated since the last line.
};

// The dialogue's view of `model`'s joints: names, rotation axes, End Sites
// and current angles.
std::vector<PosePrompt::JointInfo> promptJoints(const SkeletalModel& model);

// `degrees` wrapped into (-180, 180] (the core's one wrap, Channels.h).
using skel::wrapDegrees;

}  // namespace skel::app
