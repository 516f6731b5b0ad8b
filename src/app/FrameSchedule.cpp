#include "app/FrameSchedule.h"

#include <algorithm>

namespace skel::app {

double FrameSchedule::sleepSeconds(double now, bool playing) const {
    if (m_touched || m_again) {
        return 0.0;
    }
    return playing ? std::max(0.0, m_nextFrame - now) : kIdleWakeSeconds;
}

void FrameSchedule::begin(double now) {
    m_afterInput = m_touched;
    m_touched = false;
    m_again = false;
    m_nextFrame = now + kPlaybackFrameSeconds;
}

}  // namespace skel::app
