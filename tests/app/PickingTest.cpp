// Picking: a ray through a projected joint centre hits it; the nearer of two
// joints on one ray wins; a miss is -1; small joints keep a few pixels of
// hit radius.
#include "app/Picking.h"

#include <random>

#include "TestUtil.h"
#include "skeleton/model/SkeletalModel.h"

using skel::app::PickInput;
using skel::app::pickJoint;
using skel::app::projectToScreen;

namespace {

PickInput input(const std::vector<glm::mat4>& joints, skel::render::ViewState view = {}) {
    PickInput in;
    in.joints = joints.data();
    in.jointCount = joints.size();
    in.view = view;
    in.pivot = joints.empty() ? glm::vec3(0) : glm::vec3(joints[0][3]);
    return in;
}

glm::mat4 at(float x, float y, float z) {
    glm::mat4 m(1.0f);
    m[3] = glm::vec4(x, y, z, 1);
    return m;
}

}  // namespace

TEST(Picking, RayThroughAProjectedCentreHitsThatJoint) {
    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeleton(skeltest::dataPath("human.skel").c_str()));
    m.computeTransforms();
    const auto view = skel::render::viewFromEuler({15, -40, 5}, 1.3f);
    const PickInput in = input(m.jointMatList, view);
    for (std::size_t i = 0; i < m.jointCount(); ++i) {
        const glm::vec3 p = projectToScreen(in, glm::vec3(m.jointMatList[i][3]));
        const int hit = pickJoint(in, glm::vec2(p));
        // Joints can overlap on screen; then the hit one is at least as near.
        ASSERT_GE(hit, 0) << "joint " << i;
        if (hit != static_cast<int>(i)) {
            const glm::vec3 q = projectToScreen(in, glm::vec3(m.jointMatList[hit][3]));
            EXPECT_LE(q.z, p.z + 0.05f) << i << " hidden by " << hit;
        }
    }
}

TEST(Picking, TheNearerOfTwoJointsOnOneRayWins) {
    // Both on the eye's axis: joint 1 is nearer the eye (z = 0.5 vs -0.5).
    const std::vector<glm::mat4> joints = {at(0, 0, -0.5f), at(0, 0, 0.5f)};
    EXPECT_EQ(pickJoint(input(joints), {400, 300}), 1);
    const std::vector<glm::mat4> swapped = {at(0, 0, 0.5f), at(0, 0, -0.5f)};
    EXPECT_EQ(pickJoint(input(swapped), {400, 300}), 0);
}

TEST(Picking, MissesAreMinusOne) {
    const std::vector<glm::mat4> joints = {at(0, 0, 0)};
    EXPECT_EQ(pickJoint(input(joints), {50, 50}), -1);
    EXPECT_EQ(pickJoint(input({}), {400, 300}), -1);
}

TEST(Picking, HitRadiusIsTheSphereOrAFewPixelsWhicheverIsBigger) {
    const std::vector<glm::mat4> joints = {at(0, 0, 0)};
    // At depth 2.5 a sphere of radius 0.02 is about 5.8 px; zoomed out to 0.1
    // it is under a pixel, yet clicks within kMinHitPixels still hit.
    const PickInput near = input(joints);
    const glm::vec3 c = projectToScreen(near, glm::vec3(0));
    EXPECT_EQ(pickJoint(near, glm::vec2(c) + glm::vec2(5.0f, 0)), 0);
    EXPECT_EQ(pickJoint(near, glm::vec2(c) + glm::vec2(8.0f, 0)), -1);
    const PickInput far = input(joints, skel::render::viewFromEuler({0, 0, 0}, 0.1f));
    EXPECT_EQ(pickJoint(far, glm::vec2(c) + glm::vec2(skel::app::kMinHitPixels - 0.5f, 0)), 0);
    EXPECT_EQ(pickJoint(far, glm::vec2(c) + glm::vec2(skel::app::kMinHitPixels + 1.0f, 0)), -1);
    // Zoomed in, the sphere itself is the target: 12x radius ~ 70 px.
    const PickInput big = input(joints, skel::render::viewFromEuler({0, 0, 0}, 12.0f));
    EXPECT_EQ(pickJoint(big, glm::vec2(c) + glm::vec2(60.0f, 0)), 0);
}

TEST(Picking, ProjectionMatchesTheCamera) {
    const std::vector<glm::mat4> joints = {at(0, 0, 0)};
    const glm::vec3 p = projectToScreen(input(joints), glm::vec3(0, 0.24f, 0.5f));
    EXPECT_NEAR(p.x, 400.0f, 1e-3f);
    EXPECT_NEAR(p.y, 300.0f - 0.24f / (2.0f * std::tan(glm::radians(22.5f))) * 300.0f, 1e-2f);
    EXPECT_NEAR(p.z, 2.0f, 1e-5f);
}

// A point dragged on the plane facing the camera lands under the cursor, at
// the depth it started from, for any view and fit.
TEST(Picking, APointUnderTheCursorProjectsBackToItAtTheSameDepth) {
    std::mt19937 rng(32);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int trial = 0; trial < 200; ++trial) {
        skel::app::PickInput in;
        in.view = skel::render::viewFromEuler({u(rng) * 180, u(rng) * 180, u(rng) * 180},
                                              1.0f + 0.5f * u(rng));
        in.fit = skel::render::fitToAssignmentFigure(2.0f + u(rng), glm::vec3(u(rng)),
                                                     skel::render::UpAxis::kZ);
        in.pivot = glm::vec3(u(rng), u(rng), u(rng)) * 0.2f;
        const glm::vec3 world(u(rng), u(rng), u(rng));
        const glm::vec3 start = skel::app::projectToScreen(in, world);
        ASSERT_GT(start.z, 0.0f);
        const glm::vec2 cursor(400.0f + 300.0f * u(rng), 300.0f + 250.0f * u(rng));
        const glm::vec3 moved = skel::app::pointUnderCursor(in, cursor, world);
        const glm::vec3 back = skel::app::projectToScreen(in, moved);
        EXPECT_NEAR(back.x, cursor.x, 1e-2f);
        EXPECT_NEAR(back.y, cursor.y, 1e-2f);
        EXPECT_NEAR(back.z, start.z, 1e-4f * start.z);
    }
}
