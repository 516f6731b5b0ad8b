// App: several characters in the window (Cast.h) - adding and removing
// them, selecting one by picking or by the prompt's "name:joint", their
// panel section, their names over the view and the scene's drawing (see
// App.h).
#include <imgui.h>

#include <iostream>
#include <string_view>

#include "app/App.h"

#include <glm/common.hpp>
#include "app/Screenshot.h"
#include "app/Terminal.h"
#include "render/SceneFrame.h"
#include "skeleton/formats/Diagnostic.h"

namespace skel::app {

bool App::addCharacter(const std::string& path, const GltfOptions& gltf) {
    Session added;
    if (!Session::opensSkeleton(path) || !added.openSkeleton(path, gltf)) {
        const std::string why = Session::opensSkeleton(path)
                                    ? added.message()
                                    : path + ": error: not a .skel, .bvh, .gltf or .glb file";
        session().warn(why + "; no character was added");
        m_toldMessage = session().message();  // Said now: several may fail in a row.
        std::cerr << m_toldMessage << std::endl;
        return false;
    }
    added.setExactFrames(session().exactFrames());
    m_cast.add(std::move(added));
    session().note("Added " + m_cast.character(m_cast.selected()).name + " (" + path + ").");
    m_frames.touch();
    return true;
}

void App::addCharacters(const std::vector<std::string>& paths, const GltfOptions& gltf,
                        std::vector<std::string> failed) {
    const std::size_t selected = m_cast.selected();
    std::size_t added = 0;
    for (const std::string& path : paths) {
        if (addCharacter(path, gltf)) {
            ++added;
        } else {
            failed.push_back(m_toldMessage.substr(0, m_toldMessage.rfind("; no character")));
        }
    }
    m_cast.select(selected);
    const std::string done = added > 0 ? "Added " + skel::counted(added, "character") + ". " : "";
    if (!failed.empty()) {
        std::string why = done + skel::counted(failed.size(), "file") + " did not open:";
        for (const std::string& f : failed) {
            why += "\n" + f;
        }
        session().warn(why);
    } else if (added > 0) {
        session().note(done.substr(0, done.size() - 1));
    }
}

void App::removeCharacter(std::size_t i) {
    if (i >= m_cast.size() || !m_cast.several()) {
        return;
    }
    // The answer finds the character by its session, which stays in place
    // while others come and go (Cast.h).
    Session* target = &m_cast.session(i);
    const std::string name = m_cast.character(i).name;
    m_ask.request(target->unsaved(), Question{name, "Remove " + name, false, {target}},
                  [this, target] {
                      for (std::size_t k = 0; k < m_cast.size(); ++k) {
                          if (&m_cast.session(k) == target) {
                              removeCharacterNow(k);
                              return;
                          }
                      }
                  });
}

void App::removeCharacterNow(std::size_t i) {
    const std::string name = m_cast.character(i).name;
    const std::size_t selected = m_cast.selected();
    if (m_cast.remove(i)) {
        if (selected == i && m_prompt.active()) {
            m_prompt.cancel();
            say("\nIts character was removed: the 'c' prompt is cancelled.\n");
        }
        m_ik = IkDrag{};
        m_hovered = -1;
        session().note("Removed " + name + ".");
        m_frames.touch();
    }
}

void App::selectCharacter(std::size_t i) {
    if (i >= m_cast.size() || i == m_cast.selected()) {
        return;
    }
    if (m_prompt.active()) {
        m_prompt.cancel();  // It asked about another character's joints.
        say("\nAnother character was selected: the 'c' prompt is cancelled.\n");
    }
    m_cast.select(i);
    m_toldMessage = session().message();  // Its last message is not news.
    m_heldFit.reset();
    m_hovered = -1;
    say("selected character " + m_cast.character(i).name + "\n");
    m_frames.touch();
}

// The view with several characters: the scene's fit, for scene units.
PickInput App::scenePickInput() const {
    PickInput in = pickInput();
    in.fit = baseFit();
    in.joints = nullptr;
    in.jointCount = 0;
    in.skip = nullptr;
    return in;
}

// A press on a joint of another character selects that character first.
void App::selectCharacterAt(glm::vec2 cursor) {
    if (!m_cast.several() || overUi(cursor)) {
        return;
    }
    const Cast::Hit hit = m_cast.pick(scenePickInput(), inView(cursor));
    if (hit.character >= 0) {
        selectCharacter(static_cast<std::size_t>(hit.character));
    }
}

// While the 'c' prompt asks for a joint, "NAME:JOINT" selects character
// NAME and asks about its joints; the line goes on with JOINT.
std::string App::routePromptLine(const std::string& line) {
    if (!m_cast.several() || !m_prompt.active() || m_prompt.pendingJoint() >= 0) {
        return line;
    }
    const std::size_t begin = line.find_first_not_of(" \t\r");
    if (begin == std::string::npos) {
        return line;
    }
    const std::size_t end = std::min(line.find_first_of(" \t\r", begin), line.size());
    const auto ref = m_cast.qualifiedJoint(std::string_view(line).substr(begin, end - begin));
    if (!ref) {
        return line;
    }
    std::string rest = std::string(ref->second) + line.substr(end);
    if (ref->first != m_cast.selected()) {
        m_prompt.cancel();
        selectCharacter(ref->first);
        m_prompt.start(promptJoints(session().model()));
    }
    return rest;
}

void App::castSection(const std::function<void(const char*)>& trace) {
    if (!m_cast.several()) {
        return;
    }
    const CastRequest r = charactersSection(m_cast, upIndex(up()), trace);
    if (r.changed || r.retime) {
        m_frames.touch();
    }
    if (r.retime) {
        m_cast.retime();
    }
    m_castRequest = r;  // Carried out once the panel is built.
}

// What the Characters section asked for this pass.
void App::applyCastRequest() {
    const CastRequest r = m_castRequest;
    m_castRequest = CastRequest{};
    if (r.select >= 0) {
        selectCharacter(static_cast<std::size_t>(r.select));
    }
    if (r.layout >= 0) {
        m_cast.arrange(static_cast<skel::SceneLayout>(r.layout), upIndex(up()));
        reframe(FitTo::kOnLoad);
    }
    if (r.remove >= 0) {
        removeCharacter(static_cast<std::size_t>(r.remove));
    }
    m_cast.sync();
}

// The scene: one figure per drawn character in its colour (or its
// pictures: composeScene), the selected joint highlighted, the ground under
// them all.
void App::drawScene(const PixelRect& view, bool screenshot) {
    m_pictureFit.reset();
    render::ScenePicture picture;
    render::Frame frame;
    render::LineList lines;
    if (drawsPicture()) {
        composeScene(picture, view);
        frame = picture.frame;
        lines = picture.lines;
    } else {
        frame = render::sceneFrame(m_cast.scene(), m_controls.view(), view.width, view.height,
                                   baseFit());
        if (m_options.ground) {
            render::appendSceneGround(m_cast.scene(), frame, up(), lines);
        }
    }
    const skel::Scene& scene = m_cast.scene();
    // The figures of the moment shown are the last ones, one per drawn
    // character in the scene's order (a strobe's newest).
    std::size_t drawn = 0;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        drawn += scene.drawn(i) ? 1 : 0;
    }
    const std::size_t first = frame.figures.size() - std::min(drawn, frame.figures.size());
    for (std::size_t i = 0, k = first; i < scene.size() && k < frame.figures.size(); ++i) {
        if (scene.drawn(i)) {
            frame.figures[k++].highlightJoint = i == m_cast.selected() ? session().selected() : -1;
        }
    }
    render::Frame now = frame;
    now.figures.erase(now.figures.begin(),
                      now.figures.begin() + static_cast<std::ptrdiff_t>(first));
    const float unit = 1.0f / frame.fit.scale;
    if (m_options.worldAxes) {
        render::appendAxes(lines, 0.25f * unit);
    }
    const skel::Character& selected = scene[m_cast.selected()];
    if (m_options.localAxes) {
        render::appendJointAxes(lines, selected.joints.data(), selected.joints.size(),
                                0.05f * unit);
    }
    frame.lines = lines.data();
    frame.lineCount = lines.size();
    std::vector<render::Label> labels;
    if (m_options.names) {
        render::appendCharacterNames(scene, now, up(), labels);
    }
    if (m_options.labels) {
        render::appendSceneLabels(scene, now, labels);
    }
    drawFrame(frame, labels, screenshot);
}

}  // namespace skel::app
