// Recorder: the window's Record. A video of the clip from its first to its
// last frame (or of a span of it: the timeline's range) at the rate skeleton-cli render gives it by
// default (the clip's, at most video::kMaxDefaultFps): frame k is taken at motion time k / fps,
// however long the window takes to draw it, so a slow machine still makes a
// smooth video of the clip's length. The frames are encoded on a thread of
// their own (a FrameWriter), at most two waiting, and the end of the
// encoding (what x264 holds back, the trailer) on another, so the window
// stays responsive. No GL: the window draws each frame and hands it over.
//
// The file is written atomically (VideoWriter): a cancel, a failure or the
// window closing while recording leaves nothing at the path.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "image/FrameWriter.h"
#include "image/Image.h"
#include "skeleton/model/Clip.h"
#include "video/VideoWriter.h"

namespace skel::app {

// What the panel shows of a recording.
struct RecordProgress {
    bool active = false;     // Recording or finishing: Record is replaced by progress.
    bool finishing = false;  // Every frame taken; the encoder is ending.
    std::int64_t taken = 0;
    std::int64_t total = 0;
};

class Recorder {
  public:
    Recorder() = default;
    ~Recorder();  // Cancels a recording.
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    // Starts a video of a timeline of `frames` frames (> 0) `frameTime`
    // seconds apart (a clip's, or a scene's clock) at `path`, each frame
    // width x height (the even part of the view: see evenPart), from frame
    // `first` to `last` (both included; -1: the last frame), frame k at
    // motion time first * frameTime + k / fps, as skeleton-cli render
    // --time-range of that span (or --frames first:last, for a timeline of
    // at most kMaxDefaultFps). False, with `diag`, when the video cannot be
    // opened.
    bool start(const std::string& path, int frames, double frameTime, int width, int height,
               Diagnostic& diag, int first = 0, int last = -1);

    // Whether a frame is to be taken now, and its motion time in seconds.
    bool wantsFrame() const { return m_active && !m_finishing && m_taken < m_total; }
    double nextTime() const;
    // The next frame (width x height as started): queued for the encoder,
    // waiting only while two frames already wait. False for another size.
    bool take(Image image);

    // Called once a loop: when the last frame is taken, starts the ending;
    // when the ending is done, returns true with `message` ("video: PATH:
    // N frames at F fps" or the error) and the recorder is idle again.
    bool poll(std::string& message, bool& failed);

    // Stops a recording: nothing is left at the path.
    void cancel();

    RecordProgress progress() const;
    const std::string& path() const { return m_path; }

  private:
    std::string m_path;
    std::unique_ptr<video::VideoWriter> m_video;
    std::unique_ptr<FrameWriter> m_encoder;
    std::thread m_finisher;
    std::atomic<bool> m_finished{false};
    bool m_ok = false;
    Diagnostic m_failure;
    video::Rate m_rate;
    double m_start = 0.0;  // The first frame's motion time, in seconds.
    int m_width = 0;
    int m_height = 0;
    std::int64_t m_taken = 0;
    std::int64_t m_total = 0;
    bool m_active = false;
    bool m_finishing = false;
};

// The top-left part of `image` with an even width and height (H.264 in
// yuv420p needs them): `image` itself when they are even.
Image evenPart(Image image);

}  // namespace skel::app
