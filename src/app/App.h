// App: the viewer's one window, with no GLFW in it. It owns what the window
// shows and how it answers: the Session (model, pose, undo), the view
// controls, the 'c' prompt and the terminal's reader, the renderer and its
// render target, and the Dear ImGui panel, all made in create().
//
// The loop (main.cpp) calls, in order: update() once per wake-up; then, when
// frameDue() and a frame has begun (GlfwWindow.h: Dear ImGui's NewFrame
// after beginFrame()), buildUi() - exactly one Dear ImGui pass - and, after
// ImGui::Render(), render(); then frameShown() after the swap. A pass that
// changes what the panel shows (a button that undoes, say), or one built
// right after input (Dear ImGui shows some effects a frame late: a window
// that appears is measured first), asks for another frame rather than being
// built again: frameDue() stays true and sleepSeconds() is 0.
//
// The input handlers take events already translated (Input.h) and carry out
// what the Input state machine decides.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/Ask.h"
#include "app/Cast.h"
#include "app/CharactersPanel.h"
#include "app/FrameSchedule.h"
#include "app/Framing.h"
#include "app/Input.h"
#include "app/KeyFocus.h"
#include "app/Layout.h"
#include "app/Panel.h"
#include "app/Picking.h"
#include "app/PosePrompt.h"
#include "app/Recorder.h"
#include "app/Session.h"
#include "app/StdinReader.h"
#include "app/ViewControls.h"
#include "render/Labels.h"
#include "render/Lines.h"
#include "render/Picture.h"
#include "render/RenderTarget.h"
#include "render/Renderer.h"
#include "render/ScenePicture.h"
#include "skeleton/posing/Ik.h"

namespace skel::app {

// How the window starts.
struct AppSettings {
    std::string screenshotDir = ".";  // Where 's' writes.
    bool zUp = false;                 // --up z.
    bool traceUi = false;             // Panel: print where the widgets are (SKELETON_TRACE_UI).
};

// "Hierarchical Skeleton - NAME": the window's title for a model.
std::string windowTitle(const SkeletalModel& model);

class App {
  public:
    // The viewer for an opened session. A GL 3.3 context must be current
    // (and stay so until the App is destroyed); `wake` is called from the
    // terminal's thread to wake a loop that sleeps. Null, with `error`, when
    // the renderer cannot start.
    static std::unique_ptr<App> create(Session session, const AppSettings& settings,
                                       std::function<void()> wake, std::string* error);
    App(const App&) = delete;
    App& operator=(const App&) = delete;
    ~App();

    // --- The loop ---
    // How long the loop may sleep waiting for events: 0 when a frame is due
    // now, until the next playback frame while playing, else half a second.
    double sleepSeconds(double now) const;
    // Moves the clip on with the clock (`now` in seconds) and applies the
    // lines typed on the terminal.
    void update(double now);
    bool frameDue() const;
    // The window's size in window pixels and in framebuffer pixels.
    void resize(glm::vec2 window, glm::ivec2 framebuffer);
    // Starts a frame at `now`: false when there is nothing to draw into
    // (minimised), and then the frame is over.
    bool beginFrame(double now);
    void buildUi();
    // Draws the view, clears the panel's column and draws Dear ImGui's draw
    // data into the default framebuffer; writes a screenshot when one was
    // asked for. False when the view's target cannot be made (said on stderr).
    bool render();
    // After the swap, at `now`: the frame's time, and the greeting after the first.
    void frameShown(double now);
    bool quitting() const { return m_quit; }
    // The title when it changed since it was last taken, and the session's
    // message when it changed since it was last said (said here).
    std::optional<std::string> takeNewTitle();
    void sayNewMessage();
    // --frame-stats: the drawn frames' mean and median time.
    void printFrameStats() const;

    // --- Input ---
    void key(Key key, KeyEvent event, Mods mods);
    void leftButton(bool pressed, Mods mods);
    void cursorMoved(glm::vec2 position);
    void scrolled(double steps, Mods mods = {});
    void closeRequested();
    void openFiles(const std::vector<std::string>& paths);
    // Opens `path` as a new character beside the others (File > Add, a drop
    // of several files, the command line's files after the first); a file
    // that fails to load adds nothing and the panel says why.
    bool addCharacter(const std::string& path, const GltfOptions& gltf = {});
    // Adds each as a character (a glTF file read with `gltf`); the
    // selection stays where it was. The panel says how many were added and
    // why each that failed did not open, `failed` (why files given before
    // did not open) first.
    void addCharacters(const std::vector<std::string>& paths, const GltfOptions& gltf = {},
                       std::vector<std::string> failed = {});
    // Removes character i (the last one stays), asking first when it has
    // unsaved changes (Ask.h). Every removal goes through here.
    void removeCharacter(std::size_t i);
    // Something the panel may show happened (a character typed, the window
    // exposed, resized or entered).
    void touched() { m_frames.touch(); }
    void setCursor(glm::vec2 position) { m_input.setCursor(position); }

  private:
    void removeCharacterNow(std::size_t i);
    // An IK drag: the joint, the chain that follows it, the point it
    // started from (its plane faces the camera) and the solver's tolerance.
    struct IkDrag {
        int joint = -1;
        std::vector<int> chain;
        glm::vec3 anchor{0.0f};
        float tolerance = 1e-4f;
        IkDragStart start;  // What it solves from (beginIkDrag), and its pole.
    };

    App(Session session, const AppSettings& settings, std::function<void()> wake);

    // The view (AppView.cpp).
    render::UpAxis up() const;
    render::Fit fit() const;
    render::Fit baseFit() const;
    glm::vec3 pivot() const;
    PixelRect viewPixels() const;
    PickInput pickInput() const;
    bool overUi(glm::vec2 cursor) const;
    int jointUnder(glm::vec2 cursor) const;
    glm::vec2 inView(glm::vec2 cursor) const;
    void updateControlsWindow();
    void reframe(FitTo what);
    void frameFigure();
    void adoptOpenModel();
    render::LineList guideLines(bool ground = true) const;
    void drawView(const PixelRect& view, bool screenshot);
    // Draws `frame` with `labels` (joints' and characters' names) into the
    // view's target; a screenshot without labels is taken before they are drawn.
    void drawFrame(render::Frame frame, const std::vector<render::Label>& labels, bool screenshot);

    // Several characters (AppCast.cpp).
    PickInput scenePickInput() const;
    void selectCharacter(std::size_t i);
    void selectCharacterAt(glm::vec2 cursor);
    std::string routePromptLine(const std::string& line);
    void drawScene(const PixelRect& view, bool screenshot);
    void castSection(const std::function<void(const char*)>& trace);
    void applyCastRequest();

    // Record (AppRecord.cpp).
    void toggleRecording();
    void updateRecording(const RecordRequest& request);
    void recordFrame(bool before);
    // The pictures of a motion (AppPictures.cpp).
    bool drawsPicture() const;
    void composeView(render::Picture& picture, const PixelRect& view);
    void composeScene(render::ScenePicture& picture, const PixelRect& view);

    // Input's effects (AppInput.cpp).
    void perform(const Command& c);
    bool performPose(const Command& c);
    bool performClip(const Command& c);
    bool performView(const Command& c);
    void performWindow(const Command& c);
    void askToQuit();
    void startPrompt();
    void selectAtCursor();
    IkDrag ikDragAt(glm::vec2 cursor) const;
    std::vector<int> ikChainFor(int joint, int bones) const;
    void solveIkDrag();
    void resizeIkChain(int change);
    void turnIkPole(double steps);
    void twistSelectedJoint();
    void hover();
    void applyTerminalInput();

    // The characters (Cast.h); session() is the selected one's, which the
    // panel, the keys, the mouse and the prompt act on.
    Cast m_cast;
    Session& session() { return m_cast.selectedSession(); }
    const Session& session() const { return m_cast.selectedSession(); }
    CastRequest m_castRequest;  // What the Characters section asked for this pass.
    ViewControls m_controls;
    PosePrompt m_prompt;
    ViewOptions m_options;
    Input m_input;
    Panel m_panel;
    render::Renderer m_renderer;
    render::RenderTarget m_target;
    StdinReader m_terminal;
    std::string m_screenshotDir;
    int m_screenshots = 0;
    bool m_wantScreenshot = false;
    Recorder m_recorder;

    IkDrag m_ik;
    // The fit an IK drag froze (Follow root): held until the frame changes,
    // playback starts, another model opens or the view is framed anew, so
    // the figure neither slides during the drag nor jumps at its end.
    struct HeldFit {
        render::Fit fit;
        int frame = -1;
        std::uint64_t loads = 0;
    };
    std::optional<HeldFit> m_heldFit;
    bool holdsFit() const;
    KeyFocus m_keyFocus;            // Whether keys act on the view (KeyContext::viewFocused).
    Ask m_ask;                      // What waits for an answer before changes are lost.
    std::uint64_t m_askedSaid = 0;  // The questions said on the terminal.
    IkDragStart m_lastIk;           // The last IK drag's start, which the next may continue.
    int m_hovered = -1;
    // How the open model is framed, made when it is opened (or 'f' is
    // pressed), so that posing it never moves the view.
    Framing m_framing;
    std::uint64_t m_framedLoad = ~std::uint64_t{0};
    render::Fit m_sceneFit;  // With several characters: the scene's, as framed.
    // Trails' and footprints' samples of the open clip, and what they were
    // made for; the onion skin's fit and pivot as last drawn (picking uses them).
    render::MotionSamples m_motion;
    std::uint64_t m_motionClip = ~std::uint64_t{0};  // Session::clipVersion of m_motion.
    std::uint64_t m_motionLoad = ~std::uint64_t{0};  // Cast::loads of m_motion.
    bool m_motionFootprints = false;
    // With several characters, every character's, and per character the
    // clip version, placement and scale they were made for.
    std::vector<render::MotionSamples> m_sceneMotion;
    std::vector<double> m_sceneMotionKey;
    // The fit of the view's units (with several characters, the scene's).
    std::optional<render::Fit> m_pictureFit;
    glm::vec3 m_picturePivot{0.0f};
    Layout m_layout;
    glm::vec2 m_windowSize{0.0f};
    glm::ivec2 m_framebuffer{0};
    float m_framebufferScale = 1.0f;

    // Frames: what asks for one, and the clock.
    FrameSchedule m_frames;
    std::uint64_t m_versionAtPass = 0;
    std::uint64_t m_loadsAtPass = 0;
    std::uint64_t m_askedAtPass = 0;
    bool m_askingAtPass = false;
    double m_now = 0.0;
    double m_lastTick = 0.0;
    bool m_wasPlaying = false;
    double m_frameStarted = 0.0;
    bool m_greeted = false;
    bool m_quit = false;
    std::vector<double> m_frameSeconds;  // --frame-stats: each drawn frame's time.
    std::string m_toldMessage;           // The session's message last said on the terminal.
    std::string m_title;
};

}  // namespace skel::app
