#include "headless/OffscreenRender.h"

#include "headless/OsmesaContext.h"
#include "render/RenderTarget.h"

namespace skel::headless {

// Member order is destruction order reversed: GL objects go before the context.
struct OffscreenRenderer::Impl {
    OsmesaContext context;
    std::unique_ptr<render::Renderer> renderer;
    std::unique_ptr<render::RenderTarget> target;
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
    return m_impl->renderer->init(error);
}

render::Frame frameFor(const SkeletalModel& model, const render::ViewState& view, int width,
                       int height, render::UpAxis up) {
    render::Frame f;
    f.joints = model.jointMatList.data();
    f.jointCount = model.jointMatList.size();
    f.bones = model.boneMatList.data();
    f.boneCount = model.boneMatList.size();
    f.view = view;
    f.fit = render::fitFor(model, up);
    f.pivot = model.empty() ? glm::vec3(0.0f)
                            : glm::vec3(f.fit.matrix * model.jointMatList[model.rootIndex()][3]);
    f.width = width;
    f.height = height;
    return f;
}

bool OffscreenRenderer::render(const SkeletalModel& model, const render::ViewState& view, int width,
                               int height, const render::Style& style, Image& out,
                               std::string* error, int highlightJoint, render::UpAxis up) {
    if (width < 1 || height < 1 || width > kMaxImageSize || height > kMaxImageSize) {
        if (error) {
            *error = "image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is invalid: each side must be 1.." + std::to_string(kMaxImageSize);
        }
        return false;
    }
    if (!m_impl->renderer) {
        if (error) {
            *error = "the offscreen renderer is not initialised";
        }
        return false;
    }
    if (model.jointMatList.size() != model.jointCount() ||
        model.boneMatList.size() != model.boneCount()) {
        if (error) {
            *error = "the model's matrices are not computed: call computeTransforms() after a load";
        }
        return false;
    }
    if (!m_impl->target->resize(width, height, error)) {
        return false;
    }
    m_impl->target->bind();
    render::Frame frame = frameFor(model, view, width, height, up);
    frame.highlightJoint = highlightJoint;
    m_impl->renderer->draw(frame, style);
    out.width = width;
    out.height = height;
    out.rgba = m_impl->target->readPixels();
    return true;
}

const render::Renderer::Stats& OffscreenRenderer::lastStats() const {
    return m_impl->renderer->lastStats();
}

}  // namespace skel::headless
