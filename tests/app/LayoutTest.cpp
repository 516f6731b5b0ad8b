// The window's layout: the panel beside the view, never over it.
#include <gtest/gtest.h>

#include "app/Layout.h"

using skel::app::Layout;
using skel::app::layoutWindow;
using skel::app::Rect;

TEST(Layout, ThePanelIsAColumnAtTheLeftAndTheViewTheRest) {
    const Layout l = layoutWindow({1090, 600}, true, 290);
    EXPECT_EQ(l.panel.origin, glm::vec2(0, 0));
    EXPECT_EQ(l.panel.size, glm::vec2(290, 600));
    EXPECT_EQ(l.view.origin, glm::vec2(290, 0));
    EXPECT_EQ(l.view.size, glm::vec2(800, 600));
    EXPECT_TRUE(l.view.contains({290, 0}));
    EXPECT_FALSE(l.view.contains({289.5f, 10}));
    EXPECT_FALSE(l.view.contains({1090, 10}));
}

TEST(Layout, HiddenThePanelGivesTheViewTheWholeWindow) {
    const Layout l = layoutWindow({800, 600}, false, 290);
    EXPECT_EQ(l.panel.size, glm::vec2(0, 0));
    EXPECT_EQ(l.view.origin, glm::vec2(0, 0));
    EXPECT_EQ(l.view.size, glm::vec2(800, 600));
}

// For every window size: the two rectangles tile the window without
// overlapping, and the view keeps at least half of its width.
TEST(Layout, AnyWindowSizeIsTiledWithoutOverlap) {
    for (int w = 0; w <= 2000; w += 7) {
        for (int h : {0, 1, 300, 1200}) {
            for (bool shown : {false, true}) {
                const Layout l = layoutWindow(glm::vec2(w, h), shown, 290);
                SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
                EXPECT_GE(l.panel.size.x, 0);
                EXPECT_GE(l.view.size.x, 0);
                EXPECT_EQ(l.panel.size.x + l.view.size.x, float(w));
                EXPECT_EQ(l.view.origin.x, l.panel.size.x);
                EXPECT_EQ(l.view.size.y, float(h));
                EXPECT_GE(l.view.size.x, float(w) / 2);
                EXPECT_LE(l.panel.size.x, 290);
            }
        }
    }
    const Layout negative = layoutWindow({-5, -5}, true, 290);
    EXPECT_EQ(negative.view.size, glm::vec2(0, 0));
}

TEST(Layout, FramebufferRectanglesAreGlsBottomLeftPixels) {
    const Layout l = layoutWindow({1090, 600}, true, 290);
    const skel::app::PixelRect view = skel::app::toFramebuffer(l.view, {1090, 600}, 1.0f);
    EXPECT_EQ(view.x, 290);
    EXPECT_EQ(view.y, 0);
    EXPECT_EQ(view.width, 800);
    EXPECT_EQ(view.height, 600);
    const skel::app::PixelRect hidpi = skel::app::toFramebuffer(l.view, {1090, 600}, 2.0f);
    EXPECT_EQ(hidpi.x, 580);
    EXPECT_EQ(hidpi.width, 1600);
    EXPECT_EQ(hidpi.height, 1200);
    const Rect top{{10, 0}, {20, 100}};
    const skel::app::PixelRect t = skel::app::toFramebuffer(top, {100, 400}, 1.0f);
    EXPECT_EQ(t.y, 300);  // 100 px from the top of a 400 px window.
}
