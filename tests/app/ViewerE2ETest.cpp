// The window app end to end: the real `skeleton` binary in a real X server
// (a private Xvfb), driven by xdotool like a person, its pictures compared
// with the headless goldens of the same model and view.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include "ImageCompare.h"
#include "TestUtil.h"
#include "XSession.h"
#include "app/Panel.h"
#include "app/Picking.h"
#include "headless/OffscreenRender.h"
#include "skeleton/posing/Mirror.h"
#include "video/VideoRead.h"

using namespace std::chrono_literals;
using skeltest::Viewer;

#if defined(__SANITIZE_ADDRESS__)
// In the sanitizer build this harness process is not leak-checked at exit;
// the viewer it drives still is, in its own process, and TearDown requires
// that check to pass. Twice in CI LeakSanitizer's tracer crashed with signal
// 11 in this process's end-of-run check, after every test in it had passed;
// over 300 runs here did not reproduce it. What the harness runs
// in-process (the headless renderer, image compares) is leak-checked by its
// own test binaries. docs/testing.md, "Sanitizers", points here.
extern "C" int __lsan_is_turned_off() {
    return 1;
}
#endif

namespace {

const std::string kReady = "press h in the window for help\n";

// The window's layout: the panel is a column at the left, the 800 x 600 view
// beside it (app/Layout.h).
constexpr int kPanel = static_cast<int>(skel::app::Panel::kWidth);
constexpr int kViewWidth = 800, kViewHeight = 600;

// The number after `tag` in the viewer's output from `from` on (-1: none).
int numberAfter(const std::string& out, const std::string& tag, std::size_t from = 0) {
    const std::size_t at = out.find(tag, from);
    return at == std::string::npos ? -1 : std::stoi(out.substr(at + tag.size()));
}

// A point of the view (its pixels, as a headless render has them) in the
// window.
glm::ivec2 inWindow(glm::ivec2 viewPoint) {
    return viewPoint + glm::ivec2(kPanel, 0);
}

// DISPLAY, plus what the sanitizer build asks to preload (see CMakeLists).
std::vector<std::string> viewerEnv(const std::string& display = "") {
    // SKELETON_TRACE_UI: the viewer prints where its panel's widgets are.
    std::vector<std::string> env{"DISPLAY=" + display, "SKELETON_TRACE_UI=1"};
    if (const char* preload = std::getenv("SKELETON_VIEWER_PRELOAD")) {
        env.push_back(std::string("LD_PRELOAD=") + preload);
    }
    return env;
}

class ViewerE2E : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_FALSE(xvfb.display().empty()) << "Xvfb did not start: the window tests need it";
    }

    // Every session ends as a person ends it, with Esc (which first closes
    // the help, and asks before unsaved changes are lost: Enter quits), and
    // must exit 0: in the sanitizer build that is also the leak check.
    void TearDown() override {
        if (viewer && viewer->running()) {
            int status = -1;
            for (int attempt = 0; attempt < 3 && status < 0; ++attempt) {
                const std::size_t mark = viewer->output().size();
                key("Escape");
                viewer->drain(300);
                if (viewer->output().find("Unsaved changes", mark) != std::string::npos) {
                    key("Return");
                }
                status = viewer->waitForExit(attempt == 2 ? 20s : 3s);
            }
            EXPECT_EQ(status, 0) << "stderr:\n"
                                 << skeltest::readAll(skeltest::tmpPath("viewer-stderr.txt"));
        }
    }

    // Starts the viewer on `args` and waits until its first frame is shown.
    void start(const std::vector<std::string>& args) {
        viewer = std::make_unique<Viewer>(SKELETON_VIEWER, args, viewerEnv(xvfb.display()),
                                          skeltest::tmpPath("viewer-stderr.txt"));
        ASSERT_NE(viewer->waitFor(kReady), std::string::npos)
            << "the viewer did not come up; output:\n"
            << viewer->output() << "\nstderr:\n"
            << skeltest::readAll(skeltest::tmpPath("viewer-stderr.txt"));
        window = xdo("search --sync --name 'Hierarchical Skeleton'");
        window = window.substr(0, window.find('\n'));
        ASSERT_FALSE(window.empty());
        // Without a window manager, keys go to the window under the pointer.
        xdo("mousemove --window " + window + " " + std::to_string(kPanel + 400) + " 300");
    }

    std::string xdo(const std::string& args) {
        return skeltest::runWithDisplay(xvfb.display(), "xdotool " + args);
    }

    void key(const std::string& name) { xdo("key " + name); }

    // Presses 's' and reads the PNG the viewer says it wrote.
    skel::Image screenshot() {
        const std::size_t mark = viewer->output().size();
        key("s");
        const std::size_t at = viewer->waitFor("screenshot: ", mark);
        EXPECT_NE(at, std::string::npos) << viewer->output();
        const std::size_t end = viewer->waitFor("\n", at);
        skel::Image image;
        if (at == std::string::npos || end == std::string::npos) {
            return image;
        }
        const std::string path = viewer->output().substr(at, end - 1 - at);
        skel::Diagnostic d;
        EXPECT_TRUE(skel::readPng(path, image, d)) << d.str();
        return image;
    }

    // Captures the window as the X server shows it (ImageMagick import), or
    // its view alone (the window less the panel's column).
    skel::Image importWindow(bool viewOnly = false) {
        const std::string path = skeltest::tmpPath("import.png");
        const std::string crop = viewOnly ? " -crop " + std::to_string(kViewWidth) + "x" +
                                                std::to_string(kViewHeight) + "+" +
                                                std::to_string(kPanel) + "+0 +repage"
                                          : "";
        skeltest::runWithDisplay(xvfb.display(), "import -window " + window + crop + " " + path);
        skel::Image image;
        skel::Diagnostic d;
        EXPECT_TRUE(skel::readPng(path, image, d)) << d.str();
        return image;
    }

    // Waits for the pose prompt's question, then answers it.
    // (It is looked for in all that was printed since the last answer: the
    // panel's trace lines may follow it.)
    void answer(const std::string& question, const std::string& line) {
        EXPECT_NE(viewer->waitFor(question, answered), std::string::npos)
            << "no question '" << question << "' in:\n"
            << viewer->output().substr(answered);
        viewer->write(line + "\n");
        answered = viewer->output().size();
    }

    void expectMatches(const skel::Image& expected, const skel::Image& actual, const char* what) {
        const skeltest::Comparison c = skeltest::compareImages(expected, actual);
        EXPECT_TRUE(c.matches()) << what << ": " << c.differing << " of " << c.total
                                 << " pixels differ (sizes " << expected.width << "x"
                                 << expected.height << " / " << actual.width << "x" << actual.height
                                 << ")";
    }
    // Shift + drag on the timeline from `from` to `to` pixels off its slider's
    // middle: the range's first and last frames as the viewer says them (-1
    // when it says none).
    std::pair<int, int> markRange(int from, int to) {
        const glm::ivec2 slider = widget("frame-slider");
        const std::size_t mark = viewer->output().size();
        drag(slider + glm::ivec2(from, 0), slider + glm::ivec2(to, 0), "Shift_L");
        if (viewer->waitFor("Edits go into frames ", mark) == std::string::npos) {
            return {-1, -1};
        }
        viewer->drain(200);
        const std::string& out = viewer->output();
        const std::size_t said = out.rfind("Edits go into frames ");
        return {numberAfter(out, "Edits go into frames ", said), numberAfter(out, " to ", said)};
    }
    // File > Save motion as `path`, typed into its field: whether it said so.
    bool saveMotionAs(const std::string& path) {
        click(widget("motion-path"));
        hold("ctrl+a");
        xdo("type --delay 5 '" + path + "'");
        hold("Return");
        click(widget("save-motion"));
        return viewer->waitFor("Saved the motion") != std::string::npos;
    }
    void expectDiffers(const skel::Image& a, const skel::Image& b, const char* what) {
        EXPECT_FALSE(skeltest::compareImages(a, b).matches()) << what;
    }

    // The centre of a panel widget, from the viewer's "ui: NAME x y w h" lines.
    glm::ivec2 widget(const std::string& name) {
        const std::string tag = "ui: " + name + " ";
        const std::size_t at = viewer->waitFor(tag);
        EXPECT_NE(at, std::string::npos) << "no widget " << name;
        if (at == std::string::npos) {
            return {0, 0};
        }
        // The last report wins (layouts can move).
        const std::size_t last = viewer->output().rfind(tag) + tag.size();
        std::istringstream in(viewer->output().substr(last));
        int x = 0, y = 0, w = 0, h = 0;
        in >> x >> y >> w >> h;
        return {x + w / 2, y + h / 2};
    }

    // Clicks, drags and keys for the panel take as long as a person's: Dear
    // ImGui 1.86 reads the button and key state once per frame, so a press
    // and release inside one frame would go unseen.
    void click(glm::ivec2 p) {
        xdo("mousemove --window " + window + " " + std::to_string(p.x) + " " + std::to_string(p.y) +
            " sleep 0.1 mousedown 1 sleep 0.1 mouseup 1");
        viewer->drain(150);
    }

    void hold(const std::string& keys) {
        xdo("keydown " + keys + " sleep 0.1 keyup " + keys);
        viewer->drain(100);
    }

    // Ctrl+click types a slider's value. Ctrl is held until a frame has seen
    // the click (Dear ImGui 1.86 reads Ctrl's state once a frame, so a Ctrl
    // let go first makes it a plain click, and the text would reach the view:
    // a '0' there resets the pose, as a CI run did).
    void typeIntoSlider(const std::string& name, const std::string& text) {
        const glm::ivec2 at = widget(name);
        xdo("keydown ctrl mousemove --window " + window + " " + std::to_string(at.x) + " " +
            std::to_string(at.y) + " sleep 0.1 mousedown 1 sleep 0.1 mouseup 1");
        viewer->drain(400);
        xdo("keyup ctrl");
        viewer->drain(150);
        hold("ctrl+a");
        xdo("type --delay 5 '" + text + "'");
        hold("Return");
        viewer->drain(200);
    }

    void drag(glm::ivec2 from, glm::ivec2 to, const std::string& modifier = "") {
        const std::string down = modifier.empty() ? "" : "keydown " + modifier + " ";
        const std::string up = modifier.empty() ? "" : " keyup " + modifier;
        const glm::ivec2 mid = (from + to) / 2;
        xdo(down + "mousemove --window " + window + " " + std::to_string(from.x) + " " +
            std::to_string(from.y) + " sleep 0.1 mousedown 1 sleep 0.1 mousemove --window " +
            window + " " + std::to_string(mid.x) + " " + std::to_string(mid.y) +
            " sleep 0.1 mousemove --window " + window + " " + std::to_string(to.x) + " " +
            std::to_string(to.y) + " sleep 0.1 mouseup 1" + up);
        viewer->drain(150);
    }

    // Selects the right shoulder (joint 9) and drags its Z slider 50 px to
    // the left; the pose the viewer then prints.
    skel::Pose turnShoulderBySlider();

    // The pose the viewer has now, from its 'p' output.
    skel::Pose printedPose() {
        const std::size_t mark = viewer->output().size();
        key("p");
        const std::size_t end = viewer->waitFor("\n12 ", mark);
        const std::size_t eol = viewer->waitFor("\n", end);
        skel::Pose pose;
        skel::Diagnostic d;
        const std::string text = viewer->output().substr(mark, eol - mark);
        const std::size_t start = text.find("# joint");
        EXPECT_TRUE(skel::parsePose(text.substr(start), "printed.pose", 13, pose, d)) << d.str();
        return pose;
    }

    static skel::Image headless(const skel::Pose& pose, int width = kViewWidth) {
        SkeletalModel m;
        EXPECT_TRUE(m.loadSkeleton(skeltest::dataPath("human.skel").c_str()));
        EXPECT_TRUE(m.applyPose(pose));
        skel::headless::OffscreenRenderer r;
        std::string error;
        EXPECT_TRUE(r.init(&error)) << error;
        skel::Image image;
        EXPECT_TRUE(r.render(m, {}, width, kViewHeight, skel::render::Style{}, image, &error))
            << error;
        return image;
    }

    static skel::Image golden(const std::string& name) {
        skel::Image image;
        skel::Diagnostic d;
        EXPECT_TRUE(skel::readPng(std::string(SKELETON_GOLDEN_DIR) + "/" + name + ".png", image, d))
            << d.str();
        return image;
    }

    skeltest::Xvfb xvfb;
    std::unique_ptr<Viewer> viewer;
    std::size_t answered = 0;  // Where the output was when the last answer was typed.
    std::string window;
};

const std::string kHuman = skeltest::dataPath("human.skel");

}  // namespace

TEST_F(ViewerE2E, WindowMatchesTheHeadlessGolden) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    expectMatches(golden("human-rest"), screenshot(), "the app's screenshot");
    // The panel is beside the view, not over it: the view is the golden.
    expectMatches(golden("human-rest"), importWindow(true), "the X server's picture of the view");
    EXPECT_EQ(importWindow().width, kPanel + kViewWidth);
    key("shift+h");  // Hidden, it gives the view the whole window.
    viewer->drain(300);
    const skel::Image wide = screenshot();
    EXPECT_EQ(wide.width, kPanel + kViewWidth);
    expectMatches(headless(skel::Pose{std::vector<glm::vec3>(13, glm::vec3(0.0f))}, wide.width),
                  wide, "the whole window's view");
    expectMatches(wide, importWindow(), "the X server's picture of the window");
    EXPECT_NE(xdo("getwindowname " + window).find("human.skel"), std::string::npos)
        << "the title names the file";
}

TEST_F(ViewerE2E, PosePromptChangesThePicture) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    // One number per line, as `cin >>` reads them, then the one-line form.
    // While the terminal waits, the panel says so.
    std::size_t waiting = viewer->output().size();
    key("c");
    ASSERT_NE(viewer->waitFor("ui: waiting ", waiting), std::string::npos);
    answer("Enter a joint index (0..12)", "3");
    answer("Enter angles X Y Z in degrees for joint 3 (now 0 0 0): ", "-20");
    answer("Enter angles Y Z in degrees for joint 3", "0");
    answer("Enter angle Z in degrees for joint 3", "-55");
    ASSERT_NE(viewer->waitFor("Joint 3 set to -20 0 -55."), std::string::npos) << viewer->output();
    key("c");
    answer("Enter a joint index", "4 50 0 0");
    ASSERT_NE(viewer->waitFor("Joint 4 set to 50 0 0."), std::string::npos) << viewer->output();
    expectMatches(golden("human-kick"), screenshot(), "after posing from the prompt");
    // 'p' prints the pose as a .pose file.
    const std::size_t mark = viewer->output().size();
    key("p");
    ASSERT_NE(viewer->waitFor("12 0 0 0\n", mark), std::string::npos);
    const std::string printed = viewer->output().substr(mark);
    EXPECT_NE(printed.find("3 -20 0 -55\n"), std::string::npos) << printed;
    EXPECT_NE(printed.find("4 50 0 0\n"), std::string::npos) << printed;
}

TEST_F(ViewerE2E, StartPoseMatchesTheGolden) {
    start({kHuman, "--pose", skeltest::dataPath("poses/human-kick.pose"), "--screenshot-dir",
           skeltest::tmpDir()});
    expectMatches(golden("human-kick"), screenshot(), "started with --pose");
}

TEST_F(ViewerE2E, DragScrollAndPanChangeTheViewAndResetRestoresIt) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    const skel::Image first = screenshot();
    xdo("mousemove --window " + window + " 700 300 mousedown 1 mousemove --window " + window +
        " 730 310 mousemove --window " + window + " 780 330 mouseup 1");
    const skel::Image dragged = screenshot();
    expectDiffers(first, dragged, "a drag rotates");
    xdo("click 4 click 4 click 4");
    const skel::Image zoomed = screenshot();
    expectDiffers(dragged, zoomed, "scrolling scales");
    xdo("keydown Shift_L mousemove --window " + window +
        " 700 300 mousedown 1 mousemove --window " + window + " 680 280 mousemove --window " +
        window + " 650 260 mouseup 1 keyup Shift_L");
    const skel::Image panned = screenshot();
    expectDiffers(zoomed, panned, "Shift + drag moves");
    key("r");
    expectMatches(first, screenshot(), "r resets the view");
}

TEST_F(ViewerE2E, PanFollowsTheCursor) {
    // One joint at the origin: after a Shift-drag of (+60, +40) pixels its
    // sphere is centred 60 px right of and 40 px below the view's centre.
    const std::string dot = skeltest::writeTmp("dot.skel", "0 0 0 -1\n");
    start({dot, "--screenshot-dir", skeltest::tmpDir()});
    xdo("keydown Shift_L mousemove --window " + window +
        " 700 300 mousedown 1 mousemove --window " + window + " 730 320 mousemove --window " +
        window + " 760 340 mouseup 1 keyup Shift_L");
    const skel::Image image = screenshot();
    double sx = 0, sy = 0, n = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (image.pixel(x, y)[0] < 230) {
                sx += x, sy += y, n += 1;
            }
        }
    }
    ASSERT_GT(n, 0);
    EXPECT_NEAR(sx / n, 460.0, 1.5);
    EXPECT_NEAR(sy / n, 340.0, 1.5);
}

TEST_F(ViewerE2E, GarbageAtThePromptChangesNothing) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    const skel::Image first = screenshot();
    const struct {
        std::string first, second, message;
    } cases[] = {
        {"abc", "", "no joint is named 'abc' (give an index 0..12 or a name"},
        {"99", "", "joint index 99 is out of range (0..12); nothing changed"},
        {"3", "1 x 2", "angle Y 'x' is not a number; nothing changed"},
        {"3", "0 inf 0", "angle Y 'inf' is not a finite number; nothing changed"},
        {"3 1 2 3 4", "", "expected a joint and three angles X Y Z; got 5 values"},
        {"", "", "Cancelled; nothing changed."},
    };
    for (const auto& c : cases) {
        const std::size_t mark = viewer->output().size();
        key("c");
        answer("Enter a joint index", c.first);
        if (!c.second.empty()) {
            answer("Enter angles X Y Z", c.second);
        }
        EXPECT_NE(viewer->waitFor(c.message, mark), std::string::npos)
            << c.first << " / " << c.second << ":\n"
            << viewer->output().substr(mark);
    }
    expectMatches(first, screenshot(), "garbage leaves the pose alone");
}

TEST_F(ViewerE2E, ClosedStdinKeepsTheWindowAliveWithoutSpinning) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    const skel::Image first = screenshot();
    key("c");
    viewer->waitFor("Enter a joint index");
    viewer->closeStdin();
    ASSERT_NE(viewer->waitFor("Standard input closed: prompt cancelled, nothing changed."),
              std::string::npos)
        << viewer->output();
    key("c");
    ASSERT_NE(viewer->waitFor("Standard input is closed"), std::string::npos);
    // Still drawing and answering the mouse.
    xdo("mousemove --window " + window + " 700 300 mousedown 1 mousemove --window " + window +
        " 700 360 mouseup 1");
    expectDiffers(first, screenshot(), "a drag after stdin closed");
    // And idle: well under a tenth of a core over a second.
    const auto cpuTicks = [&] {
        std::ifstream stat("/proc/" + std::to_string(viewer->pid()) + "/stat");
        std::string s((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
        std::istringstream in(s.substr(s.rfind(')') + 2));
        std::string field;
        long ticks = 0;
        for (int i = 3; i <= 15 && in >> field; ++i) {
            if (i == 14 || i == 15) {
                ticks += std::stol(field);  // utime + stime
            }
        }
        return ticks;
    };
    const long before = cpuTicks();
    std::this_thread::sleep_for(1s);
    EXPECT_LT(cpuTicks() - before, sysconf(_SC_CLK_TCK) / 10) << "the viewer spins while idle";
}

TEST_F(ViewerE2E, ResizedWindowIsNotStretched) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    xdo("windowsize --sync " + window + " " + std::to_string(kPanel + 400) + " 600");
    viewer->drain(300);
    const skel::Image image = screenshot();
    ASSERT_EQ(image.width, 400);
    ASSERT_EQ(image.height, 600);
    // The same picture the headless renderer makes at that size.
    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeleton(kHuman.c_str()));
    m.computeTransforms();
    skel::headless::OffscreenRenderer r;
    std::string error;
    ASSERT_TRUE(r.init(&error)) << error;
    skel::Image expected;
    ASSERT_TRUE(r.render(m, {}, 400, 600, skel::render::Style{}, expected, &error)) << error;
    expectMatches(expected, image, "400x600 window");
}

TEST_F(ViewerE2E, HelpKeyPrintsTheControls) {
    start({kHuman});
    const std::size_t mark = viewer->output().size();
    key("h");
    EXPECT_NE(viewer->waitFor("Shift + left drag    move the model in screen space", mark),
              std::string::npos);
    // And in the window, over the view.
    viewer->drain(300);
    const skel::Image shown = importWindow(true);
    expectDiffers(golden("human-rest"), shown, "the help is shown in the view");
    key("h");
    viewer->drain(300);
    expectMatches(golden("human-rest"), importWindow(true), "h again hides it");
}

namespace {

// Joint 9 (right shoulder) of the human at rest, in the default view: in
// the view's pixels (view) or the window's.
glm::ivec2 shoulderInView() {
    SkeletalModel m;
    EXPECT_TRUE(m.loadSkeleton(skeltest::dataPath("human.skel").c_str()));
    m.computeTransforms();
    skel::app::PickInput in;
    in.joints = m.jointMatList.data();
    in.jointCount = m.jointCount();
    in.pivot = glm::vec3(m.jointMatList[0][3]);
    const glm::vec3 p = skel::app::projectToScreen(in, glm::vec3(m.jointMatList[9][3]));
    return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}
glm::ivec2 shoulderOnScreen() {
    return inWindow(shoulderInView());
}

skel::Pose ViewerE2E::turnShoulderBySlider() {
    click(shoulderOnScreen());
    const glm::ivec2 slider = widget("slider-z");
    drag(slider, slider + glm::ivec2(-50, 0));
    return printedPose();
}

}  // namespace

TEST_F(ViewerE2E, ClickingAJointSelectsItAndEmptySpaceDeselects) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    const glm::ivec2 shoulder = shoulderInView();
    std::size_t mark = viewer->output().size();
    click(inWindow(shoulder));
    ASSERT_NE(viewer->waitFor("selected joint 9\n", mark), std::string::npos) << viewer->output();
    skel::Image image = screenshot();
    const std::uint8_t* p = image.pixel(shoulder.x, shoulder.y);
    EXPECT_GT(p[0], p[2] + 60) << "the selected joint is drawn in the highlight colour";
    mark = viewer->output().size();
    click(inWindow({700, 80}));
    ASSERT_NE(viewer->waitFor("selection cleared\n", mark), std::string::npos);
    image = screenshot();
    p = image.pixel(shoulder.x, shoulder.y);
    EXPECT_GT(p[1], p[0] + 40) << "green again";
}

TEST_F(ViewerE2E, SliderDragPosesLiveAndUndoRedoRestore) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    const skel::Pose posed = turnShoulderBySlider();
    EXPECT_LT(posed.angles[9].z, -10.0f) << "dragging the Z slider left turned joint 9";
    EXPECT_EQ(posed.angles[9].x, 0.0f);
    const skel::Image dragged = screenshot();
    expectMatches(headless(posed), dragged, "the window after a slider drag");
    key("ctrl+z");
    viewer->drain(200);
    expectMatches(golden("human-rest"), screenshot(), "one undo takes back the whole drag");
    key("ctrl+shift+z");
    viewer->drain(200);
    expectMatches(dragged, screenshot(), "redo brings it back");
}

TEST_F(ViewerE2E, CtrlDragTurnsTheSelectedJointAboutTheViewAxis) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    const glm::ivec2 shoulder = shoulderOnScreen();
    click(shoulder);
    const skel::Image before = screenshot();
    // Sweep around the shoulder: from right of it to below it.
    drag(shoulder + glm::ivec2(60, 0), shoulder + glm::ivec2(0, 60), "Control_L");
    const skel::Pose pose = printedPose();
    EXPECT_NEAR(pose.angles[9].z, -90.0f, 8.0f) << "a quarter turn clockwise on screen";
    EXPECT_NEAR(pose.angles[9].x, 0.0f, 0.01f);
    EXPECT_NEAR(pose.angles[9].y, 0.0f, 0.01f);
    expectDiffers(before, screenshot(), "the arm moved");
    expectMatches(headless(pose), screenshot(), "and matches the headless render of that pose");
}

TEST_F(ViewerE2E, BadPoseFileFromThePanelChangesNothing) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    const skel::Image first = screenshot();
    const std::string bad = skeltest::writeTmp("bad.pose", "3 0 0 45\n4 oops 0 0\n");
    click(widget("pose-path"));
    hold("ctrl+a");
    xdo("type --delay 5 '" + bad + "'");
    hold("Return");
    click(widget("load-pose"));
    viewer->drain(300);
    const std::string err = skeltest::readAll(skeltest::tmpPath("viewer-stderr.txt"));
    EXPECT_NE(err.find(bad + ":2: error: field 2 (angleX) 'oops' is not a number"),
              std::string::npos)
        << err;
    expectMatches(first, screenshot(), "the pose is untouched");
    // A good file from the same field does load, as one undo step.
    click(widget("pose-path"));
    hold("ctrl+a");
    xdo("type --delay 5 '" + skeltest::dataPath("poses/human-kick.pose") + "'");
    hold("Return");
    click(widget("load-pose"));
    expectMatches(golden("human-kick"), screenshot(), "a good pose file loads");
    key("ctrl+z");
    viewer->drain(200);
    expectMatches(first, screenshot(), "and undoes");
}

TEST(ViewerNoDisplay, ExitsOneAndPointsToTheHeadlessRenderer) {
    Viewer viewer(SKELETON_VIEWER, {skeltest::dataPath("human.skel")},
                  {"DISPLAY=", "WAYLAND_DISPLAY="}, skeltest::tmpPath("stderr.txt"));
    EXPECT_EQ(viewer.waitForExit(20s), 1);
    const std::string err = skeltest::readAll(skeltest::tmpPath("stderr.txt"));
    EXPECT_NE(err.find("no display"), std::string::npos) << err;
    EXPECT_NE(err.find("skeleton-cli render"), std::string::npos) << err;
}

TEST(ViewerInput, BadFileWithoutATerminalExitsOne) {
    const std::string bad = skeltest::writeTmp("bad.skel", "0 0 0 -1\n1 2\n");
    Viewer viewer(SKELETON_VIEWER, {bad}, {"DISPLAY="}, skeltest::tmpPath("stderr.txt"));
    EXPECT_EQ(viewer.waitForExit(20s), 1);
    EXPECT_EQ(skeltest::readAll(skeltest::tmpPath("stderr.txt")),
              bad + ":2: error: expected 4 fields 'tx ty tz parent', found 2\n");
}

TEST(ViewerInput, BadStartPoseExitsOneAndOpensNoWindow) {
    const std::string bad = skeltest::writeTmp("bad.pose", "0 0 0 0\n3 1 2\n");
    Viewer viewer(SKELETON_VIEWER, {skeltest::dataPath("human.skel"), "--pose", bad}, {"DISPLAY="},
                  skeltest::tmpPath("stderr.txt"));
    EXPECT_EQ(viewer.waitForExit(20s), 1);
    EXPECT_EQ(skeltest::readAll(skeltest::tmpPath("stderr.txt")),
              bad + ":2: error: expected 4 fields 'joint angleX angleY angleZ', found 3\n");
}

// --skin, --animation and --rate reach a glTF FILE: a choice the file lacks
// is its error, before any window.
TEST(ViewerInput, AGltfChoiceTheFileLacksExitsOne) {
    const std::string file = skeltest::gltfPath("BoxAnimated.gltf");
    Viewer viewer(SKELETON_VIEWER, {file, "--animation", "2"}, {"DISPLAY="},
                  skeltest::tmpPath("stderr.txt"));
    EXPECT_EQ(viewer.waitForExit(20s), 1);
    EXPECT_EQ(skeltest::readAll(skeltest::tmpPath("stderr.txt")),
              file + ": error: --animation 2 is out of range: the file has 2 animations (0..1)\n");
}

TEST(ViewerInput, HelpOption) {
    Viewer viewer(SKELETON_VIEWER, {"--help"}, {}, skeltest::tmpPath("stderr.txt"));
    EXPECT_EQ(viewer.waitForExit(20s), 0);
    EXPECT_NE(viewer.output().find("left drag"), std::string::npos) << viewer.output();
}

// --- Motion ----------------------------------------------------------------

namespace {

const std::string kCmu = skeltest::bvhPath("cmu_01_01_zyx.bvh");

// What `skeleton-cli render ARGS` draws.
skel::Image cliRender(const std::string& args) {
    const std::string out = skeltest::tmpPath("cli-frame.png");
    const std::string command =
        std::string(SKELETON_CLI) + " render " + args + " -o '" + out + "' 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    skel::Image image;
    skel::Diagnostic d;
    EXPECT_TRUE(skel::readPng(out, image, d)) << d.str();
    return image;
}

// What `skeleton-cli render FILE --frame N` draws (800 x 600, the default).
skel::Image cliFrame(const std::string& file, int frame) {
    return cliRender("'" + file + "' --frame " + std::to_string(frame));
}

}  // namespace

// A clip plays with Space, pauses on a frame, steps with the arrow keys,
// and each frame in the view is what skeleton-cli renders for it (the
// camera follows the walking figure as the CLI frames each frame).
TEST_F(ViewerE2E, APlayedClipPausesAndStepsToTheFramesTheCliRenders) {
    start({kCmu, "--screenshot-dir", skeltest::tmpDir()});
    ASSERT_NE(viewer->waitFor("state: frame 0\n"), std::string::npos) << viewer->output();
    viewer->drain(200);  // The ground as the CLI draws it: the same default, the same grid.
    expectMatches(cliFrame(kCmu, 0), screenshot(), "frame 0 as loaded");
    const skel::Image start = screenshot();
    std::size_t mark = viewer->output().size();
    key("space");
    ASSERT_NE(viewer->waitFor("playing from frame 0\n", mark), std::string::npos);
    // The counter moves with the wall clock: 120 frames a second.
    ASSERT_NE(viewer->waitFor("state: frame 1", mark), std::string::npos);
    std::this_thread::sleep_for(1s);
    mark = viewer->output().size();
    key("space");
    const std::size_t at = viewer->waitFor("paused at frame ", mark);
    ASSERT_NE(at, std::string::npos) << viewer->output().substr(mark);
    const int paused = std::stoi(viewer->output().substr(at));
    EXPECT_GT(paused, 60) << "a second of a 120 frames/s clip";
    EXPECT_LT(paused, 2 * 120 + 60);
    expectDiffers(start, screenshot(), "the figure moved");
    expectMatches(cliFrame(kCmu, paused), screenshot(), "the paused frame");
    key("Right");
    ASSERT_NE(viewer->waitFor("state: frame " + std::to_string(paused + 1) + "\n", mark),
              std::string::npos);
    expectMatches(cliFrame(kCmu, paused + 1), screenshot(), "one frame on");
    key("shift+Left");
    ASSERT_NE(viewer->waitFor("state: frame " + std::to_string(paused - 9) + "\n", mark),
              std::string::npos);
    key("End");
    ASSERT_NE(viewer->waitFor("state: frame 2751\n", mark), std::string::npos);
    expectMatches(cliFrame(kCmu, 2751), screenshot(), "the last frame");
    key("Home");
    ASSERT_NE(viewer->waitFor("state: frame 0\n", mark), std::string::npos);
}

// The onion skin is drawn as render --strobe draws: with three ghosts
// before the frame every 10 frames and none after, the view is the CLI's
// strobe of those frames. Trails and footprints add to the picture.
TEST_F(ViewerE2E, TheOnionSkinIsTheCliStrobeOfTheSameFrames) {
    start({kCmu, "--screenshot-dir", skeltest::tmpDir()});
    ASSERT_NE(viewer->waitFor("state: frame 0\n"), std::string::npos) << viewer->output();
    const std::size_t mark = viewer->output().size();
    key("End");
    ASSERT_NE(viewer->waitFor("state: frame 2751\n", mark), std::string::npos);
    click(widget("onion-skin"));
    typeIntoSlider("onion-after", "0");  // No ghosts after the frame.
    const std::string out = skeltest::tmpPath("cli-strobe.png");
    const std::string command = std::string(SKELETON_CLI) + " render '" + kCmu +
                                "' --strobe 2721:2751:10 -o '" + out + "' 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    skel::Image strobe;
    skel::Diagnostic d;
    ASSERT_TRUE(skel::readPng(out, strobe, d)) << d.str();
    const skel::Image onion = screenshot();
    expectMatches(strobe, onion, "the onion skin");
    expectDiffers(cliFrame(kCmu, 2751), onion, "the ghosts are drawn");
    click(widget("footprints"));
    click(widget("trail-end-sites"));
    viewer->drain(200);
    // A press on a checkbox no longer takes the keys from the view when it
    // comes before a pass has seen the pointer there (KeyFocus.h). But while
    // the window samples the clip (seconds under ASan) the checkbox may still
    // be Dear ImGui's active item when 's' comes, and that keeps the keys
    // until a pass has seen the release: a click in the view's empty corner
    // first ('s' is the view's).
    click(inWindow({700, 80}));
    expectDiffers(onion, screenshot(), "trails and footprints drawn");
}

// The view's labels are drawn by the renderer, as render --labels draws
// them: a screenshot leaves them out unless View > labels in screenshots is
// on, and then it is the CLI's picture with labels.
TEST_F(ViewerE2E, LabelledScreenshotsAreTheCliRenderWithLabels) {
    start({kCmu, "--screenshot-dir", skeltest::tmpDir()});
    ASSERT_NE(viewer->waitFor("skeleton: showing "), std::string::npos) << viewer->output();
    // The View section is below the window's edge: the panel scrolled down.
    const auto scrollDown = [this] {
        xdo("mousemove --window " + window + " 150 300 click --repeat 20 --delay 30 5");
        viewer->drain(300);
    };
    scrollDown();
    click(widget("view"));
    scrollDown();
    click(widget("labels"));
    click(inWindow({700, 80}));  // The keys back to the view ('s' is the view's).
    expectMatches(cliFrame(kCmu, 0), screenshot(), "labels left out of the screenshot");
    click(widget("labels-in-screenshots"));
    click(inWindow({700, 80}));
    const skel::Image labelled = screenshot();
    expectMatches(cliRender("'" + kCmu + "' --frame 0 --labels"), labelled, "render --labels");
    expectDiffers(cliFrame(kCmu, 0), labelled, "the labels are drawn");
}

// Dragging the timeline's slider scrubs: the figure follows while dragging.
TEST_F(ViewerE2E, TheFrameSliderScrubsTheClip) {
    start({kCmu, "--screenshot-dir", skeltest::tmpDir()});
    const glm::ivec2 slider = widget("frame-slider");
    const std::size_t mark = viewer->output().size();
    const glm::ivec2 from = slider - glm::ivec2(100, 0);
    xdo("mousemove --window " + window + " " + std::to_string(from.x) + " " +
        std::to_string(from.y) + " sleep 0.1 mousedown 1 sleep 0.1 mousemove --window " + window +
        " " + std::to_string(slider.x) + " " + std::to_string(slider.y) + " sleep 0.3");
    // Still held: the frame is already the one under the cursor.
    const std::size_t at = viewer->waitFor("state: frame ", mark);
    ASSERT_NE(at, std::string::npos);
    viewer->drain(300);
    const std::size_t last = viewer->output().rfind("state: frame ") + 13;
    const int frame = std::stoi(viewer->output().substr(last));
    EXPECT_GT(frame, 1000);
    EXPECT_LT(frame, 1800);
    xdo("mouseup 1");
    viewer->drain(200);
    expectMatches(cliFrame(kCmu, frame), screenshot(), "the scrubbed-to frame");
}

// The view begins where the panel ends: a joint moved to the view's left
// edge is drawn there and picked there.
TEST_F(ViewerE2E, ThePanelNeverCoversTheView) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    const glm::ivec2 shoulder = shoulderInView();
    // Pan so that the shoulder lands 6 px inside the view's left edge.
    const glm::ivec2 from = inWindow({400, 300});
    const glm::ivec2 to = from - glm::ivec2(shoulder.x - 6, 0);
    drag(from, to, "Shift_L");
    const skel::Image image = screenshot();
    const std::uint8_t* p = image.pixel(6, shoulder.y);
    EXPECT_GT(p[1], p[0] + 40) << "the shoulder's green sphere at the view's edge";
    const std::size_t mark = viewer->output().size();
    click(inWindow({6, shoulder.y}));
    EXPECT_NE(viewer->waitFor("selected joint 9\n", mark), std::string::npos)
        << viewer->output().substr(mark);
}

// A button's effect shows in the sliders at once, with no further input.
TEST_F(ViewerE2E, TheSlidersShowWhatAButtonDidAtOnce) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    const skel::Pose posed = turnShoulderBySlider();
    ASSERT_LT(posed.angles[9].z, -10.0f);
    const glm::ivec2 undo = widget("undo");
    std::size_t mark = viewer->output().size();
    click(undo);  // The pointer stays on the button: no event follows.
    EXPECT_NE(viewer->waitFor("state: joint 9 angles 0 0 0\n", mark, 2s), std::string::npos)
        << viewer->output().substr(mark);
    mark = viewer->output().size();
    click(widget("redo"));
    EXPECT_NE(viewer->waitFor("state: joint 9 angles 0 0 " + skel::shortestFloat(posed.angles[9].z),
                              mark, 2s),
              std::string::npos)
        << viewer->output().substr(mark);
}

// Esc with unsaved changes asks in the window: Esc again stays, Enter quits.
TEST_F(ViewerE2E, EscAsksBeforeUnsavedChangesAreLost) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    key("c");
    answer("Enter a joint index", "3 0 0 45");
    ASSERT_NE(viewer->waitFor("Joint 3 set to 0 0 45."), std::string::npos);
    std::size_t mark = viewer->output().size();
    key("Escape");
    ASSERT_NE(viewer->waitFor("Unsaved changes", mark), std::string::npos);
    EXPECT_NE(viewer->waitFor("ui: discard ", mark), std::string::npos) << "asked in the window";
    EXPECT_EQ(viewer->waitForExit(1s), -1) << "still open";
    mark = viewer->output().size();
    key("Escape");
    ASSERT_NE(viewer->waitFor("Cancelled: nothing changed.", mark), std::string::npos);
    EXPECT_EQ(viewer->waitForExit(1s), -1);
    // Saved, it quits at once.
    const std::string saved = skeltest::tmpPath("esc-saved.pose");
    click(widget("pose-path"));
    hold("ctrl+a");
    xdo("type --delay 5 '" + saved + "'");
    hold("Return");
    click(widget("save-pose"));
    ASSERT_NE(viewer->waitFor("Saved the pose to " + saved), std::string::npos);
    key("Escape");
    EXPECT_EQ(viewer->waitForExit(10s), 0);
}

// File > Open over an edit asks in the window the same way: Cancel keeps the
// model, its pose and its undo; Enter opens the file.
TEST_F(ViewerE2E, OpeningAnotherFileAsksBeforeUnsavedChangesAreLost) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    key("c");
    answer("Enter a joint index", "3 0 0 45");
    ASSERT_NE(viewer->waitFor("Joint 3 set to 0 0 45."), std::string::npos);
    viewer->drain(300);  // The panel loses the prompt's line: its widgets move up.
    const std::string snake = skeltest::dataPath("snake.skel");
    std::size_t mark = viewer->output().size();
    click(widget("open-path"));
    hold("ctrl+a");
    xdo("type --delay 5 '" + snake + "'");
    hold("Return");
    ASSERT_NE(viewer->waitFor("Unsaved changes in human: press Enter in the window to open "
                              "snake.skel without saving, Esc to cancel.",
                              mark),
              std::string::npos)
        << viewer->output().substr(mark);
    ASSERT_NE(viewer->waitFor("ui: cancel ", mark), std::string::npos) << "asked in the window";
    viewer->drain(300);  // The window is measured before it is shown.
    mark = viewer->output().size();
    click(widget("cancel"));
    ASSERT_NE(viewer->waitFor("Cancelled: nothing changed.", mark), std::string::npos);
    EXPECT_EQ(printedPose().angles[3], glm::vec3(0, 0, 45)) << "the human, as it was";
    key("ctrl+z");
    EXPECT_EQ(printedPose().angles[3], glm::vec3(0)) << "its edit still undoes";
    key("ctrl+shift+z");
    // From the view, a click on Open at once, before a pass has seen the
    // pointer over it: the keys stay with the view all the same (KeyFocus.h).
    xdo("mousemove --window " + window + " " + std::to_string(kPanel + 700) + " 80");
    viewer->drain(300);
    const glm::ivec2 open = widget("open");
    mark = viewer->output().size();
    xdo("mousemove --window " + window + " " + std::to_string(open.x) + " " +
        std::to_string(open.y) + " mousedown 1 sleep 0.1 mouseup 1");
    ASSERT_NE(viewer->waitFor("Unsaved changes in human", mark), std::string::npos);
    mark = viewer->output().size();
    key("Return");
    EXPECT_NE(viewer->waitFor("Loaded " + snake + " (", mark), std::string::npos)
        << viewer->output().substr(mark);
}

// --- Posing by hand ----------------------------------------------------------

namespace {

// Joint j of the human in the default view, posed with `pose`, in the
// view's pixels.
glm::vec2 humanJointInView(const skel::Pose& pose, int joint) {
    SkeletalModel m;
    EXPECT_TRUE(m.loadSkeleton(skeltest::dataPath("human.skel").c_str()));
    EXPECT_TRUE(m.applyPose(pose));
    skel::app::PickInput in;
    in.joints = m.jointMatList.data();
    in.jointCount = m.jointCount();
    in.pivot = glm::vec3(m.jointMatList[0][3]);
    return glm::vec2(skel::app::projectToScreen(in, glm::vec3(m.jointMatList[joint][3])));
}

skel::Pose humanRest() {
    return skel::Pose{std::vector<glm::vec3>(13, glm::vec3(0.0f))};
}

}  // namespace

// Alt + drag of the right hand (joint 10): the forearm turns so that the
// hand follows the cursor; the picture is the headless render of the pose
// the viewer then prints, and one undo takes the whole drag back.
TEST_F(ViewerE2E, AltDragMovesTheHandToTheCursorAndUndoRestoresIt) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    const glm::vec2 hand = humanJointInView(humanRest(), 10);
    const glm::vec2 elbow = humanJointInView(humanRest(), 9);
    // A point the hand can reach: turned 50 degrees about the elbow on screen.
    const float a = glm::radians(50.0f);
    const glm::vec2 d = hand - elbow;
    const glm::vec2 target = elbow + glm::vec2(std::cos(a) * d.x - std::sin(a) * d.y,
                                               std::sin(a) * d.x + std::cos(a) * d.y);
    const glm::ivec2 to(static_cast<int>(std::lround(target.x)),
                        static_cast<int>(std::lround(target.y)));
    drag(inWindow(glm::ivec2(glm::round(hand))), inWindow(to), "Alt_L");
    const skel::Pose pose = printedPose();
    const glm::vec2 moved = humanJointInView(pose, 10);
    EXPECT_NEAR(moved.x, float(to.x), 1.5f) << "the hand is under the cursor";
    EXPECT_NEAR(moved.y, float(to.y), 1.5f);
    for (int j : {0, 1, 2, 3, 4, 5, 6, 7, 8, 11, 12}) {
        EXPECT_EQ(pose.angles[j], glm::vec3(0.0f)) << "joint " << j << " is outside the chain";
    }
    expectMatches(headless(pose), screenshot(), "the window after the drag");
    key("ctrl+z");
    viewer->drain(200);
    expectMatches(golden("human-rest"), screenshot(), "one undo takes back the whole drag");
}

// Flip from the panel: the pose the viewer prints is the core's mirror of
// the wave, and its picture is that pose's headless render; undo returns.
TEST_F(ViewerE2E, MirrorFromThePanelFlipsThePoseAndUndoes) {
    start({kHuman, "--pose", skeltest::dataPath("poses/human-wave.pose"), "--screenshot-dir",
           skeltest::tmpDir()});
    const skel::Image wave = screenshot();
    click(widget("mirror-flip"));
    const skel::Pose printed = printedPose();
    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeleton(kHuman.c_str()));
    ASSERT_TRUE(m.loadPose(skeltest::dataPath("poses/human-wave.pose").c_str()));
    const skel::Symmetry symmetry = skel::findSymmetry(m);
    ASSERT_TRUE(symmetry.found);
    skel::Pose expected;
    ASSERT_TRUE(skel::mirrorPose(m, symmetry, skel::MirrorMode::kFlip, expected));
    EXPECT_EQ(printed, expected);
    expectMatches(headless(expected), screenshot(), "the flipped pose");
    key("ctrl+z");
    viewer->drain(200);
    expectMatches(wave, screenshot(), "undo");
}

// --- Editing motion over frames (issue 41) -----------------------------------

// Shift-drag on the timeline marks a range; a reset inside it goes into the
// range with its eases, and the saved motion differs from the clip in those
// frames and only those.
TEST_F(ViewerE2E, ARangeEditChangesTheFramesOfTheRangeOnly) {
    start({kCmu, "--screenshot-dir", skeltest::tmpDir()});
    ASSERT_NE(viewer->waitFor("state: frame 0\n"), std::string::npos);
    const auto [first, last] = markRange(-60, -20);
    ASSERT_LT(first + 100, last) << viewer->output();
    // Into the range, off its ends.
    std::size_t mark = viewer->output().size();
    for (int k = 0; k < 3; ++k) {
        key("shift+Left");
    }
    viewer->drain(200);
    const int frame =
        numberAfter(viewer->output(), "state: frame ", viewer->output().rfind("state: frame "));
    ASSERT_GE(frame, first);
    ASSERT_LE(frame, last);
    key("0");
    ASSERT_NE(viewer->waitFor("Every joint at rest", mark), std::string::npos);
    const std::string saved = skeltest::tmpPath("range-edit.bvh");
    ASSERT_TRUE(saveMotionAs(saved)) << viewer->output();
    SkeletalModel before, after;
    ASSERT_TRUE(before.loadSkeleton(kCmu.c_str()));
    ASSERT_TRUE(after.loadSkeleton(saved.c_str()));
    const skel::Clip& a = before.clip();
    const skel::Clip& b = after.clip();
    ASSERT_EQ(a.frameCount, b.frameCount);
    const int ease = 10;  // The panel's default ease lengths.
    for (int f = 0; f < a.frameCount; ++f) {
        const bool same = std::equal(a.frame(f), a.frame(f) + a.channelCount, b.frame(f));
        ASSERT_EQ(same, f < first - ease || f > last + ease) << "frame " << f;
    }
}

// K keys the built-in figure's pose at frame 0 (it gets a clip), a second
// key at frame 20; frame 10 plays back halfway between them.
TEST_F(ViewerE2E, AKeyedPosePlaysBackInterpolated) {
    start({kHuman, "--screenshot-dir", skeltest::tmpDir()});
    key("c");
    answer("Enter a joint index", "3 0 0 -60");
    ASSERT_NE(viewer->waitFor("Joint 3 set to 0 0 -60."), std::string::npos);
    std::size_t mark = viewer->output().size();
    key("k");
    ASSERT_NE(viewer->waitFor("Keyed the pose at frame 0", mark), std::string::npos)
        << viewer->output().substr(mark);
    key("shift+Right");
    key("shift+Right");
    ASSERT_NE(viewer->waitFor("state: frame 20\n", mark), std::string::npos);
    key("c");
    answer("Enter a joint index", "joint3 0 0 20");
    ASSERT_NE(viewer->waitFor("set to 0 0 20."), std::string::npos) << viewer->output();
    mark = viewer->output().size();
    key("k");
    ASSERT_NE(viewer->waitFor("Keyed the pose at frame 20 (2 keys)", mark), std::string::npos)
        << viewer->output().substr(mark);
    key("shift+Left");
    ASSERT_NE(viewer->waitFor("state: frame 10\n", mark), std::string::npos);
    mark = viewer->output().size();
    key("p");
    const std::string tag = "  # joint3\n";
    const std::size_t after = viewer->waitFor(tag, mark);  // Just past the tag.
    ASSERT_NE(after, std::string::npos) << viewer->output().substr(mark);
    const std::size_t line = after - tag.size();
    const std::string out = viewer->output();
    const std::string row =
        out.substr(out.rfind('\n', line - 1) + 1, line - out.rfind('\n', line - 1) - 1);
    std::istringstream in(row);
    int index = 0;
    float x = 1, y = 1, z = 0;
    in >> index >> x >> y >> z;
    EXPECT_NEAR(z, -20.0f, 0.01f) << row;
    EXPECT_NEAR(x, 0.0f, 0.01f) << row;
}

// --- Record ----------------------------------------------------------------

namespace {

// Every `step`th of the first `frames` frames of `file`, as a BVH file of
// their own at 1 / step of its rate.
std::string everyNth(const std::string& file, int frames, int step, const std::string& name) {
    std::istringstream in(skeltest::readAll(file));
    std::string out;
    int seen = -1;  // -1: still in the hierarchy.
    for (std::string line; std::getline(in, line) && seen < frames;) {
        if (line.rfind("Frames:", 0) == 0) {
            line = "Frames: " + std::to_string((frames + step - 1) / step);
        } else if (line.rfind("Frame Time:", 0) == 0) {
            char text[64];
            std::snprintf(text, sizeof text, "Frame Time: %.9g", step * std::stod(line.substr(11)));
            line = text;
            seen = 0;
        } else if (seen >= 0 && seen++ % step != 0) {
            continue;
        }
        out += line + "\n";
    }
    return skeltest::writeTmp(name, out);
}

}  // namespace

// 'v' records what the view shows while the clip plays over the timeline's
// range (Shift-drag), at motion time: the video is skeleton-cli render
// --frames of the same span. 'v' again cancels a recording and leaves
// nothing.
TEST_F(ViewerE2E, RecordMakesTheVideoTheCliMakesAndCancelLeavesNothing) {
    // Four seconds of the walk at 15 fps (60 frames), far enough for the
    // camera to follow the figure, as the CLI frames each frame.
    const std::string clip = everyNth(kCmu, 480, 8, "walk-15fps.bvh");
    const std::string dir = skeltest::tmpPath("videos");
    std::filesystem::remove_all(dir);  // An earlier run's.
    std::filesystem::create_directories(dir);
    start({clip, "--screenshot-dir", dir});
    ASSERT_NE(viewer->waitFor("state: frame 0\n"), std::string::npos) << viewer->output();
    const auto [first, last] = markRange(-60, 40);
    ASSERT_GT(first, 0);
    ASSERT_LT(first + 10, last);
    ASSERT_LT(last, 59);
    click(inWindow({700, 80}));  // The keys back to the view.
    std::size_t mark = viewer->output().size();
    key("v");
    ASSERT_NE(viewer->waitFor("recording: ", mark), std::string::npos) << viewer->output();
    const std::size_t at = viewer->waitFor("video: ", mark, 60s);
    ASSERT_NE(at, std::string::npos) << viewer->output().substr(mark);
    const std::string line = viewer->output().substr(at, viewer->waitFor("\n", at) - 1 - at);
    const std::string path = line.substr(0, line.rfind(": "));

    const std::string cli = skeltest::tmpPath("cli.mp4");
    const std::string command = std::string(SKELETON_CLI) + " render '" + clip + "' --frames " +
                                std::to_string(first) + ":" + std::to_string(last) + " -o '" + cli +
                                "' >/dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const int span = last - first;
    const std::set<int> kept{0, span / 2, span};
    const std::vector<int> order(kept.begin(), kept.end());
    const skeltest::VideoInfo recorded = skeltest::readVideo(path, kept);
    const skeltest::VideoInfo expected = skeltest::readVideo(cli, kept);
    ASSERT_EQ(recorded.error, "");
    EXPECT_EQ(expected.frames, span + 1);
    EXPECT_EQ(recorded.frames, expected.frames);
    EXPECT_EQ(line.substr(path.size()),
              ": " + std::to_string(expected.frames) + " frames at 15 fps");
    EXPECT_EQ(recorded.width, 800);
    EXPECT_EQ(recorded.height, 600);
    EXPECT_NEAR(recorded.fps, 15.0, 1e-6);
    ASSERT_EQ(recorded.kept.size(), expected.kept.size());
    for (std::size_t i = 0; i < recorded.kept.size(); ++i) {
        EXPECT_GE(skeltest::psnr(recorded.kept[i], expected.kept[i]), 35.0)
            << "frame " << first + order[i];
    }

    // Started and cancelled: nothing but the first video in the folder.
    mark = viewer->output().size();
    key("v");
    ASSERT_NE(viewer->waitFor("recording: ", mark), std::string::npos);
    key("v");
    ASSERT_NE(viewer->waitFor("recording cancelled", mark), std::string::npos)
        << viewer->output().substr(mark);
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        files.push_back(entry.path().string());
    }
    EXPECT_EQ(files, std::vector<std::string>{path});
}

namespace {

// What `skeleton-cli render` draws of the kicking human with `options`, the
// size of the view.
skel::Image cliKick(const std::string& options) {
    return cliRender("'" + kHuman + "' --pose '" + skeltest::dataPath("poses/human-kick.pose") +
                     "' --size " + std::to_string(kViewWidth) + "x" + std::to_string(kViewHeight) +
                     " " + options);
}

}  // namespace

// Keys 3, 7, 1 and 5 give the views skeleton-cli renders with --rotate,
// --view and --ortho.
TEST_F(ViewerE2E, CameraPresetsAreTheViewsTheCliRenders) {
    start({kHuman, "--pose", skeltest::dataPath("poses/human-kick.pose"), "--screenshot-dir",
           skeltest::tmpDir()});
    key("3");
    viewer->drain(150);
    expectMatches(cliKick("--rotate 0,-90,0"), screenshot(), "key 3: the side");
    key("7");
    viewer->drain(150);
    expectMatches(cliKick("--view top"), screenshot(), "key 7: the top");
    key("5");
    viewer->drain(150);
    expectMatches(cliKick("--view top --ortho"), screenshot(), "key 5: orthographic");
    key("3");
    viewer->drain(150);
    expectMatches(cliKick("--view side --ortho"), screenshot(), "a preset keeps the lens");
    key("5");
    key("1");
    viewer->drain(150);
    expectMatches(golden("human-kick"), screenshot(), "key 1 in perspective: the front");
}

// Keys typed into a text box, or after a click that missed every widget,
// never reach the view; a click in the view gives it the keys back.
TEST_F(ViewerE2E, TypingInATextBoxDoesNotReachTheView) {
    start({kHuman, "--pose", skeltest::dataPath("poses/human-kick.pose"), "--screenshot-dir",
           skeltest::tmpDir()});
    const glm::ivec2 path = widget("pose-path");
    click(path);
    xdo("type --delay 50 0r3");
    viewer->drain(150);
    const glm::ivec2 redo = widget("redo");
    const glm::ivec2 background(redo.x + 60, redo.y);  // Beside the last button of its row.
    click(background);
    key("0");
    key("3");
    viewer->drain(150);
    click(inWindow({700, 80}));  // Empty view: the keys are the view's again.
    expectMatches(golden("human-kick"), screenshot(), "nothing typed reached the view");
    key("0");
    viewer->drain(150);
    expectMatches(golden("human-rest"), screenshot(), "with the view's focus, 0 resets the pose");
}

namespace {

// The bottom `fraction` of an image's rows.
skel::Image bottomRows(const skel::Image& image, float fraction) {
    skel::Image out;
    out.width = image.width;
    const int first = static_cast<int>(static_cast<float>(image.height) * (1.0f - fraction));
    out.height = image.height - first;
    out.rgba.assign(image.rgba.begin() + static_cast<std::ptrdiff_t>(first) * image.width * 4,
                    image.rgba.end());
    return out;
}

}  // namespace

// With Follow root on (a CMU clip), an IK drag of the hand moves the arm
// and nothing else: the legs stay on the very same pixels during the drag
// and after it.
TEST_F(ViewerE2E, AnIkDragWithFollowRootDoesNotSlideTheFigure) {
    start({kCmu, "--screenshot-dir", skeltest::tmpDir()});
    key("g");
    viewer->drain(200);
    const skel::Image before = screenshot();
    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeleton(kCmu.c_str()));
    skel::app::PickInput in;
    in.joints = m.jointMatList.data();
    in.jointCount = m.jointCount();
    in.fit = skel::render::fitFor(m, skel::render::UpAxis::kY);
    in.pivot = glm::vec3(in.fit.matrix * m.jointMatList[m.rootIndex()][3]);
    const int hand = m.findJoint("LeftHand");
    const glm::vec2 at(skel::app::projectToScreen(in, glm::vec3(m.jointMatList[hand][3])));
    const glm::ivec2 from(glm::round(at));
    drag(inWindow(from), inWindow(from + glm::ivec2(-30, -60)), "Alt_L");
    const skel::Image after = screenshot();
    expectDiffers(before, after, "the arm moved");
    expectMatches(bottomRows(before, 0.35f), bottomRows(after, 0.35f), "the legs did not slide");
}

// Two files: two characters, each in its colour; a click on the second's
// joint selects it, and an edit and Save motion as write the second's clip
// alone. A file that fails to load (here the first) adds nothing and says
// why; the others open.
TEST_F(ViewerE2E, TwoCharactersDrawPickAndSaveApart) {
    const std::string walk = skeltest::bvhPath("walk01_zxy.bvh");
    const std::string missing = skeltest::tmpPath("missing.bvh");
    start({missing, walk, kCmu, "--screenshot-dir", skeltest::tmpDir()});
    ASSERT_NE(viewer->waitFor("ui: character-1 "), std::string::npos) << viewer->output();
    EXPECT_NE(skeltest::readAll(skeltest::tmpPath("viewer-stderr.txt")).find(missing + ": error: "),
              std::string::npos);
    // The panel's status line says it too, once the others are added.
    viewer->drain(200);
    EXPECT_NE(skeltest::readAll(skeltest::tmpPath("viewer-stderr.txt"))
                  .find("Added 1 character. 1 file did not open:\n" + missing + ": error: "),
              std::string::npos)
        << skeltest::readAll(skeltest::tmpPath("viewer-stderr.txt"));
    EXPECT_EQ(viewer->output().find("ui: character-2 "), std::string::npos);
    click(widget("layout-row"));
    const skel::Image shot = screenshot();
    // Green for the first, Okabe-Ito blue for the second, side by side.
    const auto isGreen = [](const std::uint8_t* p) { return p[1] > p[0] + 40 && p[1] > p[2] + 40; };
    const auto isBlue = [](const std::uint8_t* p) { return p[2] > p[0] + 60 && p[2] > p[1] + 20; };
    double greens = 0.0, blues = 0.0;
    double greenX = 0.0, blueX = 0.0;
    std::vector<glm::ivec2> spheres;  // Blue pixels inside a joint's sphere.
    for (int y = 3; y + 3 < shot.height; ++y) {
        for (int x = 3; x + 3 < shot.width; ++x) {
            if (isGreen(shot.pixel(x, y))) {
                ++greens, greenX += x;
            }
            if (!isBlue(shot.pixel(x, y))) {
                continue;
            }
            ++blues, blueX += x;
            int around = 0;  // A joint's sphere is the thickest blue.
            for (int dy = -3; dy <= 3; ++dy) {
                for (int dx = -3; dx <= 3; ++dx) {
                    around += isBlue(shot.pixel(x + dx, y + dy)) ? 1 : 0;
                }
            }
            if (around == 49) {
                spheres.emplace_back(x, y);
            }
        }
    }
    ASSERT_GT(greens, 200);
    ASSERT_GT(blues, 200);
    EXPECT_LT(greenX / greens + 50.0, blueX / blues) << "the row puts the second to the right";
    // The sphere nearest the blue figure's middle: a joint of its spine, which
    // picking takes (a cluster of End Sites at the fingertips it skips).
    ASSERT_FALSE(spheres.empty());
    const glm::vec2 middle(blueX / blues, 0.5 * shot.height);
    glm::ivec2 densest = spheres.front();
    for (const glm::ivec2& p : spheres) {
        if (glm::distance(glm::vec2(p), middle) < glm::distance(glm::vec2(densest), middle)) {
            densest = p;
        }
    }
    click(inWindow(densest));
    ASSERT_NE(viewer->waitFor("selected character cmu_01_01_zyx\n"), std::string::npos)
        << viewer->output();
    ASSERT_NE(viewer->waitFor("selected joint "), std::string::npos) << viewer->output();
    // "name:joint" at the prompt names the character; the edit is its own.
    key("c");
    answer("Enter a joint", "cmu_01_01_zyx:LeftArm 0 0 40");
    ASSERT_NE(viewer->waitFor("set to 0 0 40"), std::string::npos) << viewer->output();
    viewer->drain(300);  // The pass after the answer lays the panel out without the prompt's line.
    // The scene's onion skin, its edit included (the ghost of frame 0 shows
    // it), is the CLI's strobe of the files as saved below: the scene
    // timeline's frames 0, 10, 20 and 30 (at the first file's rate). The row
    // is laid out again for the edited clip's box, as the CLI lays it out.
    click(widget("layout-row"));
    click(widget("onion-skin"));
    typeIntoSlider("onion-after", "0");
    std::size_t mark = viewer->output().size();
    typeIntoSlider("frame-slider", "30");
    ASSERT_NE(viewer->waitFor("state: frame 30\n", mark), std::string::npos) << viewer->output();
    click(inWindow({700, 80}));  // The keys back to the view ('s' is the view's).
    const skel::Image onion = screenshot();
    const std::string saved = skeltest::tmpPath("second-character.bvh");
    // The Characters section pushes the File section below the window: the
    // panel scrolls (the wheel over it) until its field is in view.
    for (int turn = 0; turn < 20 && widget("motion-path").y > kViewHeight - 20; ++turn) {
        xdo("mousemove --window " + window + " 150 300 click 5");
        viewer->drain(150);
    }
    ASSERT_LT(widget("motion-path").y, kViewHeight - 20);
    ASSERT_TRUE(saveMotionAs(saved)) << viewer->output();
    SkeletalModel original, written;
    ASSERT_TRUE(original.loadSkeleton(kCmu.c_str()));
    ASSERT_TRUE(written.loadSkeleton(saved.c_str()));
    ASSERT_EQ(written.jointCount(), original.jointCount());
    ASSERT_EQ(written.clip().frameCount, original.clip().frameCount);
    const int arm = written.findJoint("LeftArm");
    ASSERT_GE(arm, 0);
    EXPECT_NEAR(written.jointAngles(arm).z, 40.0f, 1e-3f);
    EXPECT_NE(written.jointAngles(arm), original.jointAngles(arm));
    written.setFrame(1);
    original.setFrame(1);
    for (std::size_t j = 0; j < original.jointCount(); ++j) {
        const glm::vec3 d =
            written.jointAngles(static_cast<int>(j)) - original.jointAngles(static_cast<int>(j));
        EXPECT_LT(glm::length(d), 1e-3f) << "only the frame shown was edited: joint " << j;
    }
    expectMatches(cliRender("'" + walk + "' '" + saved + "' --layout row --strobe 0:30:10"), onion,
                  "the scene's onion skin");
    // Removing a character with unsaved changes asks first; Esc keeps it.
    key("c");
    answer("Enter a joint", "cmu_01_01_zyx:LeftArm 0 0 50");
    ASSERT_NE(viewer->waitFor("set to 0 0 50"), std::string::npos) << viewer->output();
    for (int turn = 0; turn < 20 && widget("remove-1").y < 20; ++turn) {
        xdo("mousemove --window " + window + " 150 300 click 4");
        viewer->drain(150);
    }
    mark = viewer->output().size();
    click(widget("remove-1"));
    ASSERT_NE(viewer->waitFor("Unsaved changes in cmu_01_01_zyx: press Enter in the window to "
                              "remove cmu_01_01_zyx without saving, Esc to cancel.",
                              mark),
              std::string::npos)
        << viewer->output().substr(mark);
    key("Escape");
    ASSERT_NE(viewer->waitFor("Cancelled: nothing changed.", mark), std::string::npos);
    EXPECT_EQ(viewer->output().find("Removed cmu_01_01_zyx.", mark), std::string::npos);
    // Save first saves the character the question is about, to the File
    // section's path, then removes it.
    mark = viewer->output().size();
    click(widget("remove-1"));
    ASSERT_NE(viewer->waitFor("Unsaved changes in cmu_01_01_zyx", mark), std::string::npos);
    click(widget("save-first"));
    EXPECT_NE(viewer->waitFor("Removed cmu_01_01_zyx.", mark), std::string::npos)
        << viewer->output().substr(mark);
    ASSERT_TRUE(written.loadSkeleton(saved.c_str()));
    written.setFrame(150);  // Scene frame 30 at 24 fps: 1.25 s, the CMU clip's frame 150.
    EXPECT_NEAR(written.jointAngles(arm).z, 50.0f, 1e-3f);
    EXPECT_EQ(screenshot().width, kViewWidth) << "the window goes on";
}
