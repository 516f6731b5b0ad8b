// App: Record, the 'v' key and the panel's control - a video of the view
// while the clip plays from its first to its last frame (or over the
// timeline's range), taken at motion time (Recorder.h).
#include <ctime>
#include <iostream>

#include "app/App.h"
#include "app/Terminal.h"

namespace skel::app {

void App::toggleRecording() {
    if (m_recorder.progress().active) {
        m_recorder.cancel();
        say("recording cancelled: nothing written\n");
        m_panel.setRecording(m_recorder.progress());
        return;
    }
    const Player& clock = m_cast.clock();  // One clip's, or the scene's.
    const PixelRect view = viewPixels();
    if (!clock.hasClip()) {
        say("record: the model has no motion to record\n");
        return;
    }
    if (view.width < 2 || view.height < 2) {
        say("record: the view is too small to record\n");
        return;
    }
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    const std::string path =
        m_screenshotDir + "/skeleton-" + stamp + "-" + std::to_string(++m_screenshots) + ".mp4";
    m_cast.clock().pause();
    Diagnostic diag;
    // The timeline's range, when one is set (one character: a scene's
    // timeline has none); else the whole timeline.
    std::optional<EditRange> range = session().motionEdits().range;
    if (m_cast.several()) {
        range.reset();
    }
    if (!m_recorder.start(path, clock.frames(), clock.frameTime(), view.width & ~1,
                          view.height & ~1, diag, range ? range->first : 0,
                          range ? range->last : -1)) {
        std::cerr << diag.str() << '\n';
        return;
    }
    say("recording: " + path + "\n");
    m_panel.setRecording(m_recorder.progress());
}

// The panel's request, and the end of a recording: said on the terminal.
void App::updateRecording(const RecordRequest& request) {
    if (request.start || request.cancel) {
        toggleRecording();
    }
    std::string message;
    bool failed = false;
    if (m_recorder.poll(message, failed)) {
        (failed ? std::cerr : std::cout) << message << std::endl;
        session().showFrame();  // Back to the player's frame (the clock's, with several).
        m_cast.sync();
        m_frames.touch();
    }
    m_panel.setRecording(m_recorder.progress());
}

// Before drawing the view: shows the motion at the next frame's time. After:
// hands what was drawn to the recorder.
void App::recordFrame(bool before) {
    if (!m_recorder.wantsFrame()) {
        return;
    }
    if (before) {
        m_cast.showTime(m_recorder.nextTime());
        return;
    }
    Image image = evenPart(Image{m_target.width(), m_target.height(), m_target.readPixels()});
    if (!m_recorder.take(std::move(image))) {
        m_recorder.cancel();
        say("recording cancelled: the view changed size; nothing written\n");
    }
}

}  // namespace skel::app
