// Cast: the characters the window has open, with no window and no GL in it.
//
// Each character is a Session (its model, selection, undo, unsaved edits,
// range edits, player and Save) beside a skel::Scene character that holds
// what the scene adds: its display name, colour, visible and solo flags,
// placement on the ground, time offset and scale (Scene.h's rules), and its
// scene matrices. The scene character's model is a copy of the session's
// skeleton and clip (skel::exportRecords; a .skel model's pose as one
// frame), made when the session opens a model and given each edit's clip
// (its box measured again once the edit ends). The scene's boxes, scale and
// duration read it, and pictures of other moments pose it; the figures drawn
// are always the session's model now.
//
// Time. With one character the clock is that session's player, so the
// window behaves exactly as with no cast. With several, the clock is the
// scene's: a Player over Scene::duration() (its frames one frame time of the
// first character with a clip apart), and sync() puts every character's
// player at Scene::localTime of the clock's time, playing when it plays,
// paused on its own nearest frame when it is paused (the frame its edits
// change). A session that paused itself while the clock played (an edit
// pauses first, Session.h) pauses the clock at its own moment. Every
// character plays with the selected one's Exact frames setting.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/Picking.h"
#include "app/Player.h"
#include "app/Session.h"
#include "skeleton/scene/Scene.h"

namespace skel::app {

class Cast {
  public:
    // A cast of one character: `first`, selected.
    explicit Cast(Session first);

    std::size_t size() const { return m_sessions.size(); }
    bool several() const { return m_sessions.size() > 1; }

    Session& session(std::size_t i) { return *m_sessions[i]; }
    const Session& session(std::size_t i) const { return *m_sessions[i]; }
    std::size_t selected() const { return m_selected; }
    Session& selectedSession() { return *m_sessions[m_selected]; }
    const Session& selectedSession() const { return *m_sessions[m_selected]; }
    // Selects character i; out of range is ignored.
    void select(std::size_t i);

    // The scene's properties of each character (name, colour, flags,
    // placement, time offset: the window's panel changes them, then calls
    // sync(), or retime() after a time offset).
    skel::Character& character(std::size_t i) { return m_scene[i]; }
    const skel::Character& character(std::size_t i) const { return m_scene[i]; }
    const skel::Scene& scene() const { return m_scene; }

    // Adds a session with a model open as the last character, named by
    // skel::displayName of its model's source name, coloured by
    // skel::characterColour, scaled by the scene's rule, and selects it.
    // Its clock time is where the scene's clock is.
    void add(Session session);
    // Removes character i, unless it is the last one (false). The selection
    // stays on the same character, or moves to the one before.
    bool remove(std::size_t i);

    // Whether any character has unsaved changes (Session::unsaved), and the
    // names of those that have, in order (one character: its file's stem,
    // as unsavedName says it).
    bool anyUnsaved() const;
    std::vector<std::string> unsavedNames() const;

    // Increases whenever a character is added or removed or any character
    // opens a model (the window frames the scene anew); not on select().
    std::uint64_t loads() const;

    // The clock the timeline, play, speed and loop drive (see the top).
    Player& clock() { return several() ? m_clock : selectedSession().player(); }
    const Player& clock() const { return several() ? m_clock : selectedSession().player(); }
    // Moves the clock on by `wallSeconds` and shows every character at it.
    void tick(double wallSeconds);
    // Shows every character at clock time `t` (Session::showTime at its
    // local time: a recording's frames), the clock left where it is; the
    // next sync() shows the clock's moment again.
    void showTime(double t);
    // Takes any model a session opened since, or a clip it trimmed or
    // resampled (its copy, name and scale anew), or edited (its copy's
    // clip), follows the clock (see the top) and makes every character's
    // scene matrices from its model now.
    void sync();
    // The scene to pose at other moments, for pictures (the onion skin's
    // ghosts, trails, footprints: render/ScenePicture.h). Posing it moves
    // the scene matrices: showSessions() after.
    skel::Scene& pictureScene() { return m_scene; }
    // Makes every character's scene matrices from its session's model now.
    void showSessions();
    // After a time offset or a clip's length changed: the clock spans the
    // scene again, at the same time.
    void retime();
    // Sets the placements by the layout (Scene::arrange; up: 1 y, 2 z).
    void arrange(skel::SceneLayout layout, int up);

    // The clip time character i shows at the clock's time.
    double localTime(std::size_t i) const;
    // Positions of character i in scene units: its model's scaled by its
    // scale and moved by its placement (what sceneMatrices does to them).
    glm::mat4 placementMatrix(std::size_t i) const;

    // The character of that display name.
    std::optional<std::size_t> named(std::string_view name) const;
    // "NAME:JOINT", NAME a character's display name: that character and
    // JOINT. Nothing for any other token (a joint name may hold ':' itself,
    // "mixamorig:Hips"), which then means the selected character's joint.
    std::optional<std::pair<std::size_t, std::string_view>> qualifiedJoint(
        std::string_view token) const;

    // The joint under `cursor` (framebuffer pixels) of every drawn
    // character, `scene` giving the view, the scene's fit, pivot and size:
    // each character's joints are tested with the fit times its
    // placementMatrix, End Sites skipped; the nearest hit along the ray wins.
    struct Hit {
        int character = -1;
        int joint = -1;
    };
    Hit pick(const PickInput& scene, glm::vec2 cursor) const;
    // Per joint of character i: 1 for the joints picking skips (End Sites
    // and joints without rotation channels).
    const std::vector<std::uint8_t>& unpickable(std::size_t i) const { return m_unpickable[i]; }

  private:
    void adopt(std::size_t i);
    void refreshCopy(std::size_t i);
    void followClock();

    // Each session stays where it is while others are added or removed, so
    // a question waiting to act on one (Ask.h) still finds it.
    std::vector<std::unique_ptr<Session>> m_sessions;
    skel::Scene m_scene;
    std::vector<std::uint64_t> m_loads;  // Each session's loads() its copy was taken at.
    // The clip version (without a clip: the version) each copy holds, and
    // the one its box was measured at (refreshCopy).
    std::vector<std::uint64_t> m_pictured, m_measured;
    std::vector<std::vector<std::uint8_t>> m_unpickable;
    std::size_t m_selected = 0;
    bool m_playedSelected = false;  // The selected one's player played when last synced.
    std::uint64_t m_changes = 0;    // Adds and removes, and removed sessions' loads.
    Player m_clock;
};

}  // namespace skel::app
