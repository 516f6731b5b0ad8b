#include "headless/OffscreenRender.h"

#include <algorithm>
#include <cstring>

#include "headless/OsmesaContext.h"
#include "render/RenderTarget.h"

namespace skel::headless {

// Member order is destruction order reversed: GL objects go before the context.
struct OffscreenRenderer::Impl {
    OsmesaContext context;
    std::unique_ptr<render::Renderer> renderer;
    std::unique_ptr<render::RenderTarget> target;
    int maxImageSize = 0;
    ~Impl() {
        target.reset();
        renderer.reset();
    }
};

OffscreenRenderer::OffscreenRenderer() : m_impl(std::make_unique<Impl>()) {}
OffscreenRenderer::~OffscreenRenderer() = default;

bool OffscreenRenderer::init(std::string* error) {
    if (!m_impl->context.create(error)) {
        return false;
    }
    m_impl->renderer = std::make_unique<render::Renderer>();
    m_impl->target = std::make_unique<render::RenderTarget>();
    // Every tile is drawn through the whole image's viewport, offset by as
    // much as the image is larger than a tile.
    GLint dims[2] = {0, 0};
    GLfloat bounds[2] = {0.0f, 0.0f};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    glGetFloatv(GL_VIEWPORT_BOUNDS_RANGE, bounds);
    if (glGetError() != GL_NO_ERROR || bounds[0] >= 0.0f) {
        bounds[0] = -2.0f * static_cast<float>(std::max(dims[0], dims[1]));  // GL 3.3: no bound.
    }
    const int offsetLimit = static_cast<int>(std::min(-bounds[0], 1e9f)) + kTileSide;
    m_impl->maxImageSize = std::min({kMaxImageSize, dims[0], dims[1], offsetLimit});
    return m_impl->renderer->init(error);
}

int OffscreenRenderer::maxImageSize() const {
    return m_impl->maxImageSize;
}

render::Frame frameFor(const SkeletalModel& model, const render::ViewState& view, int width,
                       int height, const render::Fit* fit) {
    render::Frame f;
    render::Figure figure;
    figure.joints = model.jointMatList.data();
    figure.jointCount = model.jointMatList.size();
    figure.bones = model.boneMatList.data();
    figure.boneCount = model.boneMatList.size();
    f.figures.push_back(figure);
    f.view = view;
    f.fit = fit ? *fit : render::fitFor(model, render::UpAxis::kY);
    f.pivot = model.empty() ? glm::vec3(0.0f)
                            : glm::vec3(f.fit.matrix * model.jointMatList[model.rootIndex()][3]);
    f.width = width;
    f.height = height;
    return f;
}

bool OffscreenRenderer::render(const SkeletalModel& model, const render::ViewState& view, int width,
                               int height, const render::Style& style, Image& out,
                               std::string* error, int highlightJoint, const render::Fit* fit) {
    if (model.jointMatList.size() != model.jointCount() ||
        model.boneMatList.size() != model.boneCount()) {
        if (error) {
            *error = "the model's matrices are not computed: call computeTransforms() after a load";
        }
        return false;
    }
    render::Frame frame = frameFor(model, view, width, height, fit);
    frame.figures.front().highlightJoint = highlightJoint;
    return draw(frame, style, out, error);
}

bool OffscreenRenderer::draw(const render::Frame& frame, const render::Style& style, Image& out,
                             std::string* error) {
    const int width = frame.width;
    const int height = frame.height;
    const int maxSide = m_impl->maxImageSize;
    if (width < 1 || height < 1 || width > maxSide || height > maxSide) {
        if (error) {
            *error = "image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is invalid: each side must be 1.." + std::to_string(maxSide);
        }
        return false;
    }
    if (!m_impl->renderer) {
        if (error) {
            *error = "the offscreen renderer is not initialised";
        }
        return false;
    }
    render::RenderTarget& target = *m_impl->target;
    const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (pixels <= static_cast<std::size_t>(kTileSide) * kTileSide) {
        if (!target.resize(width, height, error)) {
            return false;
        }
        target.bind();
        m_impl->renderer->draw(frame, style);
        out.width = width;
        out.height = height;
        out.rgba = target.readPixels();
        return true;
    }
    // Tiles, top to bottom and left to right, each into one kTileSide square.
    const int side = kTileSide;
    if (!target.resize(side, side, error)) {
        return false;
    }
    out.width = width;
    out.height = height;
    out.rgba.assign(pixels * 4, 0);
    for (int top = 0; top < height; top += side) {
        for (int left = 0; left < width; left += side) {
            const int w = std::min(side, width - left);
            const int h = std::min(side, height - top);
            target.bind();
            // GL counts rows from the bottom: the tile's lowest row is the
            // image's row height - top - h, which goes to the target's row 0.
            glViewport(-left, -(height - top - h), width, height);
            m_impl->renderer->draw(frame, style);
            const std::vector<std::uint8_t> tile = target.readPixels();
            // readPixels' rows run top to bottom: the tile is the last h.
            for (int y = 0; y < h; ++y) {
                const std::uint8_t* from =
                    tile.data() + (static_cast<std::size_t>(side - h + y) * side) * 4;
                std::uint8_t* to = out.rgba.data() + ((static_cast<std::size_t>(top + y) * width) +
                                                      static_cast<std::size_t>(left)) *
                                                         4;
                std::memcpy(to, from, static_cast<std::size_t>(w) * 4);
            }
        }
    }
    return true;
}

}  // namespace skel::headless
