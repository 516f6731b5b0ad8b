// ViewControls: what the mouse does to the view (section 2.1), as pure math.
//
//   left drag          rotate about the root joint, arcball-style: the drag
//                      direction on screen gives the axis (perpendicular to
//                      it, in the screen plane), the drag length the angle
//   Shift + left drag  translate in screen space: the root follows the cursor
//   scroll             scale about the root
//
// Amounts depend only on how far the mouse travels, never on the frame rate.
// Positions are window coordinates (pixels, y down).
#pragma once

#include <glm/vec2.hpp>

#include "render/Camera.h"

namespace skel::app {

class ViewControls {
  public:
    // A full-height drag turns the model by this much (radians).
    static constexpr float kRadiansPerWindowHeight = 3.14159265f;
    // One scroll step scales by this factor, within ViewState's zoom range.
    static constexpr float kZoomPerStep = 1.1f;

    enum class Drag { kNone, kRotate, kPan };

    // Window size in pixels, and how many framebuffer pixels one unit of
    // model space at the root's depth covers (see pixelsPerUnitAtPivot with
    // zoom 1), so panning keeps the root under the cursor.
    void setWindow(glm::vec2 windowSize, float pixelsPerUnitAtZoom1, float framebufferScale);

    void press(glm::vec2 position, Drag drag);
    void move(glm::vec2 position);
    void release();
    void scroll(float steps);
    void reset();  // The view at load; the lens kept.
    // A camera preset (keys 1, 3, 7): its rotation, zoom 1, no pan; the lens kept.
    void showPreset(render::ViewPreset preset);
    void setOrthographic(bool on) { m_view.orthographic = on; }

    Drag dragging() const { return m_drag; }
    const render::ViewState& view() const { return m_view; }

  private:
    render::ViewState m_view;
    Drag m_drag = Drag::kNone;
    glm::vec2 m_last{0.0f};
    glm::vec2 m_window{800.0f, 600.0f};
    float m_pixelsPerUnit = 360.0f;
    float m_framebufferScale = 1.0f;
};

}  // namespace skel::app
