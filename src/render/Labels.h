// Labels: text beside points of the picture (joint names), as glyph quads in
// pixels, with no GL in them. Both front ends draw them through the
// Renderer's label pass (Frame::glyphs), so a labelled screenshot of the
// window and `skeleton-cli render --labels` of the same frame are the same
// pixels.
//
// The font is Dear ImGui's default (ProggyClean, 13 pixels a line), built on
// the CPU by its ImFontAtlas: the same glyphs, metrics and rounding as the
// window's panel text. Labels are placed so that none covers another
// (placeLabels); a crowded one is hidden.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <string>
#include <vector>

#include "render/Camera.h"

class SkeletalModel;
struct ImFontAtlas;
namespace skel {
class Scene;
}
struct ImFont;

namespace skel::render {

struct Figure;
struct Frame;

struct LabelBox {
    glm::vec2 anchor{0.0f};  // The point on screen (pixels, y down).
    glm::vec2 size{0.0f};    // The text's extent.
};

// The top-left corner of each label, or none (hidden) when crowded. Labels
// are placed in order: each takes the first of four spots beside its anchor
// (right above, right below, left above, left below, `gap` pixels off) that
// overlaps no label placed before; with none free it is hidden. So the
// shown labels never overlap, and a label with room beside it is shown.
struct PlacedLabel {
    bool shown = false;
    glm::vec2 corner{0.0f};
};
std::vector<PlacedLabel> placeLabels(const std::vector<LabelBox>& labels, float gap = 4.0f);

// One label: its text (UTF-8) beside `anchor` (framebuffer pixels, y down),
// in `colour` (RGBA, 0..1).
struct Label {
    glm::vec2 anchor{0.0f};
    std::string text;
    glm::vec4 colour{0.157f, 0.157f, 0.157f, 1.0f};  // The window's (40, 40, 40).
};

// One glyph: a rectangle in pixels (y down) and its rectangle in the font's
// texture (0..1), drawn in `colour` times the texture's coverage.
struct GlyphQuad {
    glm::vec2 lo{0.0f}, hi{0.0f};
    glm::vec2 uvLo{0.0f}, uvHi{0.0f};
    glm::vec4 colour{1.0f};
};

// Dear ImGui's default font and its coverage texture (one byte a texel).
class LabelFont {
  public:
    LabelFont();
    ~LabelFont();
    LabelFont(const LabelFont&) = delete;
    LabelFont& operator=(const LabelFont&) = delete;

    int width() const { return m_width; }
    int height() const { return m_height; }
    const std::uint8_t* pixels() const { return m_pixels; }
    float lineHeight() const;

    // The text's extent at `scale` times the font's size, as ImGui::CalcTextSize
    // rounds it (the width up to a whole pixel).
    glm::vec2 textSize(const std::string& text, float scale = 1.0f) const;

    // Appends one quad per visible glyph of `text` (spaces have none;
    // characters the font lacks are its '?'), the first at `corner` floored
    // to whole pixels, as ImFont::RenderText lays them out.
    void appendGlyphs(const std::string& text, glm::vec2 corner, const glm::vec4& colour,
                      float scale, std::vector<GlyphQuad>& out) const;

  private:
    std::unique_ptr<ImFontAtlas> m_atlas;
    ImFont* m_font = nullptr;
    const std::uint8_t* m_pixels = nullptr;
    int m_width = 0, m_height = 0;
};

// The one font, built on first use.
const LabelFont& labelFont();

// The labels placed (placeLabels, in order, with its gap and each label's
// textSize times `scale`) and the shown ones' glyphs.
std::vector<GlyphQuad> labelGlyphs(const std::vector<Label>& labels, float scale = 1.0f);

// The most joint labels drawn (a label per joint of a huge model helps nobody).
inline constexpr std::size_t kMaxJointLabels = 2000;
// The longest joint name shown whole; a longer one ends in "...".
inline constexpr std::size_t kMaxLabelName = 32;

// The text of joint `joint`'s label: its name for a BVH figure (shortened to
// kMaxLabelName), its number for a .skel one.
std::string jointLabelText(const SkeletalModel& model, int joint);

// Where a world point lands in a picture of `size` pixels seen through
// `view`, `fit` and `pivot` as the Renderer draws it (pixels, y down); z is
// its distance in front of the eye (0 or less: behind it, and x, y are 0).
glm::vec3 projectToPixels(const ViewState& view, const Fit& fit, const glm::vec3& pivot,
                          glm::vec2 size, const glm::vec3& world);

// The labels of `figure`'s joints (the first kMaxJointLabels of them, those
// in front of the eye), named from `model` (jointLabelText), where `frame`
// shows them, appended to `out` (JointLabels.cpp).
void appendJointLabels(const SkeletalModel& model, const Figure& figure, const Frame& frame,
                       std::vector<Label>& out);

// appendJointLabels for each drawn character of `scene`, in the scene's
// order, with the figures of its sceneFrame `frame`.
void appendSceneLabels(const Scene& scene, const Frame& frame, std::vector<Label>& out);
// Each drawn character's name (Character::name) over its head: anchored a
// little above the top of its box now (Scene::currentBox) where `frame` shows it, in its colour
// darkened to read on the light background. Put before the joints' labels, the names keep their
// place when labels crowd.
void appendCharacterNames(const Scene& scene, const Frame& frame, UpAxis up,
                          std::vector<Label>& out);

}  // namespace skel::render
