#include "app/PoseHistory.h"

namespace skel::app {

void PoseHistory::push(const Pose& before) {
    m_undo.push_back(before);
    m_bytes += bytes(before);
    for (const Pose& p : m_redo) {
        m_bytes -= bytes(p);
    }
    m_redo.clear();
    while (m_bytes > kMaxBytes && m_undo.size() > 1) {
        m_bytes -= bytes(m_undo.front());
        m_undo.pop_front();
    }
}

void PoseHistory::record(const Pose& before, const Pose& after) {
    if (before != after) {
        push(before);
    }
}

void PoseHistory::begin(const Pose& current) {
    if (!m_pending) {
        m_pending = current;
    }
}

void PoseHistory::end(const Pose& current) {
    if (m_pending) {
        record(*m_pending, current);
        m_pending.reset();
    }
}

bool PoseHistory::undo(Pose& current) {
    if (m_undo.empty()) {
        return false;
    }
    m_redo.push_back(current);
    m_bytes += bytes(current);
    current = std::move(m_undo.back());
    m_bytes -= bytes(current);
    m_undo.pop_back();
    return true;
}

bool PoseHistory::redo(Pose& current) {
    if (m_redo.empty()) {
        return false;
    }
    m_undo.push_back(current);
    m_bytes += bytes(current);
    current = std::move(m_redo.back());
    m_bytes -= bytes(current);
    m_redo.pop_back();
    return true;
}

void PoseHistory::clear() {
    m_undo.clear();
    m_redo.clear();
    m_pending.reset();
    m_bytes = 0;
}

}  // namespace skel::app
