#include "app/Layout.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

namespace skel::app {

Layout layoutWindow(glm::vec2 window, bool panelShown, float panelWidth) {
    const glm::vec2 size = glm::max(window, glm::vec2(0.0f));
    const float panel = panelShown ? std::clamp(panelWidth, 0.0f, std::floor(size.x * 0.5f)) : 0.0f;
    Layout l;
    l.panel = Rect{glm::vec2(0.0f), glm::vec2(panel, panel > 0.0f ? size.y : 0.0f)};
    l.view = Rect{glm::vec2(panel, 0.0f), glm::vec2(size.x - panel, size.y)};
    return l;
}

PixelRect toFramebuffer(const Rect& r, glm::vec2 window, float framebufferScale) {
    const auto px = [&](float v) { return static_cast<int>(std::lround(v * framebufferScale)); };
    PixelRect p;
    p.x = px(r.origin.x);
    p.width = px(r.origin.x + r.size.x) - p.x;
    const int top = px(r.origin.y);
    p.height = px(r.origin.y + r.size.y) - top;
    p.y = px(window.y) - top - p.height;
    return p;
}

}  // namespace skel::app
