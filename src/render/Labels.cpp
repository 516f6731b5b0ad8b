#include "render/Labels.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "skeleton/model/SkeletalModel.h"

namespace skel::render {

namespace {

struct Box {
    glm::vec2 lo, hi;
    bool overlaps(const Box& o) const {
        return lo.x < o.hi.x && o.lo.x < hi.x && lo.y < o.hi.y && o.lo.y < hi.y;
    }
};

}  // namespace

std::vector<PlacedLabel> placeLabels(const std::vector<LabelBox>& labels, float gap) {
    std::vector<PlacedLabel> out(labels.size());
    std::vector<Box> placed;
    placed.reserve(labels.size());
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const glm::vec2 a = labels[i].anchor, s = labels[i].size;
        const glm::vec2 spots[] = {
            {a.x + gap, a.y - gap - s.y},
            {a.x + gap, a.y + gap},
            {a.x - gap - s.x, a.y - gap - s.y},
            {a.x - gap - s.x, a.y + gap},
        };
        for (const glm::vec2& corner : spots) {
            const Box box{corner, corner + s};
            bool free = true;
            for (const Box& p : placed) {
                free = free && !box.overlaps(p);
            }
            if (free) {
                placed.push_back(box);
                out[i] = PlacedLabel{true, corner};
                break;
            }
        }
    }
    return out;
}

LabelFont::LabelFont() : m_atlas(std::make_unique<ImFontAtlas>()) {
    m_font = m_atlas->AddFontDefault();
    unsigned char* pixels = nullptr;
    m_atlas->GetTexDataAsAlpha8(&pixels, &m_width, &m_height);
    m_pixels = pixels;
}

LabelFont::~LabelFont() = default;

float LabelFont::lineHeight() const {
    return m_font->FontSize;
}

glm::vec2 LabelFont::textSize(const std::string& text, float scale) const {
    const char* begin = text.c_str();
    const ImVec2 size =
        m_font->CalcTextSizeA(m_font->FontSize * scale, FLT_MAX, 0.0f, begin, begin + text.size());
    return glm::vec2(std::floor(size.x + 0.99999f), size.y);
}

void LabelFont::appendGlyphs(const std::string& text, glm::vec2 corner, const glm::vec4& colour,
                             float scale, std::vector<GlyphQuad>& out) const {
    float x = std::floor(corner.x);
    const float y = std::floor(corner.y);
    const char* s = text.c_str();
    const char* end = s + text.size();
    while (s < end) {
        unsigned int c = static_cast<unsigned char>(*s);
        s += c < 0x80 ? 1 : ImTextCharFromUtf8(&c, s, end);
        if (c < 32) {
            continue;  // A label is one line: no newlines, tabs or returns.
        }
        const ImFontGlyph* g = m_font->FindGlyph(static_cast<ImWchar>(c));
        if (!g) {
            continue;
        }
        if (g->Visible) {
            out.push_back(GlyphQuad{{x + g->X0 * scale, y + g->Y0 * scale},
                                    {x + g->X1 * scale, y + g->Y1 * scale},
                                    {g->U0, g->V0},
                                    {g->U1, g->V1},
                                    colour});
        }
        x += g->AdvanceX * scale;
    }
}

const LabelFont& labelFont() {
    static const LabelFont font;
    return font;
}

std::vector<GlyphQuad> labelGlyphs(const std::vector<Label>& labels, float scale) {
    const LabelFont& font = labelFont();
    std::vector<LabelBox> boxes;
    boxes.reserve(labels.size());
    for (const Label& label : labels) {
        boxes.push_back({label.anchor, font.textSize(label.text, scale)});
    }
    const std::vector<PlacedLabel> placed = placeLabels(boxes, 4.0f * scale);
    std::vector<GlyphQuad> out;
    for (std::size_t k = 0; k < placed.size(); ++k) {
        if (placed[k].shown) {
            font.appendGlyphs(labels[k].text, placed[k].corner, labels[k].colour, scale, out);
        }
    }
    return out;
}

std::string jointLabelText(const SkeletalModel& model, int joint) {
    if (model.format() != SkeletalModel::Format::kBvh) {
        return std::to_string(joint);
    }
    std::string name = model.jointName(joint);
    if (name.size() > kMaxLabelName) {
        name.resize(kMaxLabelName - 3);
        name += "...";
    }
    return name;
}

glm::vec3 projectToPixels(const ViewState& view, const Fit& fit, const glm::vec3& pivot,
                          glm::vec2 size, const glm::vec3& world) {
    const bool ortho = view.orthographic;
    const glm::mat4 modelView = Camera::view(ortho) * modelMatrix(view, pivot) * fit.matrix;
    const float focal = 0.5f * size.y / std::tan(glm::radians(Camera::fovYDegrees(ortho)) * 0.5f);
    const glm::vec2 centre = size * 0.5f;
    const glm::vec3 v(modelView * glm::vec4(world, 1.0f));
    const float depth = -v.z;
    if (depth <= 0.0f) {
        return glm::vec3(0.0f, 0.0f, depth);
    }
    return glm::vec3(centre.x + focal * v.x / depth, centre.y - focal * v.y / depth, depth);
}

}  // namespace skel::render
