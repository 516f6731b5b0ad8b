#include "app/Ask.h"

#include <cctype>
#include <filesystem>
#include <utility>

#include "app/Session.h"
#include "skeleton/scene/Scene.h"

namespace skel::app {

namespace {

// "Open run.bvh" for "clips/run.bvh": the button says the file's name.
std::string openAction(const std::string& path) {
    return "Open " + std::filesystem::path(path).filename().string();
}

std::string lowered(std::string s) {
    if (!s.empty()) {
        s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
    }
    return s;
}

// Opens paths[from...] in order; see openAsking.
void openFrom(Ask& ask, Session& session, std::vector<std::string> paths, std::size_t from) {
    for (std::size_t i = from; i < paths.size(); ++i) {
        if (session.unsaved() && Session::opensSkeleton(paths[i])) {
            const Question question{unsavedName(session), openAction(paths[i]), false, {&session}};
            ask.request(true, question, [&ask, &session, paths = std::move(paths), i]() {
                session.openFile(paths[i]);
                openFrom(ask, session, paths, i + 1);
            });
            return;
        }
        session.openFile(paths[i]);
    }
}

}  // namespace

bool Ask::request(bool unsaved, Question question, Action action) {
    if (!unsaved) {
        m_question = Question{};
        m_action = nullptr;
        action();
        return true;
    }
    m_question = std::move(question);
    m_action = std::move(action);
    ++m_asked;
    return false;
}

void Ask::discard() {
    // Taken out first: the action may ask a question of its own.
    const Action action = std::exchange(m_action, nullptr);
    m_question = Question{};
    if (action) {
        action();
    }
}

void Ask::cancel() {
    m_action = nullptr;
    m_question = Question{};
}

std::string Ask::headline() const {
    return m_question.subject + (m_question.plural ? " have" : " has") + " unsaved changes.";
}

std::string Ask::discardLabel() const {
    return m_question.action + " without saving";
}

std::string Ask::terminalLine() const {
    return "Unsaved changes in " + m_question.subject + ": press Enter in the window to " +
           lowered(discardLabel()) + ", Esc to cancel.";
}

std::string unsavedName(const Session& session) {
    return displayName(session.model().sourceName(), {});
}

void openAsking(Ask& ask, Session& session, std::vector<std::string> paths) {
    openFrom(ask, session, std::move(paths), 0);
}

void openSkeletonAsking(Ask& ask, Session& session, const std::string& path) {
    ask.request(session.unsaved(),
                Question{unsavedName(session), openAction(path), false, {&session}},
                [&session, path]() { session.openSkeleton(path); });
}

}  // namespace skel::app
