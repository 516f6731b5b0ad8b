// The 'c' dialogue: tokens read across lines as `cin >>` does, joints by
// index or name, cancelling, wrapping, joints that cannot turn, a repeated
// 'c', and every bad answer ending it with a message and no command.
#include "app/PosePrompt.h"

#include "TestUtil.h"
#include "skeleton/model/SkeletalModel.h"

using skel::app::PosePrompt;

namespace {

// Feeds the lines in turn; returns the last reply.
PosePrompt::Reply feed(PosePrompt& p, const std::vector<const char*>& lines) {
    PosePrompt::Reply r;
    for (const char* line : lines) {
        r = p.answer(line);
    }
    return r;
}

// A BVH-like skeleton: Hips turns about all three axes, Chest only about z,
// Head is shared by two joints, and an End Site.
std::vector<PosePrompt::JointInfo> figure() {
    std::vector<PosePrompt::JointInfo> j(5);
    j[0].name = "Hips";
    j[0].angles = glm::vec3(1, 2, 3);
    j[1].name = "Chest";
    j[1].axes[0] = j[1].axes[1] = false;
    j[2].name = "Head";
    j[3].name = "Head";
    j[4].name = "Left Hand";
    j[4].axes[0] = j[4].axes[1] = j[4].axes[2] = false;
    j[4].endSite = true;
    return j;
}

}  // namespace

TEST(PosePrompt, AsksForAJointThenItsAngles) {
    PosePrompt p;
    EXPECT_EQ(p.start(13),
              "Enter a joint index (0..12) or name, optionally followed by angles X Y Z in "
              "degrees: ");
    EXPECT_TRUE(p.active());
    PosePrompt::Reply r = p.answer("3");
    EXPECT_FALSE(r.command);
    EXPECT_EQ(r.text, "Enter angles X Y Z in degrees for joint 3 (now 0 0 0): ");
    EXPECT_EQ(p.pendingJoint(), 3);
    r = p.answer("  -20\t0 -55.5 ");
    ASSERT_TRUE(r.command);
    EXPECT_EQ(r.command->joint, 3);
    EXPECT_EQ(r.command->angles, glm::vec3(-20, 0, -55.5f));
    EXPECT_EQ(r.text, "Joint 3 set to -20 0 -55.5.\n");
    EXPECT_FALSE(p.active());
}

TEST(PosePrompt, AcceptsAllFourNumbersOnOneLine) {
    PosePrompt p;
    p.start(5);
    const PosePrompt::Reply r = p.answer("4 1e1 +2 .5\r");
    ASSERT_TRUE(r.command);
    EXPECT_EQ(r.command->joint, 4);
    EXPECT_EQ(r.command->angles, glm::vec3(10, 2, 0.5f));
}

TEST(PosePrompt, ReadsOneNumberPerLineAsCinDoes) {
    PosePrompt p;
    p.start(13);
    EXPECT_EQ(p.answer("6").text, "Enter angles X Y Z in degrees for joint 6 (now 0 0 0): ");
    EXPECT_EQ(p.answer("-45").text, "Enter angles Y Z in degrees for joint 6 (now 0 0 0): ");
    EXPECT_EQ(p.answer("0").text, "Enter angle Z in degrees for joint 6 (now 0 0 0): ");
    const PosePrompt::Reply r = p.answer("0");
    ASSERT_TRUE(r.command);
    EXPECT_EQ(r.command->joint, 6);
    EXPECT_EQ(r.command->angles, glm::vec3(-45, 0, 0));
    EXPECT_EQ(r.text, "Joint 6 set to -45 0 0.\n");
}

TEST(PosePrompt, AnySplitOverLinesGivesTheSameCommand) {
    const std::vector<std::vector<const char*>> splits = {
        {"6 -45 0 0"},
        {"6", "-45 0 0"},
        {"6 -45", "0 0"},
        {"6 -45 0", "0"},
        {"6", "-45", "0 0"},
        {"\t6  ", " -45", "0\t0 \r"},
        {"6", "-45", "", "0", "", "0"},
    };
    for (const auto& lines : splits) {
        PosePrompt p;
        p.start(13);
        PosePrompt::Reply r;
        for (std::size_t i = 0; i < lines.size(); ++i) {
            r = p.answer(lines[i]);
            EXPECT_EQ(r.command.has_value(), i + 1 == lines.size()) << lines[i];
        }
        ASSERT_TRUE(r.command) << lines[0];
        EXPECT_EQ(r.command->joint, 6);
        EXPECT_EQ(r.command->angles, glm::vec3(-45, 0, 0));
        EXPECT_FALSE(p.active());
    }
}

TEST(PosePrompt, AnEmptyLineInTheMiddleOfTheAnglesAsksAgain) {
    PosePrompt p;
    p.start(13);
    p.answer("6 -45");
    const PosePrompt::Reply r = p.answer("   ");
    EXPECT_FALSE(r.command);
    EXPECT_EQ(r.text, "Enter angles Y Z in degrees for joint 6 (now 0 0 0): ");
    EXPECT_TRUE(p.active());
}

TEST(PosePrompt, AnEmptyAnswerCancels) {
    for (const auto& lines : std::vector<std::vector<const char*>>{{""}, {" \t\r"}, {"3", ""}}) {
        PosePrompt p;
        p.start(13);
        const PosePrompt::Reply r = feed(p, lines);
        EXPECT_FALSE(r.command);
        EXPECT_EQ(r.text, "Cancelled; nothing changed.\n");
        EXPECT_EQ(r.text.find("error"), std::string::npos);
        EXPECT_FALSE(p.active());
    }
}

TEST(PosePrompt, ShowsTheJointsAnglesNow) {
    PosePrompt p;
    std::vector<PosePrompt::JointInfo> joints(5);
    joints[1].name = "joint1";
    joints[1].angles = glm::vec3(10, -2.5f, 0);
    p.start(joints);
    EXPECT_EQ(p.answer("1").text, "Enter angles X Y Z in degrees for joint 1 (now 10 -2.5 0): ");
}

TEST(PosePrompt, NamesAJointByItsName) {
    PosePrompt p;
    p.start(figure());
    PosePrompt::Reply r = p.answer("Hips");
    EXPECT_EQ(r.text, "Enter angles X Y Z in degrees for joint 0 (Hips; now 1 2 3): ");
    EXPECT_EQ(p.status(), "waiting for the terminal: angles X Y Z for joint 0 (Hips)");
    r = p.answer("10 20 30");
    ASSERT_TRUE(r.command);
    EXPECT_EQ(r.command->joint, 0);
    EXPECT_EQ(r.text, "Joint 0 (Hips) set to 10 20 30.\n");

    p.start(figure());
    r = p.answer("Chest 0 0 -90");
    ASSERT_TRUE(r.command) << r.text;
    EXPECT_EQ(r.command->joint, 1);

    // A .skel joint's name is joint0, joint1...
    p.start(13);
    r = p.answer("joint12 0 0 5");
    ASSERT_TRUE(r.command) << r.text;
    EXPECT_EQ(r.command->joint, 12);
}

TEST(PosePrompt, WrapsAnglesIntoTheSlidersRange) {
    PosePrompt p;
    p.start(13);
    const PosePrompt::Reply r = p.answer("2 1000 -180 540");
    ASSERT_TRUE(r.command);
    EXPECT_EQ(r.command->angles, glm::vec3(-80, 180, 180));
    EXPECT_EQ(r.text,
              "Joint 2 set to -80 180 180 (wrapped into (-180, 180]: X 1000 -> -80, Y -180 -> "
              "180, Z 540 -> 180).\n");

    EXPECT_EQ(skel::app::wrapDegrees(180.0f), 180.0f);
    EXPECT_EQ(skel::app::wrapDegrees(-179.5f), -179.5f);
    EXPECT_EQ(skel::app::wrapDegrees(360.0f), 0.0f);
    EXPECT_FALSE(std::signbit(skel::app::wrapDegrees(-360.0f)));
    EXPECT_EQ(skel::app::wrapDegrees(-190.0f), 170.0f);
    EXPECT_EQ(skel::app::wrapDegrees(3e38f), skel::app::wrapDegrees(std::fmod(3e38f, 360.0f)));
}

TEST(PosePrompt, JointsThatCannotTurnAreRefusedAtOnce) {
    PosePrompt p;
    p.start(figure());
    PosePrompt::Reply r = p.answer("4");
    EXPECT_FALSE(r.command);
    EXPECT_EQ(r.text,
              "joint 4 (Left Hand) is an End Site, which cannot turn; nothing changed. Press 'c' "
              "in the window to try again.\n");
    EXPECT_FALSE(p.active());

    std::vector<PosePrompt::JointInfo> joints = figure();
    joints[4].endSite = false;
    p.start(joints);
    EXPECT_NE(p.answer("4 0 0 0").text.find("joint 4 (Left Hand) has no rotation channels"),
              std::string::npos);

    // An axis without a channel takes 0 (or a whole turn) only.
    p.start(figure());
    r = p.answer("Chest 0 5 0");
    EXPECT_FALSE(r.command);
    EXPECT_NE(r.text.find("joint 1 (Chest) has no Yrotation channel, so angle Y must be 0"),
              std::string::npos)
        << r.text;
    p.start(figure());
    EXPECT_TRUE(p.answer("Chest 360 0 7").command);
}

TEST(PosePrompt, BadAnswersEndTheDialogueWithoutACommand) {
    const struct {
        std::vector<const char*> lines;
        const char* message;
    } cases[] = {
        {{"abc"}, "no joint is named 'abc' (give an index 0..12 or a name, e.g. 'joint0')"},
        {{"1.5"}, "joint index '1.5' is not an integer"},
        {{"99999999999"}, "joint index '99999999999' is outside the range of an int"},
        {{"13"}, "joint index 13 is out of range (0..12)"},
        {{"-1"}, "joint index -1 is out of range (0..12)"},
        {{"1 2 3 4 5"}, "expected a joint and three angles X Y Z; got 5 values"},
        {{"1", "2 3 4 5 6"}, "expected a joint and three angles X Y Z; got 6 values"},
        {{"1 2", "3 4 5"}, "got 5 values"},
        {{"1 nan 0 0"}, "angle X 'nan' is not a finite number"},
        {{"1", "0 0 1e40"}, "angle Z '1e40' is outside the range of a float"},
        {{"1", "0", "zero 0"}, "angle Y 'zero' is not a number"},
        {{"1 0 0 12deg"}, "angle Z '12deg' is not a number"},
        {{"1", "-inf"}, "angle X '-inf' is not a finite number"},
    };
    for (const auto& c : cases) {
        PosePrompt p;
        p.start(13);
        PosePrompt::Reply r;
        for (std::size_t i = 0; i < c.lines.size(); ++i) {
            r = p.answer(c.lines[i]);
            if (i + 1 < c.lines.size()) {
                ASSERT_TRUE(p.active()) << c.lines[i] << ": " << r.text;
            }
        }
        EXPECT_FALSE(r.command) << c.lines[0];
        EXPECT_NE(r.text.find(c.message), std::string::npos) << c.lines[0] << ": " << r.text;
        EXPECT_NE(r.text.find("; nothing changed"), std::string::npos);
        EXPECT_FALSE(p.active());
        EXPECT_EQ(p.status(), "");
    }
}

TEST(PosePrompt, BadNamesSayWhy) {
    PosePrompt p;
    p.start(figure());
    EXPECT_NE(p.answer("Head 0 0 0")
                  .text.find("joint name 'Head' is not unique: joints 2 and 3 have it; give the "
                             "index"),
              std::string::npos);
    p.start(figure());
    EXPECT_NE(p.answer("Left Hand 0 0 0")
                  .text.find("no joint is named 'Left' (give an index 0..4 or a name, e.g. "
                             "'Hips'; a name with spaces, such as 'Left Hand', is given by its "
                             "index 4)"),
              std::string::npos);
    p.start(figure());
    EXPECT_NE(p.answer("hips").text.find("no joint is named 'hips'"), std::string::npos)
        << "names are case-sensitive, as in .pose files";
}

TEST(PosePrompt, PressingCAgainRemindsOnceAndKeepsWhatWasTyped) {
    PosePrompt p;
    p.start(13);
    p.answer("6 -45");
    EXPECT_EQ(p.start(13),
              "Still waiting for the terminal (an empty line cancels). Enter angles Y Z in degrees "
              "for joint 6 (now 0 0 0): ");
    EXPECT_EQ(p.start(13), "") << "a third 'c' prints nothing";
    EXPECT_EQ(p.answer("0").text, "Enter angle Z in degrees for joint 6 (now 0 0 0): ");
    EXPECT_NE(p.start(13), "") << "after an answer, 'c' reminds again";
    const PosePrompt::Reply r = p.answer("0");
    ASSERT_TRUE(r.command);
    EXPECT_EQ(r.command->angles, glm::vec3(-45, 0, 0));
    // Once it has ended, 'c' starts afresh.
    EXPECT_EQ(p.start(13).rfind("Enter a joint index", 0), 0u);
}

TEST(PosePrompt, StatusSaysWhatTheTerminalWaitsFor) {
    PosePrompt p;
    EXPECT_EQ(p.status(), "");
    p.start(13);
    EXPECT_EQ(p.status(), "waiting for the terminal: joint index or name");
    p.answer("3");
    EXPECT_EQ(p.status(), "waiting for the terminal: angles X Y Z for joint 3");
    p.answer("1 2");
    EXPECT_EQ(p.status(), "waiting for the terminal: angle Z for joint 3");
    p.cancel();
    EXPECT_FALSE(p.active());
    EXPECT_EQ(p.status(), "");
    EXPECT_EQ(p.pendingJoint(), -1);
}

TEST(PosePrompt, LinesOutsideTheDialogueAreNotCommands) {
    PosePrompt p;
    const PosePrompt::Reply r = p.answer("3 10 20 30");
    EXPECT_FALSE(r.command);
    EXPECT_NE(r.text.find("Press 'c'"), std::string::npos);
}

TEST(PosePrompt, NoSkeletonNoDialogue) {
    PosePrompt p;
    EXPECT_EQ(p.start(0), "No skeleton is loaded.\n");
    EXPECT_FALSE(p.active());
}

TEST(PosePrompt, TakesTheModelsJoints) {
    SkeletalModel m;
    skel::Diagnostic d;
    ASSERT_TRUE(
        m.loadSkeletonFromText("HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\n"
                               "CHANNELS 6 Xposition Yposition Zposition Zrotation "
                               "Xrotation Yrotation\n"
                               "JOINT Chest\n{\nOFFSET 0 1 0\nCHANNELS 1 Zrotation\n"
                               "End Site\n{\nOFFSET 0 1 0\n}\n}\n}\n"
                               "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 10 20 30 40\n",
                               "t.bvh", &d))
        << d.str();
    const std::vector<PosePrompt::JointInfo> joints = skel::app::promptJoints(m);
    ASSERT_EQ(joints.size(), 3u);
    EXPECT_EQ(joints[0].name, "Hips");
    EXPECT_EQ(joints[0].angles, glm::vec3(20, 30, 10));
    EXPECT_TRUE(joints[0].axes[0] && joints[0].axes[1] && joints[0].axes[2]);
    EXPECT_EQ(joints[1].name, "Chest");
    EXPECT_FALSE(joints[1].axes[0] || joints[1].axes[1]);
    EXPECT_TRUE(joints[1].axes[2]);
    EXPECT_EQ(joints[1].angles, glm::vec3(0, 0, 40));
    EXPECT_TRUE(joints[2].endSite);
    EXPECT_FALSE(joints[2].axes[0] || joints[2].axes[1] || joints[2].axes[2]);

    // What the prompt returns, the model takes.
    PosePrompt p;
    p.start(joints);
    const PosePrompt::Reply r = p.answer("Chest 0 0 370");
    ASSERT_TRUE(r.command) << r.text;
    EXPECT_TRUE(m.setJointTransform(r.command->joint, r.command->angles.x, r.command->angles.y,
                                    r.command->angles.z, &d))
        << d.str();
    EXPECT_EQ(m.jointAngles(1), glm::vec3(0, 0, 10));
}
