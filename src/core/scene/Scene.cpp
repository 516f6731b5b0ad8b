#include "skeleton/scene/Scene.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace skel {

const std::array<glm::vec3, kPaletteSize>& characterPalette() {
    // Okabe & Ito (2008), "Color Universal Design": #0072B2, #CC79A7,
    // #56B4E9, #009E73, #F0E442.
    static const std::array<glm::vec3, kPaletteSize> palette = {
        glm::vec3(0.0f, 0.447f, 0.698f), glm::vec3(0.8f, 0.475f, 0.655f),
        glm::vec3(0.337f, 0.706f, 0.914f), glm::vec3(0.0f, 0.62f, 0.451f),
        glm::vec3(0.941f, 0.894f, 0.259f)};
    return palette;
}

glm::vec3 characterColour(std::size_t index) {
    return index == 0 ? kFirstCharacterColour : characterPalette()[(index - 1) % kPaletteSize];
}

namespace {

void addSubtree(const Joint& joint, const std::vector<glm::vec3>& rest, Bounds& box) {
    box.add(rest[static_cast<std::size_t>(joint.index)]);
    for (const Joint* child : joint.children) {
        addSubtree(*child, rest, box);
    }
}

}  // namespace

double skeletonSpan(const SkeletalModel& model) {
    const Joint* top = model.rootJoint();
    if (!top) {
        return 0.0;
    }
    for (const Joint* j = top; j;) {
        if (j->children.size() >= 2) {
            top = j;
            break;
        }
        j = j->children.empty() ? nullptr : j->children[0];
    }
    Bounds box;
    addSubtree(*top, restPositions(model), box);
    const glm::vec3 size = box.size();
    return std::max({size.x, size.y, size.z});
}

std::string displayName(std::string_view path, const std::vector<std::string>& taken) {
    std::string_view name = path == "-" ? std::string_view("stdin") : path;
    if (const auto slash = name.rfind('/'); slash != std::string_view::npos) {
        name.remove_prefix(slash + 1);
    }
    if (const auto dot = name.rfind('.'); dot != std::string_view::npos && dot > 0) {
        name = name.substr(0, dot);
    }
    const std::string stem = name.empty() ? std::string("figure") : std::string(name);
    const auto isTaken = [&taken](const std::string& n) {
        return std::find(taken.begin(), taken.end(), n) != taken.end();
    };
    std::string unique = stem;
    for (int k = 2; isTaken(unique); ++k) {
        unique = stem + "-" + std::to_string(k);
    }
    return unique;
}

namespace {

// `b` scaled about the origin by s (> 0) and moved by `placement`.
Bounds placed(const Bounds& b, float s, const glm::vec3& placement) {
    if (b.empty()) {
        return b;
    }
    Bounds out;
    out.add(b.min * s + placement);
    out.add(b.max * s + placement);
    return out;
}

}  // namespace

Character& Scene::add(SkeletalModel model, std::string_view path) {
    std::vector<std::string> taken;
    for (const Character& c : m_characters) {
        taken.push_back(c.name);
    }
    Character c;
    c.name = displayName(path, taken);
    c.colour = characterColour(m_characters.size());
    c.model = std::move(model);
    m_characters.push_back(std::move(c));
    remeasure(m_characters.size() - 1);
    rescale();
    update(m_characters.size() - 1);
    return m_characters.back();
}

void Scene::remove(std::size_t i) {
    m_characters.erase(m_characters.begin() + static_cast<std::ptrdiff_t>(i));
    rescale();
    for (std::size_t k = 0; k < m_characters.size(); ++k) {
        update(k);
    }
}

void Scene::replace(std::size_t i, SkeletalModel model) {
    m_characters[i].model = std::move(model);
    remeasure(i);
    rescale();
    for (std::size_t k = 0; k < m_characters.size(); ++k) {
        update(k);
    }
}

float sceneScale(const SkeletalModel& first, const SkeletalModel& model) {
    const double reference = skeletonSpan(first);
    const double span = &model == &first ? reference : skeletonSpan(model);
    const double s = reference / span;
    return reference > 0.0 && span > 0.0 && std::isfinite(s) ? static_cast<float>(s) : 1.0f;
}

void Scene::rescale() {
    for (std::size_t i = 0; i < m_characters.size(); ++i) {
        m_characters[i].scale =
            i == 0 ? 1.0f : sceneScale(m_characters.front().model, m_characters[i].model);
    }
}

bool Scene::drawn(std::size_t i) const {
    const bool anySolo = std::any_of(m_characters.begin(), m_characters.end(),
                                     [](const Character& c) { return c.solo; });
    const Character& c = m_characters[i];
    return c.visible && (!anySolo || c.solo);
}

double Scene::duration() const {
    double end = 0.0;
    for (const Character& c : m_characters) {
        end = std::max(end, c.timeOffset + c.model.clip().duration());
    }
    return end;
}

double Scene::localTime(const Character& c, double t) {
    const double d = c.model.clip().duration();
    if (!(d > 0.0)) {
        return 0.0;
    }
    const double u = t - c.timeOffset;
    if (c.outside == Outside::kLoop) {
        const double wrapped = u - d * std::floor(u / d);
        return wrapped < d ? wrapped : 0.0;  // Rounding can give exactly d.
    }
    return std::clamp(u, 0.0, d);
}

void Scene::setTime(double t) {
    if (!std::isfinite(t)) {
        return;
    }
    for (std::size_t i = 0; i < m_characters.size(); ++i) {
        Character& c = m_characters[i];
        if (!c.model.clip().empty()) {
            c.model.setTime(localTime(c, t));
        }
        update(i);
    }
}

void sceneMatrices(const SkeletalModel& model, float scale, const glm::vec3& placement,
                   std::vector<glm::mat4>& joints, std::vector<glm::mat4>& bones) {
    const float s = scale;
    joints = model.jointMatList;
    bones = model.boneMatList;
    if (s == 1.0f && placement == glm::vec3(0.0f)) {
        return;  // Exactly the model's matrices.
    }
    for (glm::mat4& m : joints) {
        m[3] = glm::vec4(glm::vec3(m[3]) * s + placement, 1.0f);
    }
    for (glm::mat4& m : bones) {
        // Columns 0 and 1 carry the bone's radius, column 2 its length.
        m[2] *= s;
        m[3] = glm::vec4(glm::vec3(m[3]) * s + placement, 1.0f);
    }
}

void Scene::update(std::size_t i) {
    Character& c = m_characters[i];
    sceneMatrices(c.model, c.scale, c.placement, c.joints, c.bones);
}

void Scene::remeasure(std::size_t i) {
    const SkeletalModel& model = m_characters[i].model;
    m_characters[i].clipBox = model.clip().empty() ? currentBounds(model) : clipBounds(model);
}

Bounds Scene::clipBox(std::size_t i) const {
    const Character& c = m_characters[i];
    return placed(c.clipBox, c.scale, c.placement);
}

Bounds Scene::firstFrameBox(std::size_t i) const {
    const Character& c = m_characters[i];
    return placed(clipBounds(c.model, 0), c.scale, c.placement);
}

Bounds Scene::currentBox(std::size_t i) const {
    Bounds b;
    for (const glm::mat4& m : m_characters[i].joints) {
        b.add(glm::vec3(m[3]));
    }
    return b;
}

void Scene::arrange(SceneLayout layout, int up) {
    std::vector<Bounds> boxes;
    for (const Character& c : m_characters) {
        boxes.push_back(placed(c.clipBox, c.scale, glm::vec3(0.0f)));
    }
    const std::vector<glm::vec3> placements = layoutPlacements(boxes, layout, up);
    for (std::size_t i = 0; i < m_characters.size(); ++i) {
        m_characters[i].placement = placements[i];
        update(i);
    }
}

}  // namespace skel
