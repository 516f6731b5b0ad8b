// OffscreenRenderer: a model and a view to an Image, without a display.
// `skeleton-cli render` and the golden-image tests both draw through
// OffscreenRenderer::render, so the tests check exactly what the command
// writes. render() either fills the whole image or returns false with a
// message and leaves `out` as it was; the model is only read.
#pragma once

#include <memory>
#include <string>

#include "image/Image.h"
#include "render/Camera.h"
#include "render/Renderer.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel::headless {

// Largest width or height accepted, in pixels, whatever the GL allows.
inline constexpr int kMaxImageSize = 16384;
// Images of more pixels than a kTileSide-square are drawn in tiles of that
// side, each through the whole image's viewport moved so the tile is in the
// render target: the GL's limit on one multisampled target (llvmpipe's is
// 16384x8192 at 4 samples, well below its 16384 a side) and its memory (16
// bytes a pixel for colour and depth) then no longer bound the image.
inline constexpr int kTileSide = 4096;

// Owns the OSMesa context, the renderer and the render target, so that many
// frames can be rendered without setting up GL each time.
class OffscreenRenderer {
  public:
    OffscreenRenderer();
    ~OffscreenRenderer();

    // Creates the context and the renderer. False with a message on failure.
    bool init(std::string* error);

    // The largest width or height render() accepts: kMaxImageSize, or less
    // when the context's viewport is smaller. 0 before init().
    int maxImageSize() const;

    // Renders `model` as seen through `view` into a width x height image,
    // each side 1..maxImageSize(), framed by `fit` (null: render::fitFor the
    // model with +y up).
    bool render(const SkeletalModel& model, const render::ViewState& view, int width, int height,
                const render::Style& style, Image& out, std::string* error, int highlightJoint = -1,
                const render::Fit* fit = nullptr);

    // Draws any frame (several figures, guide lines) into a frame.width x
    // frame.height image, each side 1..maxImageSize(); render() above is
    // this for one model's frameFor.
    bool draw(const render::Frame& frame, const render::Style& style, Image& out,
              std::string* error);

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

// The frame for a model: its matrix lists, its fit (`fit`, or when null
// render::fitFor with +y up), and its root as the pivot.
render::Frame frameFor(const SkeletalModel& model, const render::ViewState& view, int width,
                       int height, const render::Fit* fit = nullptr);

}  // namespace skel::headless
