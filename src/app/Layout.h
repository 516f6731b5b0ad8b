// Layout: where the panel and the 3-D view go in the window. The panel is a
// column at the left; the view gets the rest, so nothing ever covers it.
// Pure arithmetic on window pixels (y down), tested for every size.
#pragma once

#include <glm/vec2.hpp>

namespace skel::app {

struct Rect {
    glm::vec2 origin{0.0f};  // Top left.
    glm::vec2 size{0.0f};

    bool contains(glm::vec2 p) const {
        return p.x >= origin.x && p.y >= origin.y && p.x < origin.x + size.x &&
               p.y < origin.y + size.y;
    }
};

struct Layout {
    Rect panel;  // Empty when hidden.
    Rect view;
};

// The panel `panelWidth` wide when shown, but never more than half the
// window, so that a narrow window still shows the figure; the view the rest.
// Sizes are never negative.
Layout layoutWindow(glm::vec2 window, bool panelShown, float panelWidth);

// A window rectangle in framebuffer pixels with GL's origin (bottom left):
// x, y, width, height, rounded to whole pixels, for glViewport and blits.
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
};
PixelRect toFramebuffer(const Rect& r, glm::vec2 window, float framebufferScale);

}  // namespace skel::app
