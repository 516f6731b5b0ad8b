#include "app/Cast.h"

#include "app/Ask.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "skeleton/formats/Export.h"

namespace skel::app {

namespace {

// A model as the scene measures it: the same skeleton and clip (a .skel
// model: its pose, one frame), made from the records a BVH file of it is
// written from (models are not copied).
SkeletalModel measuredCopy(const SkeletalModel& m) {
    SkelData data;
    Clip clip;
    exportRecords(m, ExportMotion::kAsLoaded, data, clip);
    SkeletalModel copy;
    copy.loadSkeletonData(std::move(data), std::move(clip), m.sourceName());
    return copy;
}

// What a copy of the session's model shows changed when this did: its
// clip's version (every edit), or without a clip its version (every pose).
std::uint64_t pictureVersion(const Session& s) {
    return s.player().hasClip() ? s.clipVersion() : s.version();
}

}  // namespace

Cast::Cast(Session first) {
    m_sessions.push_back(std::make_unique<Session>(std::move(first)));
    adopt(0);
}

void Cast::select(std::size_t i) {
    if (i < m_sessions.size()) {
        m_selected = i;
        m_playedSelected = m_sessions[i]->player().playing();
    }
}

// Character i's copy of its session's model (a new character when i is
// the scene's size), name and pickable joints.
void Cast::adopt(std::size_t i) {
    const SkeletalModel& m = m_sessions[i]->model();
    if (i == m_scene.size()) {
        m_scene.add(measuredCopy(m), m.sourceName());
        m_loads.push_back(0);
        m_pictured.push_back(0);
        m_measured.push_back(0);
        m_unpickable.emplace_back();
    } else {
        std::vector<std::string> taken;
        for (std::size_t k = 0; k < m_scene.size(); ++k) {
            if (k != i) {
                taken.push_back(m_scene[k].name);
            }
        }
        m_scene.replace(i, measuredCopy(m));
        m_scene[i].name = skel::displayName(m.sourceName(), taken);
    }
    m_loads[i] = m_sessions[i]->loads();
    m_pictured[i] = m_measured[i] = pictureVersion(*m_sessions[i]);
    m_unpickable[i].assign(m.jointCount(), 0);
    for (std::size_t j = 0; j < m.jointCount(); ++j) {
        m_unpickable[i][j] = !m.joint(j).channels.hasRotation();
    }
}

void Cast::add(Session session) {
    if (!several()) {
        // The scene's clock starts where the one character's player is.
        const Player& first = m_sessions[0]->player();
        m_clock.setSpeed(first.speed());
        m_clock.setLoop(first.loop());
        m_clock.setClip(first.frames(), first.frameTime());
        m_clock.follow(m_scene[0].timeOffset + first.time(), first.playing());
    }
    ++m_changes;
    m_sessions.push_back(std::make_unique<Session>(std::move(session)));
    adopt(m_sessions.size() - 1);
    select(m_sessions.size() - 1);
    retime();
    sync();
}

bool Cast::remove(std::size_t i) {
    if (!several() || i >= m_sessions.size()) {
        return false;
    }
    const auto at = static_cast<std::ptrdiff_t>(i);
    m_changes += m_sessions[i]->loads() + 1;
    m_sessions.erase(m_sessions.begin() + at);
    m_loads.erase(m_loads.begin() + at);
    m_pictured.erase(m_pictured.begin() + at);
    m_measured.erase(m_measured.begin() + at);
    m_unpickable.erase(m_unpickable.begin() + at);
    m_scene.remove(i);
    if (m_selected > i || m_selected == m_sessions.size()) {
        --m_selected;
    }
    m_playedSelected = m_sessions[m_selected]->player().playing();
    if (several()) {
        retime();
    } else {
        // The one left keeps the scene's speed and loop, at its moment.
        Player& p = m_sessions[0]->player();
        p.setSpeed(m_clock.speed());
        p.setLoop(m_clock.loop());
        p.follow(skel::Scene::localTime(m_scene[0], m_clock.time()), false);
        m_sessions[0]->showFrame();
    }
    sync();
    return true;
}

bool Cast::anyUnsaved() const {
    return !unsavedNames().empty();
}

std::vector<std::string> Cast::unsavedNames() const {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < m_sessions.size(); ++i) {
        if (m_sessions[i]->unsaved()) {
            names.push_back(several() ? m_scene[i].name : unsavedName(*m_sessions[i]));
        }
    }
    return names;
}

std::uint64_t Cast::loads() const {
    std::uint64_t sum = m_changes;
    for (const auto& s : m_sessions) {
        sum += s->loads();
    }
    return sum;
}

void Cast::retime() {
    if (!several()) {
        return;
    }
    double frameTime = 0.0;
    for (const auto& s : m_sessions) {
        if (frameTime == 0.0 && s->player().hasClip()) {
            frameTime = s->player().frameTime();
        }
    }
    const double t = m_clock.time();
    const bool playing = m_clock.playing();
    const double duration = m_scene.duration();
    const int frames =
        frameTime > 0.0 ? static_cast<int>(std::floor(duration / frameTime + 0.5)) + 1 : 0;
    m_clock.setClip(frames, frameTime);
    m_clock.follow(t, playing);
}

void Cast::tick(double wallSeconds) {
    if (!several()) {
        selectedSession().tick(wallSeconds);
    } else {
        m_clock.advance(wallSeconds);
    }
    sync();
}

void Cast::showTime(double t) {
    for (std::size_t i = 0; i < m_sessions.size(); ++i) {
        if (m_sessions[i]->player().hasClip()) {
            m_sessions[i]->showTime(several() ? skel::Scene::localTime(m_scene[i], t) : t);
        }
    }
    showSessions();
}

void Cast::followClock() {
    const Session& chosen = selectedSession();
    const Player& own = chosen.player();
    std::size_t skip = m_sessions.size();
    if (m_clock.playing() && m_playedSelected && !own.playing()) {
        // An edit paused the selected character: the scene pauses with it.
        m_clock.follow(m_scene[m_selected].timeOffset + own.time(), false);
        skip = m_selected;
    }
    for (std::size_t i = 0; i < m_sessions.size(); ++i) {
        m_sessions[i]->setExactFrames(chosen.exactFrames());  // The panel's, for the scene.
        if (i != skip && m_sessions[i]->player().hasClip()) {
            m_sessions[i]->player().follow(localTime(i), m_clock.playing());
            m_sessions[i]->showFrame();
        }
    }
    m_playedSelected = own.playing();
}

void Cast::sync() {
    bool opened = false;
    for (std::size_t i = 0; i < m_sessions.size(); ++i) {
        // A new model, or a clip trimmed or resampled.
        const Player& p = m_sessions[i]->player();
        const Clip& measured = m_scene[i].model.clip();
        if (m_sessions[i]->loads() != m_loads[i] ||
            (p.hasClip() &&
             (p.frames() != measured.frameCount || p.frameTime() != measured.frameTime))) {
            adopt(i);
            opened = true;
        } else {
            refreshCopy(i);
        }
    }
    if (opened) {
        retime();
    }
    if (several()) {
        followClock();
    }
    showSessions();
}

void Cast::showSessions() {
    for (std::size_t i = 0; i < m_sessions.size(); ++i) {
        skel::Character& c = m_scene[i];
        skel::sceneMatrices(m_sessions[i]->model(), c.scale, c.placement, c.joints, c.bones);
    }
}

// Character i's copy given its session's clip (or pose) when it changed.
void Cast::refreshCopy(std::size_t i) {
    const Session& s = *m_sessions[i];
    const std::uint64_t version = pictureVersion(s);
    if (version != m_pictured[i]) {
        // A clip of the same skeleton is copied; a pose, or a clip the copy
        // refuses, makes a new copy (its box measured with it).
        const bool copied = s.player().hasClip() && m_scene[i].model.replaceClip(s.model().clip());
        if (!copied) {
            m_scene.replace(i, measuredCopy(s.model()));
            m_measured[i] = version;
        }
        m_pictured[i] = version;
    }
    if (m_measured[i] != m_pictured[i] && !s.editing()) {
        m_scene.remeasure(i);
        m_measured[i] = m_pictured[i];
    }
}

void Cast::arrange(skel::SceneLayout layout, int up) {
    m_scene.arrange(layout, up);
    sync();
}

double Cast::localTime(std::size_t i) const {
    return skel::Scene::localTime(m_scene[i], clock().time());
}

glm::mat4 Cast::placementMatrix(std::size_t i) const {
    const skel::Character& c = m_scene[i];
    return glm::scale(glm::translate(glm::mat4(1.0f), c.placement), glm::vec3(c.scale));
}

std::optional<std::size_t> Cast::named(std::string_view name) const {
    for (std::size_t i = 0; i < m_scene.size(); ++i) {
        if (m_scene[i].name == name) {
            return i;
        }
    }
    return std::nullopt;
}

std::optional<std::pair<std::size_t, std::string_view>> Cast::qualifiedJoint(
    std::string_view token) const {
    // A character's name may hold ':' too ("take:1"): every split is tried,
    // the longest name first.
    for (std::size_t colon = token.rfind(':'); colon != std::string_view::npos && colon > 0;
         colon = token.rfind(':', colon - 1)) {
        const std::string_view joint = token.substr(colon + 1);
        if (const std::optional<std::size_t> i = named(token.substr(0, colon));
            i && !joint.empty()) {
            return std::pair{*i, joint};
        }
    }
    return std::nullopt;
}

Cast::Hit Cast::pick(const PickInput& scene, glm::vec2 cursor) const {
    Hit best;
    float nearest = 0.0f;
    for (std::size_t i = 0; i < m_sessions.size(); ++i) {
        if (!m_scene.drawn(i)) {
            continue;
        }
        const SkeletalModel& m = m_sessions[i]->model();
        PickInput in = scene;
        in.joints = m.jointMatList.data();
        in.jointCount = m.jointMatList.size();
        in.fit.matrix = scene.fit.matrix * placementMatrix(i);
        in.skip = m_unpickable[i].size() == m.jointCount() ? m_unpickable[i].data() : nullptr;
        const int joint = pickJoint(in, cursor);
        if (joint < 0) {
            continue;
        }
        const float depth =
            projectToScreen(in, glm::vec3(m.jointMatList[static_cast<std::size_t>(joint)][3])).z;
        if (best.joint < 0 || depth < nearest) {
            best = Hit{static_cast<int>(i), joint};
            nearest = depth;
        }
    }
    return best;
}

}  // namespace skel::app
