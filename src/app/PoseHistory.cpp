#include "app/PoseHistory.h"

namespace skel::app {

void PoseHistory::push(const Pose& before, int frame) {
    m_undo.push_back(Step{before, frame});
    m_bytes += bytes(before);
    for (const Step& s : m_redo) {
        m_bytes -= bytes(s.pose);
    }
    m_redo.clear();
    while (m_bytes > kMaxBytes && m_undo.size() > 1) {
        m_bytes -= bytes(m_undo.front().pose);
        m_undo.pop_front();
    }
}

void PoseHistory::record(const Pose& before, const Pose& after, int frame) {
    if (before != after) {
        push(before, frame);
    }
}

void PoseHistory::begin(const Pose& current, int frame) {
    if (!m_pending) {
        m_pending = Step{current, frame};
    }
}

void PoseHistory::end(const Pose& current) {
    if (m_pending) {
        record(m_pending->pose, current, m_pending->frame);
        m_pending.reset();
    }
}

// The top step of `from` becomes `current`; what was current goes onto `to`
// with the same frame.
bool PoseHistory::move(std::deque<Step>& from, std::deque<Step>& to, Pose& current,
                       std::size_t& total) {
    if (from.empty()) {
        return false;
    }
    to.push_back(Step{current, from.back().frame});
    total += bytes(current);
    current = std::move(from.back().pose);
    total -= bytes(current);
    from.pop_back();
    return true;
}

bool PoseHistory::undo(Pose& current) {
    return move(m_undo, m_redo, current, m_bytes);
}

bool PoseHistory::redo(Pose& current) {
    return move(m_redo, m_undo, current, m_bytes);
}

void PoseHistory::clearRedo() {
    for (const Step& s : m_redo) {
        m_bytes -= bytes(s.pose);
    }
    m_redo.clear();
}

void PoseHistory::clear() {
    m_undo.clear();
    m_redo.clear();
    m_pending.reset();
    m_bytes = 0;
}

}  // namespace skel::app
