// Player: the clock of a clip's playback, with no window in it. Time moves
// with the wall clock times the speed, however often advance() is called: a
// slow frame skips frames, it never slows the motion. Paused, the time is on
// a frame, the one that edits change.
#pragma once

namespace skel::app {

class Player {
  public:
    static constexpr float kMinSpeed = 0.1f;
    static constexpr float kMaxSpeed = 4.0f;

    // A clip of `frames` frames, `frameTime` seconds apart (frames 0 or a
    // frame time that is not positive: nothing to play). Paused on frame 0.
    void setClip(int frames, double frameTime);

    bool hasClip() const { return m_frames > 0; }
    int frames() const { return m_frames; }
    double frameTime() const { return m_frameTime; }

    // Play from where it is; at the end of a clip that does not loop, from
    // the start. Pausing puts the time on the nearest frame.
    void play();
    void pause();
    void toggle() { m_playing ? pause() : play(); }
    bool playing() const { return m_playing; }

    void setSpeed(float speed);  // Clamped to [kMinSpeed, kMaxSpeed].
    float speed() const { return m_speed; }
    // Looping, time runs on from the last frame to the first one frame time
    // later; without, playback stops (paused) on the last frame.
    void setLoop(bool loop) { m_loop = loop; }
    bool loop() const { return m_loop; }

    // Moves the time by `wallSeconds` of the wall clock (while playing).
    void advance(double wallSeconds);

    // Goes to a frame (clamped to the clip) or `frames` frames on from the
    // current one (back when negative), and pauses there.
    void seek(int frame);
    void step(int frames) { seek(frame() + frames); }

    // Puts the time at `seconds` (clamped to the clip) and plays or pauses
    // (paused: on the nearest frame) without any of play()'s rules: how a
    // scene's clock (Cast.h) drives each character's player. Nothing without
    // a clip or for a non-finite time.
    void follow(double seconds, bool playing);

    // Seconds from the first frame; the frame nearest to it.
    double time() const { return m_time; }
    int frame() const;

  private:
    int m_frames = 0;
    double m_frameTime = 1.0 / 30.0;
    double m_time = 0.0;
    float m_speed = 1.0f;
    bool m_loop = true;
    bool m_playing = false;
};

}  // namespace skel::app
