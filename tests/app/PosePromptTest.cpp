// The 'c' dialogue: both answer forms, and every bad answer ends it with a
// message and no command.
#include "app/PosePrompt.h"

#include "TestUtil.h"

using skel::app::PosePrompt;

TEST(PosePrompt, AsksForAJointThenItsAngles) {
    PosePrompt p;
    EXPECT_EQ(p.start(13),
              "Enter a joint index (0..12), optionally followed by angles X Y Z in degrees: ");
    EXPECT_TRUE(p.active());
    PosePrompt::Reply r = p.answer("3", glm::vec3(0));
    EXPECT_FALSE(r.command);
    EXPECT_EQ(r.text, "Enter angles X Y Z in degrees for joint 3 (now 0 0 0): ");
    EXPECT_EQ(p.pendingJoint(), 3);
    r = p.answer("  -20\t0 -55.5 ", glm::vec3(0));
    ASSERT_TRUE(r.command);
    EXPECT_EQ(r.command->joint, 3);
    EXPECT_EQ(r.command->angles, glm::vec3(-20, 0, -55.5f));
    EXPECT_EQ(r.text, "Joint 3 set to -20 0 -55.5.\n");
    EXPECT_FALSE(p.active());
}

TEST(PosePrompt, AcceptsAllFourNumbersAtOnce) {
    PosePrompt p;
    p.start(5);
    const PosePrompt::Reply r = p.answer("4 1e1 +2 .5\r", glm::vec3(0));
    ASSERT_TRUE(r.command);
    EXPECT_EQ(r.command->joint, 4);
    EXPECT_EQ(r.command->angles, glm::vec3(10, 2, 0.5f));
}

TEST(PosePrompt, ShowsTheCurrentAngles) {
    PosePrompt p;
    p.start(5);
    EXPECT_EQ(p.answer("1", glm::vec3(10, -2.5f, 0)).text,
              "Enter angles X Y Z in degrees for joint 1 (now 10 -2.5 0): ");
}

TEST(PosePrompt, BadAnswersEndTheDialogueWithoutACommand) {
    const struct {
        const char* first;
        const char* second;  // nullptr: the first answer already fails
        const char* message;
    } cases[] = {
        {"abc", nullptr, "joint index 'abc' is not a number"},
        {"", nullptr, "got 0 values"},
        {"1.5", nullptr, "joint index '1.5' is not an integer"},
        {"13", nullptr, "joint index 13 is out of range (0..12)"},
        {"-1", nullptr, "joint index -1 is out of range"},
        {"1 2", nullptr, "got 2 values"},
        {"1 2 3 4 5", nullptr, "got 5 values"},
        {"1 nan 0 0", nullptr, "angle X 'nan' is not a finite number"},
        {"1", "0 0", "expected three angles X Y Z; got 2 values"},
        {"1", "0 0 1e40", "angle Z '1e40' is outside the range of a float"},
        {"1", "0 zero 0", "angle Y 'zero' is not a number"},
    };
    for (const auto& c : cases) {
        PosePrompt p;
        p.start(13);
        PosePrompt::Reply r = p.answer(c.first, glm::vec3(0));
        if (c.second) {
            ASSERT_FALSE(r.command);
            r = p.answer(c.second, glm::vec3(0));
        }
        EXPECT_FALSE(r.command) << c.first;
        EXPECT_NE(r.text.find(c.message), std::string::npos) << c.first << ": " << r.text;
        EXPECT_NE(r.text.find("nothing changed"), std::string::npos);
        EXPECT_FALSE(p.active());
    }
}

TEST(PosePrompt, LinesOutsideTheDialogueAreNotCommands) {
    PosePrompt p;
    const PosePrompt::Reply r = p.answer("3 10 20 30", glm::vec3(0));
    EXPECT_FALSE(r.command);
    EXPECT_NE(r.text.find("Press 'c'"), std::string::npos);
}

TEST(PosePrompt, NoSkeletonNoDialogue) {
    PosePrompt p;
    EXPECT_EQ(p.start(0), "No skeleton is loaded.\n");
    EXPECT_FALSE(p.active());
}
