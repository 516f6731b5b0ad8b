#include "app/ViewControls.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace skel::app {

void ViewControls::setWindow(glm::vec2 windowSize, float pixelsPerUnitAtZoom1,
                             float framebufferScale) {
    m_window = glm::max(windowSize, glm::vec2(1.0f));
    m_pixelsPerUnit = std::max(pixelsPerUnitAtZoom1, 1e-6f);
    m_framebufferScale = framebufferScale;
}

void ViewControls::press(glm::vec2 position, Drag drag) {
    m_drag = drag;
    m_last = position;
}

void ViewControls::move(glm::vec2 position) {
    const glm::vec2 delta = position - m_last;
    m_last = position;
    if (m_drag == Drag::kRotate) {
        const float length = glm::length(delta);
        if (length > 0.0f) {
            // Screen y points down, view y up: dragging right turns about +y,
            // dragging down turns about +x.
            const glm::vec3 axis(delta.y / length, delta.x / length, 0.0f);
            const float angle = length / m_window.y * kRadiansPerWindowHeight;
            m_view.rotation = glm::normalize(glm::angleAxis(angle, axis) * m_view.rotation);
        }
    } else if (m_drag == Drag::kPan) {
        const glm::vec2 pixels = delta * m_framebufferScale;
        m_view.pan += glm::vec2(pixels.x, -pixels.y) / m_pixelsPerUnit;
    }
}

void ViewControls::release() {
    m_drag = Drag::kNone;
}

void ViewControls::scroll(float steps) {
    m_view.zoom = std::clamp(m_view.zoom * std::pow(kZoomPerStep, steps),
                             render::ViewState::kMinZoom, render::ViewState::kMaxZoom);
}

void ViewControls::reset() {
    const bool orthographic = m_view.orthographic;
    m_view = render::ViewState{};
    m_view.orthographic = orthographic;
}

void ViewControls::showPreset(render::ViewPreset preset) {
    m_view = render::presetView(preset, m_view.orthographic);
}

}  // namespace skel::app
