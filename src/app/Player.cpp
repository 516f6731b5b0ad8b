#include "app/Player.h"

#include <algorithm>
#include <cmath>

namespace skel::app {

void Player::setClip(int frames, double frameTime) {
    const bool valid = frames > 0 && frameTime > 0.0 && std::isfinite(frameTime);
    m_frames = valid ? frames : 0;
    m_frameTime = valid ? frameTime : 1.0 / 30.0;
    m_time = 0.0;
    m_playing = false;
}

int Player::frame() const {
    if (m_frames == 0) {
        return 0;
    }
    const double nearest = std::floor(m_time / m_frameTime + 0.5);
    return std::clamp(static_cast<int>(nearest), 0, m_frames - 1);
}

void Player::play() {
    if (m_frames < 2) {
        return;
    }
    if (!m_loop && frame() == m_frames - 1) {
        m_time = 0.0;
    }
    m_playing = true;
}

void Player::pause() {
    m_playing = false;
    m_time = frame() * m_frameTime;
}

void Player::setSpeed(float speed) {
    if (std::isfinite(speed)) {
        m_speed = std::clamp(speed, kMinSpeed, kMaxSpeed);
    }
}

void Player::advance(double wallSeconds) {
    if (!m_playing || !(wallSeconds > 0.0) || !std::isfinite(wallSeconds)) {
        return;
    }
    m_time += wallSeconds * m_speed;
    const double last = (m_frames - 1) * m_frameTime;
    if (m_loop) {
        // One frame time from the last frame back to the first.
        m_time = std::fmod(m_time, m_frames * m_frameTime);
    } else if (m_time >= last) {
        m_time = last;
        m_playing = false;
    }
}

void Player::follow(double seconds, bool playing) {
    if (m_frames == 0 || !std::isfinite(seconds)) {
        return;
    }
    m_time = std::clamp(seconds, 0.0, (m_frames - 1) * m_frameTime);
    m_playing = playing && m_frames >= 2;
    if (!m_playing) {
        m_time = frame() * m_frameTime;
    }
}

void Player::seek(int frame) {
    m_playing = false;
    m_time = m_frames == 0 ? 0.0 : std::clamp(frame, 0, m_frames - 1) * m_frameTime;
}

}  // namespace skel::app
