// Label glyphs without GL: where labels go (none over another), Dear
// ImGui's default font and its metrics, one quad per visible character laid
// out as ImGui lays text out, the placement rule applied to whole labels,
// their text, and where a point lands.
#include "render/Labels.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "ModelLoad.h"
#include "TestUtil.h"
#include "skeleton/formats/DefaultSkeleton.h"

using namespace skel::render;

namespace {

// Whether any texel of the glyph's rectangle in the font texture is covered.
bool covers(const LabelFont& font, const GlyphQuad& q) {
    const int x0 = static_cast<int>(q.uvLo.x * static_cast<float>(font.width()));
    const int x1 = static_cast<int>(q.uvHi.x * static_cast<float>(font.width()));
    const int y0 = static_cast<int>(q.uvLo.y * static_cast<float>(font.height()));
    const int y1 = static_cast<int>(q.uvHi.y * static_cast<float>(font.height()));
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            if (font.pixels()[static_cast<std::size_t>(y) * font.width() + x] > 0) {
                return true;
            }
        }
    }
    return false;
}

}  // namespace

// Labels: the shown ones never overlap, for any anchors; a lone label is
// right above its joint; a pile of labels on one point shows four.
TEST(LabelLayout, ShownLabelsNeverOverlap) {
    using skel::render::LabelBox;
    std::mt19937 rng(41);
    std::uniform_real_distribution<float> at(0.0f, 300.0f), len(10.0f, 60.0f);
    for (int round = 0; round < 50; ++round) {
        std::vector<LabelBox> boxes(40);
        for (LabelBox& b : boxes) {
            b.anchor = {at(rng), at(rng)};
            b.size = {len(rng), 13.0f};
        }
        const auto placed = skel::render::placeLabels(boxes);
        ASSERT_EQ(placed.size(), boxes.size());
        int shown = 0;
        for (std::size_t i = 0; i < placed.size(); ++i) {
            shown += placed[i].shown;
            for (std::size_t k = 0; k < i; ++k) {
                if (!placed[i].shown || !placed[k].shown) {
                    continue;
                }
                const glm::vec2 a = placed[i].corner, b = placed[k].corner;
                const bool apart = a.x + boxes[i].size.x <= b.x || b.x + boxes[k].size.x <= a.x ||
                                   a.y + boxes[i].size.y <= b.y || b.y + boxes[k].size.y <= a.y;
                EXPECT_TRUE(apart) << "labels " << k << " and " << i << " overlap";
            }
        }
        EXPECT_GT(shown, 10);
    }
    const auto one = skel::render::placeLabels({{{100, 100}, {30, 13}}});
    ASSERT_TRUE(one[0].shown);
    EXPECT_EQ(one[0].corner, glm::vec2(104, 83));
    const std::vector<LabelBox> pile(9, LabelBox{{50, 50}, {20, 10}});
    int shown = 0;
    for (const auto& p : skel::render::placeLabels(pile)) {
        shown += p.shown;
    }
    EXPECT_EQ(shown, 4);
}

// ProggyClean: 13 pixels a line, 7 a character, every character the width
// of the others (ImGui's advance is a float a hair over 7); the texture is
// there.
TEST(LabelFont, IsDearImGuisDefaultFont) {
    const LabelFont& font = labelFont();
    EXPECT_EQ(font.lineHeight(), 13.0f);
    ASSERT_GT(font.width(), 0);
    ASSERT_GT(font.height(), 0);
    ASSERT_NE(font.pixels(), nullptr);
    EXPECT_EQ(font.textSize(""), glm::vec2(0.0f, 13.0f));
    EXPECT_EQ(font.textSize("Hips"), glm::vec2(28.0f, 13.0f));
    EXPECT_EQ(font.textSize("Hips", 2.0f), glm::vec2(56.0f, 26.0f));
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> length(1, 40), character(32, 126);
    for (int round = 0; round < 100; ++round) {
        std::string text(static_cast<std::size_t>(length(rng)), ' ');
        for (char& c : text) {
            c = static_cast<char>(character(rng));
        }
        // Whole pixels, ImGui's sum of advances a hair over 7 rounded up.
        const float width = font.textSize(text).x;
        EXPECT_EQ(width, std::floor(width)) << text;
        EXPECT_GE(width, 7.0f * static_cast<float>(text.size())) << text;
        EXPECT_LE(width, 7.0f * static_cast<float>(text.size()) + 1.0f) << text;
    }
}

// One quad per character but spaces, each a character further on, the first
// at the corner floored to whole pixels; each shows covered texels.
TEST(LabelFont, AQuadPerVisibleCharacter) {
    const LabelFont& font = labelFont();
    std::vector<GlyphQuad> quads;
    const glm::vec4 colour(0.1f, 0.2f, 0.3f, 1.0f);
    font.appendGlyphs("Left Arm", {10.7f, 20.2f}, colour, 1.0f, quads);
    ASSERT_EQ(quads.size(), 7u);
    std::vector<GlyphQuad> one;
    font.appendGlyphs("L", {10.0f, 20.0f}, colour, 1.0f, one);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(quads[0].lo, one[0].lo);
    EXPECT_EQ(quads[0].hi, one[0].hi);
    for (const GlyphQuad& q : quads) {
        EXPECT_EQ(q.colour, colour);
        EXPECT_LT(q.lo.x, q.hi.x);
        EXPECT_LT(q.lo.y, q.hi.y);
        EXPECT_GE(q.lo.y, 20.0f);
        EXPECT_LE(q.hi.y, 33.0f);
        EXPECT_GE(q.uvLo.x, 0.0f);
        EXPECT_LE(q.uvHi.y, 1.0f);
        EXPECT_TRUE(covers(font, q));
    }
    quads.clear();
    font.appendGlyphs("aaa", {0.0f, 0.0f}, colour, 1.0f, quads);
    ASSERT_EQ(quads.size(), 3u);
    EXPECT_EQ(quads[1].lo.x - quads[0].lo.x, 7.0f);
    EXPECT_EQ(quads[2].lo.x - quads[1].lo.x, 7.0f);
    quads.clear();
    font.appendGlyphs("aaa", {0.0f, 0.0f}, colour, 2.0f, quads);
    EXPECT_EQ(quads[1].lo.x - quads[0].lo.x, 14.0f);
    // A character the font lacks is its '?'; a space has no quad.
    quads.clear();
    font.appendGlyphs("\xe8\xaa\x9e ?", {0.0f, 0.0f}, colour, 1.0f, quads);
    ASSERT_EQ(quads.size(), 2u);
    EXPECT_EQ(quads[0].uvLo, quads[1].uvLo);
    EXPECT_EQ(quads[1].lo.x - quads[0].lo.x, 14.0f);
}

// Whole labels: every shown one's characters, none of a hidden one's; a
// lone label right above its anchor, as placeLabels puts it.
TEST(LabelGlyphs, TheShownLabelsCharacters) {
    EXPECT_TRUE(labelGlyphs({}).empty());
    const std::vector<GlyphQuad> lone = labelGlyphs({Label{{100, 100}, "Head", {}}});
    ASSERT_EQ(lone.size(), 4u);
    std::vector<GlyphQuad> direct;
    labelFont().appendGlyphs("Head", {104, 83}, Label{}.colour, 1.0f, direct);
    for (std::size_t i = 0; i < lone.size(); ++i) {
        EXPECT_EQ(lone[i].lo, direct[i].lo);
        EXPECT_EQ(lone[i].uvLo, direct[i].uvLo);
    }
    // Nine on one point: four shown, of five characters each.
    const std::vector<Label> pile(9, Label{{200, 200}, "Spine", {}});
    EXPECT_EQ(labelGlyphs(pile).size(), 20u);
    // At twice the scale: the same count, twice as large and as far off.
    const std::vector<GlyphQuad> big = labelGlyphs({Label{{100, 100}, "Head", {}}}, 2.0f);
    ASSERT_EQ(big.size(), 4u);
    EXPECT_EQ(big[0].hi - big[0].lo, 2.0f * (lone[0].hi - lone[0].lo));
    EXPECT_EQ(big[0].lo.y, 100.0f - 8.0f - 26.0f + (lone[0].lo.y - 83.0f) * 2.0f);
}

// A .skel joint's label is its number; a BVH joint's its name, a long one
// shortened to kMaxLabelName with "...".
TEST(LabelText, NumbersAndNames) {
    SkeletalModel human;
    skeltest::loadText(human, std::string(skel::defaultSkeletonText()));
    EXPECT_EQ(jointLabelText(human, 0), "0");
    EXPECT_EQ(jointLabelText(human, 12), "12");
    const std::string longName(40, 'x');
    SkeletalModel bvh;
    skel::Diagnostic d;
    ASSERT_TRUE(
        bvh.loadSkeletonFromText("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 "
                                 "Xposition Yposition Zposition\n JOINT " +
                                     longName +
                                     "\n {\n  OFFSET 0 1 0\n  CHANNELS 0\n  End Site\n  "
                                     "{\n   OFFSET 0 1 0\n  }\n }\n}\nMOTION\nFrames: "
                                     "1\nFrame Time: 0.1\n0 0 0\n",
                                 "long.bvh", &d))
        << d.str();
    EXPECT_EQ(jointLabelText(bvh, 0), "Hips");
    EXPECT_EQ(jointLabelText(bvh, 1), std::string(29, 'x') + "...");
    EXPECT_EQ(jointLabelText(bvh, 1).size(), kMaxLabelName);
}

// A point lands where the Renderer's projection puts it, for any turn, zoom
// and pan; turning leaves the pivot in place; a point behind the eye has no
// place.
TEST(LabelPlace, ProjectsAsTheRendererDraws) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> angle(-180.0f, 180.0f), unit(-0.3f, 0.3f);
    const glm::vec2 size(640.0f, 480.0f);
    const glm::vec3 pivot(0.1f, -0.2f, 0.3f);
    for (int round = 0; round < 50; ++round) {
        ViewState view = viewFromEuler({angle(rng), angle(rng), angle(rng)}, 1.0f);
        // The view turns about the pivot: it stays where it is.
        const glm::vec3 still = projectToPixels(ViewState{}, Fit{}, pivot, size, pivot);
        const glm::vec3 turned = projectToPixels(view, Fit{}, pivot, size, pivot);
        EXPECT_NEAR(turned.x, still.x, 1e-2f);
        EXPECT_NEAR(turned.y, still.y, 1e-2f);
        EXPECT_GT(turned.z, 0.0f);
        view.pan = {unit(rng), unit(rng)};
        view.zoom = 1.5f;
        const glm::vec3 p = pivot + glm::vec3(unit(rng), unit(rng), unit(rng));
        const glm::vec4 clip = Camera::projection(size.x / size.y, false) * Camera::view(false) *
                               modelMatrix(view, pivot) * glm::vec4(p, 1.0f);
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        const glm::vec3 got = projectToPixels(view, Fit{}, pivot, size, p);
        EXPECT_NEAR(got.x, (ndc.x * 0.5f + 0.5f) * size.x, 1e-2f);
        EXPECT_NEAR(got.y, (0.5f - ndc.y * 0.5f) * size.y, 1e-2f);
    }
    const glm::vec3 behind =
        projectToPixels(ViewState{}, Fit{}, glm::vec3(0.0f), size, glm::vec3(0.0f, 0.0f, 1000.0f));
    EXPECT_LE(behind.z, 0.0f);
    EXPECT_EQ(glm::vec2(behind), glm::vec2(0.0f));
}
