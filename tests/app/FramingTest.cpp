// How the window frames a figure: the assignment's camera for a .skel figure
// that fits it, a fit for anything else, a follow camera that keeps the root
// in place across the ground, and a ground grid under the feet.
#include <gtest/gtest.h>

#include "TestUtil.h"
#include "app/Framing.h"
#include "skeleton/model/Bounds.h"

using skel::app::FitTo;
using skel::app::Framing;
using skel::render::UpAxis;

namespace {

SkeletalModel loaded(const std::string& path) {
    SkeletalModel m;
    skel::Diagnostic d;
    EXPECT_TRUE(m.loadSkeleton(path.c_str(), &d)) << d.str();
    return m;
}

std::string cmu() {
    return skeltest::bvhPath("cmu_01_01_zyx.bvh");
}

glm::vec3 apply(const skel::render::Fit& fit, const glm::vec3& p) {
    return glm::vec3(fit.matrix * glm::vec4(p, 1.0f));
}

}  // namespace

TEST(Framing, ASkelFigureThatFitsKeepsTheAssignmentsCamera) {
    const SkeletalModel human = loaded(skeltest::dataPath("human.skel"));
    const Framing f = skel::app::frameModel(human, UpAxis::kY, FitTo::kOnLoad);
    EXPECT_EQ(f.fit.matrix, glm::mat4(1.0f));
    EXPECT_EQ(f.fit.scale, 1.0f);
}

// The same figure a hundred times larger, or far off to one side, is framed
// as large as the assignment's human, where it stands.
TEST(Framing, ASkelFigureFarTooLargeOrOffToOneSideIsFitted) {
    for (const char* text : {"0 0 0 -1\n0 100 0 0\n100 100 0 1\n", "50 0 0 -1\n0 1 0 0\n"}) {
        SkeletalModel m;
        ASSERT_TRUE(m.loadSkeletonFromText(text, "big.skel"));
        const Framing f = skel::app::frameModel(m, UpAxis::kY, FitTo::kOnLoad);
        const skel::Bounds b = skel::currentBounds(m);
        const glm::vec3 size = apply(f.fit, b.max) - apply(f.fit, b.min);
        EXPECT_NEAR(std::max(size.x, size.y), 0.84f, 1e-4f) << text;
        EXPECT_NEAR(apply(f.fit, b.center()).x, 0.0f, 1e-4f) << text;
    }
}

TEST(Framing, ABvhFigureIsFramedAsTheCliFramesIt) {
    const SkeletalModel m = loaded(cmu());
    const Framing f = skel::app::frameModel(m, UpAxis::kY, FitTo::kOnLoad);
    const skel::render::Fit cli = skel::render::fitFor(m, UpAxis::kY);
    EXPECT_EQ(f.fit.matrix, cli.matrix);
    EXPECT_TRUE(skel::app::hasRootMotion(m, UpAxis::kY)) << "CMU 01_01 walks about";
    const SkeletalModel human = loaded(skeltest::dataPath("human.skel"));
    EXPECT_FALSE(skel::app::hasRootMotion(human, UpAxis::kY));
}

// Followed, a clip is framed in every frame exactly as skeleton-cli renders
// that frame: the window's view of frame N is its picture of frame N.
TEST(Framing, TheFollowCameraFramesEveryFrameAsTheCliDoes) {
    for (UpAxis up : {UpAxis::kY, UpAxis::kZ}) {
        SkeletalModel m = loaded(cmu());
        const Framing f = skel::app::frameModel(m, up, FitTo::kOnLoad);
        const skel::Bounds clip = skel::clipBounds(m);
        for (int frame : {0, 500, 1500, 2751}) {
            ASSERT_TRUE(m.setFrame(frame));
            const skel::render::Fit followed = skel::app::followFigure(f, m);
            const skel::render::Fit cli = skel::render::fitFor(m, up, clip);
            EXPECT_EQ(followed.matrix, cli.matrix) << frame;
            EXPECT_EQ(followed.scale, cli.scale) << frame;
        }
    }
}

// A .skel figure in the assignment's camera is followed by moving it back
// to where it was across the ground.
TEST(Framing, AFollowedSkelFigureStaysWhereItWasAcrossTheGround) {
    SkeletalModel m = loaded(skeltest::dataPath("human.skel"));
    const Framing f = skel::app::frameModel(m, UpAxis::kY, FitTo::kOnLoad);
    ASSERT_TRUE(m.setJointTransform(0, 0, 0, 90));  // Its root turns: the box moves.
    const skel::Bounds now = skel::currentBounds(m);
    const glm::vec3 shown = apply(skel::app::followFigure(f, m), now.center());
    EXPECT_NEAR(shown.x, f.centre.x, 1e-5f);
    EXPECT_NEAR(shown.z, f.centre.z, 1e-5f);
    EXPECT_NEAR(shown.y, now.center().y, 1e-5f);
}

TEST(Framing, TheFKeyFitsTheFigureOrItsWholePath) {
    SkeletalModel m = loaded(cmu());
    ASSERT_TRUE(m.setFrame(1000));
    const Framing figure = skel::app::frameModel(m, UpAxis::kY, FitTo::kFigure);
    const skel::Bounds now = skel::currentBounds(m);
    const glm::vec3 size = apply(figure.fit, now.max) - apply(figure.fit, now.min);
    EXPECT_NEAR(std::max({size.x, size.y, size.z}), 0.84f, 1e-3f);
    EXPECT_NEAR(apply(figure.fit, now.center()).x, 0.0f, 1e-3f);
    const Framing path = skel::app::frameModel(m, UpAxis::kY, FitTo::kPath);
    const skel::Bounds all = skel::clipBounds(m);
    const glm::vec3 whole = apply(path.fit, all.max) - apply(path.fit, all.min);
    EXPECT_NEAR(std::max({whole.x, whole.y, whole.z}), 0.84f, 1e-3f);
    EXPECT_LT(path.fit.scale, figure.fit.scale);
}

// The grid lies on the ground plane, under the lowest joint of the clip,
// its lines on whole cells.
TEST(Framing, TheGroundLiesUnderTheFeetOnTheUpAxisPlane) {
    for (UpAxis up : {UpAxis::kY, UpAxis::kZ}) {
        SkeletalModel m = loaded(cmu());
        const Framing f = skel::app::frameModel(m, up, FitTo::kOnLoad);
        const int vertical = skel::app::upIndex(up);
        EXPECT_FLOAT_EQ(f.ground, skel::clipBounds(m).min[vertical]);
        skel::render::LineList lines;
        ASSERT_TRUE(m.setFrame(700));
        skel::render::appendGround(lines, skel::app::groundOf(f),
                                   glm::vec3(m.jointMatList[m.rootIndex()][3]));
        ASSERT_GE(lines.size(), 4u * 21u);
        ASSERT_EQ(lines.size() % 4, 0u);
        const float spacing = 0.1f / f.fit.scale;
        for (const skel::render::LineVertex& v : lines) {
            EXPECT_LT(v.position[vertical], f.ground);
            EXPECT_GT(v.position[vertical], f.ground - spacing);
        }
        // One line of each pair runs along each of the ground's axes.
        const int across = up == UpAxis::kZ ? 1 : 2;
        const float u = lines[0].position[0] / spacing;
        EXPECT_NEAR(u, std::round(u), 1e-3f);
        EXPECT_EQ(lines[0].position[0], lines[1].position[0]);
        EXPECT_NE(lines[0].position[across], lines[1].position[across]);
    }
}
