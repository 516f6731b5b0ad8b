// Ask: nothing unsaved is lost without asking. Every action that would throw
// away unsaved changes (opening another skeleton or motion over an edited
// one, quitting, removing or replacing a character) goes through request():
// with nothing unsaved it is done at once; else it waits here, and the
// window asks its question (a window in the view, Enter or Esc, and the
// terminal) until it is answered. discard() then does exactly the action
// that was asked for, and cancel() forgets it, changing nothing at all. One
// question waits at a time: a new request replaces the one waiting. No window,
// GL or Dear ImGui in here.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace skel::app {

class Session;

// What would be lost, and by what.
struct Question {
    std::string subject;  // What has the unsaved changes: a name as shown ("walk").
    std::string action;   // What loses them, as a button says it: "Open run.bvh", "Quit".
    bool plural = false;  // The subject is several ("walk and run"): "have", not "has".
    // The sessions whose changes would be lost, which "Save first" saves,
    // each to its own file (they outlive the question, as the window's do).
    std::vector<Session*> sessions{};
};

class Ask {
  public:
    using Action = std::function<void()>;

    // Does `action` now and returns true when nothing is `unsaved`; else
    // holds it with `question` (in place of any question waiting) until
    // discard() or cancel(), and returns false.
    bool request(bool unsaved, Question question, Action action);
    bool pending() const { return static_cast<bool>(m_action); }
    // How many requests have waited so far (the window says each once).
    std::uint64_t asked() const { return m_asked; }
    // The question waiting (empty when none).
    const Question& question() const { return m_question; }
    // Does the waiting action, once, and forgets the question (the action
    // may ask a question of its own); nothing when none waits.
    void discard();
    // Forgets the waiting action without doing it.
    void cancel();

    // What the window says: "walk has unsaved changes." ...
    std::string headline() const;
    // ... on its button: "Open run.bvh without saving" ...
    std::string discardLabel() const;
    // ... and on the terminal: "Unsaved changes in walk: press Enter in the
    // window to open run.bvh without saving, Esc to cancel."
    std::string terminalLine() const;

  private:
    Question m_question;
    Action m_action;
    std::uint64_t m_asked = 0;
};

// The name a model's unsaved changes are told under: its file's stem
// (skel::displayName of its source).
std::string unsavedName(const Session& session);

// Opens each of `paths` in order as Session::openFile does; before a file
// that would replace a model with unsaved changes (Session::opensSkeleton;
// a pose or .limits file is applied, undoably, and never asks) it asks:
// Discard opens that file and the rest (asking again if they call for it),
// Cancel opens none of the rest. The files before it are opened already.
// The session must outlive the question (the window's does).
void openAsking(Ask& ask, Session& session, std::vector<std::string> paths);
// Opens `path` as a skeleton (Session::openSkeleton, whatever its name ends
// in: a recent file), asking first when the model has unsaved changes.
void openSkeletonAsking(Ask& ask, Session& session, const std::string& path);

}  // namespace skel::app
