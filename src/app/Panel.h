// Panel: the Dear ImGui side panel and the in-view labels. It only calls the
// Session (which calls the core) and never touches the renderer's GL objects.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "app/Ask.h"
#include "app/Layout.h"
#include "app/MotionPanel.h"
#include "app/MotionPictures.h"

struct ImDrawList;
struct ImVec2;
#include "app/Picking.h"
#include "app/RecordPanel.h"
#include "app/Session.h"

namespace skel::app {

// What the view shows; the panel's toggles.
struct ViewOptions {
    bool joints = true;
    bool bones = true;
    bool ground = false;  // On when a BVH figure is opened.
    bool worldAxes = false;
    bool localAxes = false;
    bool labels = false;
    bool labelsInScreenshots = false;  // 's' saves the view with its labels.
    bool follow = false;               // On when an opened clip moves its root.
    bool fitPath = false;              // 'f' frames the whole clip, not the figure.
    bool zUp = false;                  // The figure's up axis is +z (--up z).
    bool panel = true;                 // Shift+H hides it.
    bool help = false;                 // 'h' shows the controls in the window.
    bool ikDrag = false;               // A plain left drag on a joint is an IK drag.
    int ikBones = 0;                   // Bones an IK drag moves; 0: the default chain.
    MotionPictures pictures;           // Onion skin, trails, footprints.
    bool orthographic = false;         // The camera's orthographic lens (key 5).
    bool names = true;                 // Several characters: each one's name above it.
};

// What the panel asks the window to do this frame.
struct PanelActions {
    bool frame = false;    // Frame the figure, as 'f' does.
    bool refit = false;    // The up axis changed: frame anew.
    RecordRequest record;  // The Record control (RecordPanel.h).
    int preset = -1;       // A View button: render::ViewPreset's value.
    std::string add;       // File > Add: the path to open as another character.
};

class Panel {
  public:
    static constexpr float kWidth = 300.0f;

    // With traceLayout, the screen rectangle of each named widget is printed
    // ("ui: NAME x y w h") whenever it changes: the end-to-end tests use it
    // to find the widgets, and the clip's frame ("state: frame N") and the
    // sliders' values ("state: joint J angles X Y Z") whenever they change. Off unless
    // SKELETON_TRACE_UI is set.
    explicit Panel(bool traceLayout) : m_trace(traceLayout) {}

    // With several characters: the scene's clock, which the Motion section
    // drives instead of the session's player (null: the session's); the
    // Characters section, built under the header; the selected character's
    // name, shown above the joint editor ("" for none).
    void setClock(Player* clock) { m_clock = clock; }
    // The section is given the panel's trace (a widget's name: "ui: NAME ...").
    using Trace = std::function<void(const char*)>;
    void setCharactersSection(std::function<void(const Trace&)> section) {
        m_characters = std::move(section);
    }
    void setCharacterName(std::string name) { m_characterName = std::move(name); }

    // What the Record control shows from now on.
    void setRecording(const RecordProgress& progress) { m_record = progress; }

    // Builds the panel in `area` inside the current ImGui frame. `waiting`
    // is what the terminal prompt waits for ("" when it does not). Opening
    // another file asks through `ask` first when that would lose changes.
    PanelActions build(Session& session, ViewOptions& options, const Rect& area,
                       const std::string& waiting, Ask& ask);

    // In the view's rectangle: a tooltip for the joint under the cursor
    // (`hovered`, -1 for none) and the help.
    // `scale` is framebuffer pixels per window pixel.
    // `ikChain` is the chain an IK drag moves (empty when none), drawn
    // highlighted.
    void drawOverlay(const Session& session, const PickInput& view, const Rect& area, float scale,
                     int hovered, ViewOptions& options, const std::vector<int>& ikChain);
    // In the middle of the view's rectangle, the question `ask` waits with
    // (AskPanel.cpp; nothing when none): its buttons discard (Enter), cancel
    // (Esc) or save first and then go on. Save first saves every session the
    // question is about, each to its own file shown in full (`selected` to
    // the File section's path); a failed save says why and still asks.
    // Returns what the saves said ("" when nothing was saved), for the
    // status line after the answer, which may remove sessions, `selected`
    // among them.
    std::string question(Ask& ask, Session& selected, const Rect& area);

    // Whether `point` (window pixels) is on a window the panel drew in the
    // view in the last pass (the help, the question). The pass's own
    // rectangles, not Dear ImGui's hover state, which is as old as the last
    // pass: a press right after a quick move decides by where it lands.
    bool windowAt(glm::vec2 point) const;
    // Forgets the windows of the last pass (called before each pass).
    void clearWindows() { m_windows.clear(); }
    // Prints the pass's trace lines in one write (called after each pass), so
    // a test that reads a "state:" line also has the layout of that pass.
    void endPass();

  private:
    void noteWindow();
    void follow(const Session& session);
    void header(const Session& session, const std::string& waiting);
    void poseSection(Session& session, ViewOptions& options);
    void treeSection(Session& session);
    void fileSection(Session& session, Ask& ask);
    void motionSection(Session& session, ViewOptions& options);
    void jointEditor(Session& session);
    void viewSection(ViewOptions& options, PanelActions& actions, bool hasClip);
    void viewButtons(ViewOptions& options, PanelActions& actions);
    void handSection(Session& session, ViewOptions& options);
    void jointTree(Session& session, const Joint* joint, int depth);
    void trace(const char* name);

    bool m_trace;
    Player* m_clock = nullptr;
    std::function<void(const Trace&)> m_characters;
    std::string m_characterName;
    std::string m_addPath;  // File > Add pressed this pass.
    RecordProgress m_record;
    std::map<std::string, std::string> m_traced;
    std::string m_traceOut;       // This pass's trace lines, printed by endPass.
    std::vector<Rect> m_windows;  // The windows drawn over the view this pass.
    int m_tracedFrame = -1;
    MotionPanelState m_motionPanel;
    int m_tracedJoint = -1;  // And the sliders' joint and angles.
    glm::vec3 m_tracedAngles{0.0f};
    std::string m_openPath;
    std::string m_askError;               // Why the question's Save first failed.
    const Session* m_followed = nullptr;  // The session m_motionPath is for.
    std::string m_posePath = "pose.pose";
    std::string m_motionPath;
    std::uint64_t m_loads = ~std::uint64_t{0};
    int m_revealed = -1;        // The selection the tree last scrolled to.
    std::vector<int> m_reveal;  // Ancestors to open to show the selection.
};

}  // namespace skel::app
