// Frame: what the Renderer draws in one call - figures (matrix lists and a
// colour each), a view, guide lines and label glyphs - and how the skeletons
// look (Style). Plain data with no GL in it: the pictures (Picture.h,
// ScenePicture.h) are composed as Frames and tested without a context.
#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "render/Camera.h"
#include "render/Labels.h"
#include "render/Lines.h"

namespace skel::render {

// How the skeletons look. The defaults are the assignment's.
struct Style {
    glm::vec3 background{0.95f, 0.95f, 0.95f};
    glm::vec3 highlight{1.0f, 0.55f, 0.1f};
    float jointRadius = 0.02f;
    bool showJoints = true;
    bool showBones = true;
};

// The assignment's skeleton colour: a figure's unless it is given another.
inline const glm::vec3 kSkeletonColour{0.6f, 1.0f, 0.6f};

// One figure: its two matrix lists (not copied, not kept), its colour and
// the joint drawn in Style::highlight (-1 for none).
struct Figure {
    const glm::mat4* joints = nullptr;
    std::size_t jointCount = 0;
    const glm::mat4* bones = nullptr;
    std::size_t boneCount = 0;
    glm::vec3 colour = kSkeletonColour;
    int highlightJoint = -1;
};

// One frame's input: the figures, the view and the size of the framebuffer
// it is drawn into. The figures are drawn with the depth test, all in the
// same world: one for a model, several for a scene or a strobe (its newest
// in front: frontFrom).
struct Frame {
    std::vector<Figure> figures;
    // The figures from this index on are drawn over the others and the
    // lines, as if nothing else were in front of them: a strobe's newest
    // moment, an onion skin's current frame. Past the end: all alike.
    std::size_t frontFrom = ~std::size_t{0};
    ViewState view;
    // The figure's fit (Camera.h): the matrix lists are in model units, and
    // joints and bones are drawn as thick on screen as the assignment's
    // figure's whatever the fit's scale. The identity for .skel models.
    Fit fit;
    glm::vec3 pivot{0.0f};  // The root joint after the fit: what the view turns about.
    int width = 0;
    int height = 0;
    // Guide lines (grid, axes) in world space, drawn with depth test; may be empty.
    const LineVertex* lines = nullptr;
    std::size_t lineCount = 0;
    // Label glyphs in pixels of width x height (labelGlyphs), drawn last,
    // over everything; may be empty.
    const GlyphQuad* glyphs = nullptr;
    std::size_t glyphCount = 0;
};

}  // namespace skel::render
