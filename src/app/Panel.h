// Panel: the Dear ImGui side panel and the in-view labels. It only calls the
// Session (which calls the core) and never touches the renderer's GL objects.
#pragma once

#include <map>
#include <string>

#include "app/Picking.h"
#include "app/Session.h"

namespace skel::app {

// What the view shows; the panel's toggles.
struct ViewOptions {
    bool joints = true;
    bool bones = true;
    bool grid = false;
    bool worldAxes = false;
    bool localAxes = false;
    bool labels = false;
    bool panel = true;  // Shift+H hides it, for clean screenshots
};

class Panel {
  public:
    static constexpr float kWidth = 290.0f;

    // With traceLayout, the screen rectangle of each named widget is printed
    // ("ui: NAME x y w h") whenever it changes: the end-to-end tests use it
    // to find the widgets. Off unless SKELETON_TRACE_UI is set.
    explicit Panel(bool traceLayout) : m_trace(traceLayout) {}

    // Builds the panel inside the current ImGui frame.
    void build(Session& session, ViewOptions& options);

    // Joint index labels, and a tooltip for the joint under the cursor
    // (`hovered`, -1 for none). `scale` is framebuffer pixels per window pixel.
    void drawOverlay(const Session& session, const PickInput& view, float scale, int hovered,
                     const ViewOptions& options);

  private:
    void jointTree(Session& session, const Joint* joint, int depth);
    void jointEditor(Session& session);
    void trace(const char* name);

    bool m_trace;
    std::map<std::string, std::string> m_traced;
    std::string m_posePath = "pose.pose";
};

}  // namespace skel::app
