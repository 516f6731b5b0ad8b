// Ctrl-drag joint turning: the swept angle, and the turn about the view axis
// expressed back in the joint's own Euler angles.
#include "app/JointDrag.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <glm/gtc/constants.hpp>
#include "TestUtil.h"
#include "skeleton/formats/Pose.h"

using skel::app::sweptAngle;
using skel::app::twistJoint;

TEST(JointDrag, SweptAngleIsCounterClockwiseOnScreen) {
    const glm::vec2 c(100, 100);
    // From right of centre to above it (y down): a quarter turn anticlockwise.
    EXPECT_NEAR(sweptAngle(c, {150, 100}, {100, 50}), glm::half_pi<float>(), 1e-5f);
    EXPECT_NEAR(sweptAngle(c, {100, 50}, {150, 100}), -glm::half_pi<float>(), 1e-5f);
    EXPECT_EQ(sweptAngle(c, c, {150, 100}), 0.0f) << "no angle from the centre itself";
}

TEST(JointDrag, UnrotatedViewTurnsAboutWorldZ) {
    const glm::vec3 a = twistJoint(glm::mat3(1.0f), skel::skelChannels(), glm::vec3(0, 0, 30),
                                   glm::mat3(1.0f), glm::radians(20.0f));
    EXPECT_TRUE(skeltest::near(a, glm::vec3(0, 0, 50), 1e-3f));
}

// For every rotation order a joint's channels may list, the turn is about
// the view axis in world space.
TEST(JointDrag, TurnIsAboutTheViewAxisInWorldWhateverTheParentViewAndOrder) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(-170.0f, 170.0f);
    using skel::Channel;
    const Channel orders[6][3] = {{Channel::kZrotation, Channel::kYrotation, Channel::kXrotation},
                                  {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation},
                                  {Channel::kYrotation, Channel::kXrotation, Channel::kZrotation},
                                  {Channel::kYrotation, Channel::kZrotation, Channel::kXrotation},
                                  {Channel::kXrotation, Channel::kYrotation, Channel::kZrotation},
                                  {Channel::kXrotation, Channel::kZrotation, Channel::kYrotation}};
    for (int i = 0; i < 600; ++i) {
        skel::ChannelList channels;
        for (const Channel c : orders[i % 6]) {
            channels.list[channels.count++] = c;
        }
        const glm::mat3 parent = skel::eulerXYZDegrees({u(rng), u(rng) * 0.5f, u(rng)});
        const glm::vec3 angles(u(rng), u(rng) * 0.5f, u(rng));
        const glm::mat3 view = skel::eulerXYZDegrees({u(rng), u(rng) * 0.5f, u(rng)});
        const float turn = glm::radians(u(rng) * 0.2f);
        const glm::vec3 out = twistJoint(parent, channels, angles, view, turn);
        // In view space, the joint's world rotation turned about +z by `turn`.
        const glm::mat3 before = view * parent * skel::rotationDegrees(channels, angles);
        const glm::mat3 after = view * parent * skel::rotationDegrees(channels, out);
        const glm::mat3 expected =
            glm::mat3(glm::rotate(glm::mat4(1.0f), turn, glm::vec3(0, 0, 1))) * before;
        for (int c = 0; c < 3; ++c) {
            ASSERT_TRUE(skeltest::near(after[c], expected[c], 2e-3f)) << i;
        }
    }
}
