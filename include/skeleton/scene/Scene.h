// Scene: several characters, each a SkeletalModel with its own clip, on one
// timeline and in one world, for comparing motions side by side or overlaid.
//
// A character keeps its model exactly as the single-figure API leaves it
// (its jointMatList and boneMatList in the file's own units); the scene
// adds, per character, its scene matrices: the model's world matrices with
// every position scaled by the character's scale and moved by its placement,
// while each joint's rotation and each bone's thickness stay as they are (so
// every figure is drawn as thick as one alone). With a scale of 1 and no
// placement they equal the model's matrices exactly.
//
// Scale: a figure's span is skeletonSpan; the first
// character's scale is 1 and every other one's is span(first) / span(it), so
// figures in inches, centimetres and metres stand at a comparable size in
// the first one's units, and two clips of one rig get exactly the same scale.
//
// Time: scene time t runs from 0 to duration(); each character shows its
// clip at localTime(t) (t - its time offset, held at the clip's ends or
// looped), sampled with SkeletalModel::setTime, the viewer's interpolation.
#pragma once

#include <array>
#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "skeleton/model/Bounds.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel {

// The first character's colour: the assignment's skeleton green.
inline const glm::vec3 kFirstCharacterColour{0.6f, 1.0f, 0.6f};
// The colour a selected joint is drawn in (render::Style::highlight's).
inline const glm::vec3 kSelectionColour{1.0f, 0.55f, 0.1f};
// The colours of the second character on, in turn (then again from the
// first): the Okabe-Ito palette, which colour-blind readers tell apart,
// without its orange and vermillion (too near kSelectionColour) and its
// black: blue, reddish purple, sky blue, bluish green, yellow.
inline constexpr std::size_t kPaletteSize = 5;
const std::array<glm::vec3, kPaletteSize>& characterPalette();
// The colour of the character at `index` in the scene: kFirstCharacterColour
// for 0, then characterPalette() in turn.
glm::vec3 characterColour(std::size_t index);

// The figure's span: the largest side of the box around its rest pose
// (skel::restPositions: every rotation zero, every offset as in the file)
// from its top joint down. The top joint is the first joint from the root
// with two or more children (the root when none has), so that a reference
// root above the hips (a chain of single children, whose offsets position
// channels replace) does not count. A figure standing, in a T-pose or lying
// along an axis at rest measures about its height; only the skeleton is
// read, never a pose or a frame. 0 for a model of one joint.
double skeletonSpan(const SkeletalModel& model);

// The name `path` is shown under: its file name without the folder and the
// last extension ("walk" for "clips/walk.bvh", "stdin" for "-"), made unique
// among `taken` by "-2", "-3", ... ("walk-2"; "walk-3" when a "walk-2" is
// taken too).
std::string displayName(std::string_view path, const std::vector<std::string>& taken);

// What a character shows outside its clip's span of scene time.
enum class Outside { kHold, kLoop };

struct Character {
    SkeletalModel model;
    std::string name;
    glm::vec3 colour{kFirstCharacterColour};
    bool visible = true;
    bool solo = false;
    // Added to every position after scaling, in scene units; on the ground
    // plane (its up component is left to the caller, 0 from arrange()).
    glm::vec3 placement{0.0f};
    double timeOffset = 0.0;  // Seconds of scene time at which its clip starts.
    Outside outside = Outside::kHold;
    // Set by the scene (the scale rule above); read only.
    float scale = 1.0f;
    // The clip's box over every frame in the model's units
    // (skel::clipBounds; without a clip, the pose's: currentBounds),
    // measured when the character is added; Scene::remeasure after editing
    // the clip or the pose.
    Bounds clipBox;
    // The scene matrices (see the top), jointCount() and boneCount() of them.
    std::vector<glm::mat4> joints;
    std::vector<glm::mat4> bones;
};

// How arrange() places the characters on the ground.
enum class SceneLayout {
    kOverlay,  // every placement zero: each where its motion puts it
    kRow,      // along +x in order, each clip's box a margin right of the one before
    kGrid      // ceil(sqrt(n)) columns along +x, rows one behind the other
};

// The gap arrange() leaves between two boxes: this times the largest
// horizontal side of any character's (scaled) clip box, or 1 scene unit when
// every box is a point.
inline constexpr float kLayoutMargin = 0.1f;

// The placements of boxes `boxes` (each a character's clip box, scaled, with
// no placement) so laid out; `up` is the up axis (1: y, 2: z), the other two
// are the ground. The first placement is always zero; none has an up part.
// kRow keeps each box's centre in depth at the first's; kGrid puts column c
// at the first box's left + c times the widest box plus the margin, and row
// r as far behind as the deepest box plus the margin (behind: -z for y up,
// +y for z up, away from the default camera). Placed boxes never overlap,
// nor come within the margin of each other, in kRow and kGrid.
std::vector<glm::vec3> layoutPlacements(const std::vector<Bounds>& boxes, SceneLayout layout,
                                        int up);

// The scene matrices (see the top) of `model` as its matrices are now,
// with every position scaled by `scale` and moved by `placement` into
// `joints` and `bones` (jointCount() and boneCount() of them; exactly the
// model's matrices for a scale of 1 and no placement). Scene::update is this
// for a character; the window calls it for models it owns elsewhere.
void sceneMatrices(const SkeletalModel& model, float scale, const glm::vec3& placement,
                   std::vector<glm::mat4>& joints, std::vector<glm::mat4>& bones);

// The scale rule above: the scale of `model` in a scene whose first
// character is `first` (1 when either span is 0 or the ratio is not finite).
float sceneScale(const SkeletalModel& first, const SkeletalModel& model);

class Scene {
  public:
    // Adds a loaded model (its matrices computed) as the last character,
    // named by displayName(path), coloured by characterColour, its box
    // measured and every character's scale set; its scene matrices are
    // its matrices now. Returns it.
    Character& add(SkeletalModel model, std::string_view path);
    // Removes character i (< size()); the others' scales follow the new
    // first one. Their names and colours stay.
    void remove(std::size_t i);
    // Gives character i (< size()) another model (a file opened in its
    // place): its box measured again, every scale set again and its scene
    // matrices made from the model's now. Its name, colour, flags,
    // placement and time offset stay.
    void replace(std::size_t i, SkeletalModel model);

    std::size_t size() const { return m_characters.size(); }
    bool empty() const { return m_characters.empty(); }
    Character& operator[](std::size_t i) { return m_characters[i]; }
    const Character& operator[](std::size_t i) const { return m_characters[i]; }

    // Whether character i is drawn: visible, and soloed when any is.
    bool drawn(std::size_t i) const;

    // Scene seconds from 0 to the end of the clip that ends last (time
    // offset + its duration), or 0.
    double duration() const;

    // The clip time character `c` shows at scene time `t`: t - its offset,
    // clamped to its clip (kHold) or wrapped into [0, its duration) (kLoop);
    // 0 without motion.
    static double localTime(const Character& c, double t);

    // Samples every character at scene time `t` (SkeletalModel::setTime at
    // localTime) and updates its scene matrices. A non-finite t changes
    // nothing.
    void setTime(double t);

    // Recomputes character i's scene matrices from its model's matrices now
    // (after a frame, a pose, a placement or a scale changed).
    void update(std::size_t i);
    // Measures character i's clip box again (after its clip was edited).
    void remeasure(std::size_t i);

    // Character i's boxes in scene units (scaled and placed): its whole
    // clip's, its first frame's (skel::clipBounds(model, 0)) and its pose
    // now (its scene matrices).
    Bounds clipBox(std::size_t i) const;
    Bounds firstFrameBox(std::size_t i) const;
    Bounds currentBox(std::size_t i) const;

    // Sets every placement by layoutPlacements of the clip boxes (up: 1 for
    // y, 2 for z), and updates the scene matrices.
    void arrange(SceneLayout layout, int up);

  private:
    void rescale();

    std::vector<Character> m_characters;
};

}  // namespace skel
