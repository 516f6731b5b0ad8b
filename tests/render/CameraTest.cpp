// Camera and view math: the assignment's camera, and the mouse's model matrix
// turning and scaling about the pivot.
#include "render/Camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include "TestUtil.h"

using namespace skel::render;

namespace {

// Window coordinates (pixels, y down) of a world point.
glm::vec2 project(const glm::mat4& model, const glm::vec3& p, int w, int h) {
    const glm::vec4 clip =
        Camera::projection(float(w) / float(h)) * Camera::view() * model * glm::vec4(p, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * float(w), (0.5f - ndc.y * 0.5f) * float(h)};
}

}  // namespace

TEST(Camera, LooksAtTheOriginFrom2point5) {
    const glm::mat4 v = Camera::view();
    EXPECT_TRUE(skeltest::near(glm::vec3(v * glm::vec4(0, 0, 2.5f, 1)), glm::vec3(0), 1e-6f));
    EXPECT_TRUE(skeltest::near(glm::vec3(v * glm::vec4(0, 1, 0, 0)), glm::vec3(0, 1, 0), 1e-6f));
    EXPECT_EQ(project(glm::mat4(1.0f), glm::vec3(0), 800, 600), glm::vec2(400, 300));
}

TEST(Camera, FortyFiveDegreesVertically) {
    // A point at the top of the frustum at depth 2.5 projects to the top edge.
    const float top = 2.5f * std::tan(glm::radians(22.5f));
    EXPECT_NEAR(project(glm::mat4(1.0f), glm::vec3(0, top, 0), 800, 600).y, 0.0f, 1e-3f);
}

TEST(ViewState, IdentityByDefault) {
    EXPECT_EQ(modelMatrix(ViewState{}, glm::vec3(0.3f, 0.2f, 0.5f)), glm::mat4(1.0f));
}

TEST(ViewState, RotationAndZoomKeepThePivotFixed) {
    const glm::vec3 pivot(0.1f, 0.24f, 0.5f);
    ViewState v = viewFromEuler(glm::vec3(20, -70, 35), 2.5f);
    const glm::mat4 m = modelMatrix(v, pivot);
    EXPECT_TRUE(skeltest::near(glm::vec3(m * glm::vec4(pivot, 1)), pivot, 1e-6f));
    // And scale distances from it by the zoom.
    const glm::vec3 q = pivot + glm::vec3(0, -0.5f, 0);
    EXPECT_NEAR(glm::length(glm::vec3(m * glm::vec4(q, 1)) - pivot), 1.25f, 1e-5f);
}

TEST(ViewState, PanMovesInScreenSpace) {
    ViewState v;
    v.pan = glm::vec2(0.1f, 0);
    const glm::vec2 a = project(glm::mat4(1.0f), glm::vec3(0), 800, 600);
    const glm::vec2 b = project(modelMatrix(v, glm::vec3(0)), glm::vec3(0), 800, 600);
    EXPECT_GT(b.x, a.x);
    EXPECT_NEAR(b.y, a.y, 1e-4f);
}

TEST(ViewState, EulerMatchesPoseConvention) {
    const ViewState v = viewFromEuler(glm::vec3(0, 0, 90), 1.0f);
    EXPECT_TRUE(skeltest::near(v.rotation * glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), 1e-6f));
}

TEST(ViewState, PixelsPerUnitFollowsZoomAndDepth) {
    ViewState v;
    const glm::vec3 pivot(0, 0, 0.5f);  // 2 units from the eye
    const float base = pixelsPerUnitAtPivot(v, pivot, 600);
    EXPECT_NEAR(base, 300.0f / (2.0f * std::tan(glm::radians(22.5f))), 1e-3f);
    v.zoom = 3.0f;
    EXPECT_NEAR(pixelsPerUnitAtPivot(v, pivot, 600), 3.0f * base, 1e-3f);
    // Cross-check against the projection: a unit bar at the pivot's depth.
    const float y0 = project(glm::mat4(1.0f), pivot, 800, 600).y;
    const float y1 = project(glm::mat4(1.0f), pivot + glm::vec3(0, 0.1f, 0), 800, 600).y;
    EXPECT_NEAR((y0 - y1) * 10.0f, base, 0.01f);
}

// A figure of any size and place fits the assignment's human: `size` becomes
// 0.84, `centre` the human's box centre, and `up` +y.
TEST(Fit, ScalesAndCentresAFigureToTheAssignmentsHuman) {
    const Fit fit = fitToAssignmentFigure(170.0f, glm::vec3(300, 85, 0), UpAxis::kY);
    EXPECT_FLOAT_EQ(fit.scale, 0.84f / 170.0f);
    EXPECT_TRUE(skeltest::near(glm::vec3(fit.matrix * glm::vec4(300, 85, 0, 1)),
                               glm::vec3(0, -0.18f, 0.5f), 1e-5f));
    EXPECT_TRUE(skeltest::near(glm::vec3(fit.matrix * glm::vec4(300, 170, 0, 1)),
                               glm::vec3(0, 0.24f, 0.5f), 1e-5f));

    const Fit turned = fitToAssignmentFigure(1.8f, glm::vec3(0, 0, 0.9f), UpAxis::kZ);
    EXPECT_FLOAT_EQ(turned.scale, 0.84f / 1.8f);
    EXPECT_TRUE(skeltest::near(glm::vec3(turned.matrix * glm::vec4(0, 0, 1.8f, 1)),
                               glm::vec3(0, 0.24f, 0.5f), 1e-5f))
        << "the top of a Z-up figure is up";

    EXPECT_EQ(fitToAssignmentFigure(0.0f, glm::vec3(1), UpAxis::kY).matrix, glm::mat4(1.0f));
    EXPECT_EQ(fitToAssignmentFigure(std::nanf(""), glm::vec3(1), UpAxis::kY).scale, 1.0f);
}

// .skel models keep the assignment's view; a BVH figure is sized by its rest
// box and centred on where it is now, its clip's box along the up axis.
TEST(Fit, SkelModelsKeepTheAssignmentsViewAndBvhFiguresFit) {
    SkeletalModel skelModel;
    ASSERT_TRUE(skelModel.loadSkeletonFromText("0 0 0 -1\n0 50 0 0\n", "tall.skel"));
    EXPECT_EQ(fitFor(skelModel, UpAxis::kY).matrix, glm::mat4(1.0f));

    // A 2-joint figure 100 units long along x at rest, stood up by its
    // root's rotation, moving along x from frame to frame.
    const std::string bvh =
        "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
        "Zrotation Xrotation Yrotation\n JOINT b\n {\n  OFFSET 100 0 0\n  CHANNELS 0\n }\n}\n"
        "MOTION\nFrames: 2\nFrame Time: 0.1\n0 0 0 90 0 0\n500 20 0 90 0 0\n";
    SkeletalModel m;
    skel::Diagnostic d;
    ASSERT_TRUE(m.loadSkeletonFromText(bvh, "t.bvh", &d)) << d.str();
    ASSERT_TRUE(m.setFrame(1));
    const Fit fit = fitFor(m, UpAxis::kY);
    EXPECT_FLOAT_EQ(fit.scale, 0.84f / 100.0f);
    // Now from (500, 20) up to (500, 120); the clip's box spans y 0..120.
    EXPECT_TRUE(skeltest::near(glm::vec3(fit.matrix * glm::vec4(500, 60, 0, 1)),
                               glm::vec3(0, -0.18f, 0.5f), 1e-5f));
}

// A figure whose joints coincide in its first frame (some glTF skins) is
// sized by its clip's box, and one that is a point throughout as one unit:
// never the identity, which would leave it wherever its units put it.
TEST(Fit, APointInTheFirstFrameIsSizedByTheClipOrAsOneUnit) {
    const auto fitOf = [](const std::string& frames, int count) {
        const std::string bvh =
            "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n "
            "JOINT b\n {\n  OFFSET 0 0 0\n  CHANNELS 0\n }\n}\nMOTION\nFrames: " +
            std::to_string(count) + "\nFrame Time: 0.1\n" + frames;
        SkeletalModel m;
        skel::Diagnostic d;
        EXPECT_TRUE(m.loadSkeletonFromText(bvh, "point.bvh", &d)) << d.str();
        return fitFor(m, UpAxis::kY);
    };
    EXPECT_FLOAT_EQ(fitOf("0 0 0\n30 0 0\n", 2).scale, 0.84f / 30.0f);
    const Fit still = fitOf("400 0 7\n", 1);
    EXPECT_FLOAT_EQ(still.scale, 0.84f);
    EXPECT_TRUE(skeltest::near(glm::vec3(still.matrix * glm::vec4(400, 0, 7, 1)),
                               glm::vec3(0, -0.18f, 0.5f), 1e-5f));
}

// The presets turn the figure's +x (side) and +y (top) toward the eye.
TEST(ViewPreset, FrontSideAndTopFaceTheirAxes) {
    const auto toEye = [](ViewPreset p, const glm::vec3& axis) {
        return glm::vec3(modelMatrix(presetView(p, false), glm::vec3(0)) * glm::vec4(axis, 0));
    };
    EXPECT_EQ(presetView(ViewPreset::kFront, false), ViewState{});
    EXPECT_TRUE(skeltest::near(toEye(ViewPreset::kSide, {1, 0, 0}), {0, 0, 1}, 1e-6f));
    EXPECT_TRUE(skeltest::near(toEye(ViewPreset::kSide, {0, 1, 0}), {0, 1, 0}, 1e-6f));
    EXPECT_TRUE(skeltest::near(toEye(ViewPreset::kTop, {0, 1, 0}), {0, 0, 1}, 1e-6f));
    EXPECT_TRUE(skeltest::near(toEye(ViewPreset::kTop, {0, 0, 1}), {0, -1, 0}, 1e-6f));
    EXPECT_TRUE(presetView(ViewPreset::kTop, true).orthographic);
    ViewPreset p = ViewPreset::kFront;
    EXPECT_TRUE(viewPresetFromName("top", p));
    EXPECT_EQ(p, ViewPreset::kTop);
    EXPECT_TRUE(viewPresetFromName("side", p));
    EXPECT_EQ(p, ViewPreset::kSide);
    EXPECT_FALSE(viewPresetFromName("Side", p));
    EXPECT_FALSE(viewPresetFromName("", p));
    EXPECT_EQ(p, ViewPreset::kSide);
}

// The orthographic lens frames the origin's plane as the perspective does,
// and a point a unit nearer is drawn under 1% larger (perspective: 2.5/1.5).
TEST(Camera, TheOrthographicLensKeepsTheFramingAndFlattensDepth) {
    const auto screen = [](bool ortho, const glm::vec3& p) {
        const glm::vec4 clip =
            Camera::projection(4.0f / 3.0f, ortho) * Camera::view(ortho) * glm::vec4(p, 1.0f);
        return glm::vec2(clip) / clip.w;
    };
    for (const glm::vec3 p : {glm::vec3(0.3f, 0.2f, 0.0f), glm::vec3(-0.5f, 0.4f, 0.0f)}) {
        const glm::vec2 a = screen(false, p), b = screen(true, p);
        EXPECT_NEAR(a.x, b.x, 1e-4f);
        EXPECT_NEAR(a.y, b.y, 1e-4f);
        const float nearer = screen(true, p + glm::vec3(0, 0, 1)).x / b.x;
        EXPECT_GT(nearer, 1.0f);
        EXPECT_LT(nearer, 1.011f);
        EXPECT_GT(screen(false, p + glm::vec3(0, 0, 1)).x / a.x, 1.6f);
    }
    // The same depths about the origin fit between near and far.
    for (const float z : {2.0f, -40.0f}) {
        const glm::vec4 clip =
            Camera::projection(1.0f, true) * Camera::view(true) * glm::vec4(0, 0, z, 1);
        EXPECT_LT(std::abs(clip.z / clip.w), 1.0f) << z;
    }
    ViewState v;
    const float perspective = pixelsPerUnitAtPivot(v, glm::vec3(0), 600);
    v.orthographic = true;
    EXPECT_NEAR(pixelsPerUnitAtPivot(v, glm::vec3(0), 600), perspective, 1e-3f * perspective);
}
