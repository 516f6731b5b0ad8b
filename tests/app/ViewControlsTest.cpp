// Mouse to view: rotation axis from the drag direction, amounts from travel
// only, pan that keeps the root under the cursor, zoom steps and limits.
#include "app/ViewControls.h"

#include "TestUtil.h"

using skel::app::ViewControls;

namespace {

ViewControls controls() {
    ViewControls c;
    c.setWindow({800, 600}, 360.0f, 1.0f);
    return c;
}

}  // namespace

TEST(ViewControls, HorizontalDragTurnsAboutTheScreenYAxis) {
    ViewControls c = controls();
    c.press({100, 100}, ViewControls::Drag::kRotate);
    c.move({400, 100});  // half the window height in travel
    const glm::quat q = c.view().rotation;
    const glm::vec3 axis = glm::axis(q);
    EXPECT_TRUE(skeltest::near(axis, glm::vec3(0, 1, 0), 1e-5f));
    EXPECT_NEAR(glm::angle(q), ViewControls::kRadiansPerWindowHeight * 300.0f / 600.0f, 1e-5f);
    // Dragging right brings the model's right side (+x) toward the viewer (+z)? No:
    // a positive turn about +y takes +x toward -z, the far side comes round.
    EXPECT_LT((q * glm::vec3(1, 0, 0)).z, 0.0f);
}

TEST(ViewControls, VerticalDragTurnsAboutTheScreenXAxis) {
    ViewControls c = controls();
    c.press({100, 100}, ViewControls::Drag::kRotate);
    c.move({100, 160});
    EXPECT_TRUE(skeltest::near(glm::axis(c.view().rotation), glm::vec3(1, 0, 0), 1e-5f));
}

TEST(ViewControls, AmountDependsOnTravelNotOnEventCount) {
    ViewControls oneStep = controls(), manySteps = controls();
    oneStep.press({0, 0}, ViewControls::Drag::kRotate);
    oneStep.move({0, 200});
    manySteps.press({0, 0}, ViewControls::Drag::kRotate);
    for (int y = 1; y <= 200; ++y) {
        manySteps.move({0, float(y)});
    }
    EXPECT_NEAR(glm::angle(oneStep.view().rotation), glm::angle(manySteps.view().rotation), 1e-4f);
}

TEST(ViewControls, PanMovesByPixelsOverPixelsPerUnit) {
    ViewControls c = controls();
    c.press({400, 300}, ViewControls::Drag::kPan);
    c.move({436, 264});  // right 36, up 36
    EXPECT_TRUE(skeltest::near(glm::vec3(c.view().pan, 0), glm::vec3(0.1f, 0.1f, 0), 1e-6f));
    EXPECT_EQ(c.view().rotation, glm::quat(1, 0, 0, 0));
    // On a HiDPI screen the framebuffer has more pixels per window pixel.
    ViewControls hi;
    hi.setWindow({800, 600}, 720.0f, 2.0f);
    hi.press({400, 300}, ViewControls::Drag::kPan);
    hi.move({436, 300});
    EXPECT_NEAR(hi.view().pan.x, 0.1f, 1e-6f);
}

TEST(ViewControls, MovesWithoutAButtonDoNothing) {
    ViewControls c = controls();
    c.move({10, 10});
    c.press({10, 10}, ViewControls::Drag::kRotate);
    c.release();
    c.move({300, 300});
    EXPECT_TRUE(c.view() == skel::render::ViewState{});
}

TEST(ViewControls, ScrollScalesWithinLimitsAndResetRestores) {
    ViewControls c = controls();
    c.scroll(2);
    EXPECT_NEAR(c.view().zoom, 1.21f, 1e-5f);
    c.scroll(-2);
    EXPECT_NEAR(c.view().zoom, 1.0f, 1e-5f);
    c.scroll(1000);
    EXPECT_EQ(c.view().zoom, skel::render::ViewState::kMaxZoom);
    c.scroll(-5000);
    EXPECT_EQ(c.view().zoom, skel::render::ViewState::kMinZoom);
    c.press({0, 0}, ViewControls::Drag::kRotate);
    c.move({50, 50});
    c.reset();
    EXPECT_TRUE(c.view() == skel::render::ViewState{});
}

// A preset is its view at zoom 1 with no pan; presets and reset keep the lens.
TEST(ViewControls, PresetsAndResetKeepTheLens) {
    ViewControls c = controls();
    c.scroll(3);
    c.setOrthographic(true);
    c.showPreset(skel::render::ViewPreset::kSide);
    EXPECT_TRUE(c.view() == skel::render::presetView(skel::render::ViewPreset::kSide, true));
    c.reset();
    EXPECT_TRUE(c.view().orthographic);
    EXPECT_EQ(c.view().rotation, skel::render::ViewState{}.rotation);
    c.setOrthographic(false);
    c.showPreset(skel::render::ViewPreset::kTop);
    EXPECT_TRUE(c.view() == skel::render::presetView(skel::render::ViewPreset::kTop, false));
}
