// The renderer through a real (OSMesa) GL context: draw-call counts, mesh
// detail, colours where joints project, shader errors and bad sizes.
#include "render/Renderer.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <tuple>

#include "DrawCounter.h"
#include "SharedRenderer.h"
#include "TestUtil.h"
#include "headless/OffscreenRender.h"
#include "render/Labels.h"
#include "render/Mesh.h"
#include "render/Shader.h"
#include "skeleton/formats/DefaultSkeleton.h"

using namespace skel;
using render::Style;
using render::ViewState;

namespace {

class RendererTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { renderer = &skeltest::sharedRenderer(); }

    static Image draw(const SkeletalModel& m, const ViewState& v = {}, int w = 200, int h = 150,
                      const Style& style = {}, int highlight = -1) {
        Image image;
        std::string error;
        EXPECT_TRUE(renderer->render(m, v, w, h, style, image, &error, highlight)) << error;
        return image;
    }

    static headless::OffscreenRenderer* renderer;
};
headless::OffscreenRenderer* RendererTest::renderer = nullptr;

SkeletalModel load(const std::string& text) {
    SkeletalModel m;
    skel::Diagnostic d;
    EXPECT_TRUE(m.loadSkeletonFromText(text, "t.skel", &d)) << d.str();
    m.computeTransforms();
    return m;
}

// The detail level (index into kSliceLevels) of a closed cylinder mesh drawn
// with `indices` indices; -1 for none.
int cylinderLevel(GLsizei indices) {
    for (std::size_t k = 0; k < render::kSliceLevels.size(); ++k) {
        if (render::makeCylinder(render::kSliceLevels[k]).indices.size() ==
            static_cast<std::size_t>(indices)) {
            return static_cast<int>(k);
        }
    }
    return -1;
}

glm::ivec3 rgb(const Image& image, int x, int y) {
    const std::uint8_t* p = image.pixel(x, y);
    return {p[0], p[1], p[2]};
}

bool isBackground(const Image& image, int x, int y) {
    return rgb(image, x, y) == glm::ivec3(242, 242, 242);  // 0.95 * 255
}

// Bounding box of the non-background pixels.
glm::ivec4 inkBox(const Image& image) {
    glm::ivec4 box(image.width, image.height, -1, -1);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (!isBackground(image, x, y)) {
                box = glm::ivec4(std::min(box.x, x), std::min(box.y, y), std::max(box.z, x),
                                 std::max(box.w, y));
            }
        }
    }
    return box;
}

}  // namespace

TEST_F(RendererTest, EmptyModelIsTheBackground) {
    const Image image = draw(SkeletalModel{});
    EXPECT_EQ(inkBox(image).z, -1);
}

TEST_F(RendererTest, JointAtTheCentreIsSkeletonColoured) {
    // One joint at the origin: it projects to the image centre.
    const Image image = draw(load("0 0 0 -1\n"), {}, 201, 151);
    const glm::ivec3 c = rgb(image, 100, 75);
    EXPECT_GT(c.g, c.r + 40) << "green, as (0.6, 1.0, 0.6)";
    EXPECT_GT(c.g, c.b + 40);
    EXPECT_TRUE(isBackground(image, 10, 10));
}

TEST_F(RendererTest, SpheresStayRoundWhateverTheAspect) {
    const SkeletalModel m = load("0 0 0 -1\n");
    for (const auto& [w, h] : {std::pair{400, 200}, {200, 400}, {300, 300}}) {
        const glm::ivec4 box = inkBox(draw(m, ViewState{}, w, h));
        const int width = box.z - box.x + 1, height = box.w - box.y + 1;
        EXPECT_NEAR(width, height, 1) << w << "x" << h;
    }
}

TEST_F(RendererTest, HighlightedJointHasTheHighlightColour) {
    const SkeletalModel m = load("0 0 0 -1\n0.3 0 0 0\n");
    const Image image = draw(m, {}, 201, 151, Style{}, 0);
    const glm::ivec3 c = rgb(image, 100, 75);
    EXPECT_GT(c.r, c.b + 60) << "orange, as (1.0, 0.55, 0.1)";
}

TEST_F(RendererTest, ZeroLengthBoneDrawsNothing) {
    Style bonesOnly;
    bonesOnly.showJoints = false;
    EXPECT_EQ(inkBox(draw(load("0 0 0 -1\n0 0 0 0\n"), {}, 200, 150, bonesOnly)).z, -1);
    // A real bone does draw.
    EXPECT_NE(inkBox(draw(load("0 0 0 -1\n0.3 0 0 0\n"), {}, 200, 150, bonesOnly)).z, -1);
}

TEST_F(RendererTest, TwoDrawCallsWhateverTheJointCount) {
    for (const int n : {13, 10'000}) {
        std::string text = "0 0 0 -1\n";
        for (int i = 1; i < n; ++i) {
            text += std::to_string(static_cast<float>(i % 100) * 0.01f - 0.5f) + " " +
                    std::to_string(static_cast<float>(i / 100) * 0.01f - 0.5f) + " 0 0\n";
        }
        const SkeletalModel m = load(text);
        const skeltest::DrawCounter counter;
        draw(m);
        EXPECT_EQ(counter.draws().calls, 2) << n << " joints";
    }
}

TEST_F(RendererTest, LargeModelsAreDrawnInRunsAndTheHighlightFollows) {
    // The root at x = 0.3 with a pile of joints on it; the last joint, in
    // the second run of kInstancesPerDraw, at the origin (the image's
    // centre); and the joint with the same place in the first run above it.
    const std::size_t n = render::kInstancesPerDraw + 4465;
    const std::size_t last = n - 1;
    const std::size_t twin = last - render::kInstancesPerDraw;
    std::string text = "0.3 0 0 -1\n";
    for (std::size_t i = 1; i < n; ++i) {
        text += i == last ? "-0.3 0 0 0\n" : i == twin ? "-0.3 0.2 0 0\n" : "0 0 0 0\n";
    }
    const SkeletalModel m = load(text);
    ASSERT_EQ(m.jointCount(), n);
    skeltest::DrawCounter counter;
    const Image plain = draw(m);
    EXPECT_EQ(counter.draws().calls, 4) << "two runs of joints, two of bones";
    EXPECT_EQ(counter.draws().vertices, 4 * m.jointCount() + 4 * m.boneCount());
    const Image lastLit = draw(m, {}, 200, 150, Style{}, static_cast<int>(last));
    const Image twinLit = draw(m, {}, 200, 150, Style{}, static_cast<int>(twin));
    const glm::ivec3 orange = rgb(lastLit, 100, 75);
    EXPECT_GT(orange.r, orange.b + 60) << "the last joint, highlighted";
    // Each highlight changes its own joint's pixels and no other's.
    int lastChanged = 0;
    int twinChanged = 0;
    int both = 0;
    for (int y = 0; y < plain.height; ++y) {
        for (int x = 0; x < plain.width; ++x) {
            const bool a = rgb(lastLit, x, y) != rgb(plain, x, y);
            const bool b = rgb(twinLit, x, y) != rgb(plain, x, y);
            lastChanged += a;
            twinChanged += b;
            both += a && b;
        }
    }
    EXPECT_GT(lastChanged, 0);
    EXPECT_GT(twinChanged, 0);
    EXPECT_EQ(both, 0);
}

TEST_F(RendererTest, DetailFollowsOnScreenSize) {
    const SkeletalModel m = load(std::string(skel::defaultSkeletonText()));
    skeltest::DrawCounter counter;
    // Joints are ray-cast on one quad each: four vertices, at any size. So
    // are bones, as open tubes, when their ends lie inside the joints'
    // spheres...
    for (const auto& [view, w, h] : {std::tuple{ViewState{}, 800, 600},
                                     {ViewState{}, 80, 60},
                                     {render::viewFromEuler(glm::vec3(0), 6.0f), 800, 600}}) {
        counter.reset();
        draw(m, view, w, h);
        EXPECT_EQ(counter.draws().vertices, 4 * m.jointCount() + 4 * m.boneCount());
        EXPECT_TRUE(counter.draws().meshIndexCounts.empty());
    }
    // ...but they are the closed cylinder mesh when the joints are hidden,
    // one level for every bone, with more detail the larger they are on screen.
    Style noJoints;
    noJoints.showJoints = false;
    const auto level = [&](const ViewState& view, int w, int h) {
        counter.reset();
        draw(m, view, w, h, noJoints);
        const skeltest::Draws& d = counter.draws();
        EXPECT_EQ(d.calls, 1);
        EXPECT_EQ(d.meshIndexCounts.size(), 1u);
        const GLsizei indices = d.meshIndexCounts.empty() ? 0 : d.meshIndexCounts[0];
        EXPECT_EQ(d.vertices, m.boneCount() * static_cast<std::size_t>(indices));
        return cylinderLevel(indices);
    };
    const int normal = level(ViewState{}, 800, 600);
    const int small = level(ViewState{}, 80, 60);
    const int zoomed = level(render::viewFromEuler(glm::vec3(0), 6.0f), 800, 600);
    EXPECT_GE(small, 0);
    EXPECT_LT(small, normal);
    EXPECT_GT(zoomed, normal);
}

TEST_F(RendererTest, ShaderErrorsComeWithTheLog) {
    render::ShaderProgram p;
    std::string error;
    EXPECT_FALSE(p.build("#version 330 core\nvoid main() { gl_Position = nonsense; }\n",
                         "#version 330 core\nout vec4 c; void main() { c = vec4(1); }\n", &error));
    EXPECT_NE(error.find("vertex shader failed to compile"), std::string::npos) << error;
    EXPECT_NE(error.find("nonsense"), std::string::npos) << error;
    EXPECT_FALSE(p.build("#version 330 core\nvoid main() { gl_Position = vec4(0); }\n",
                         "#version 330 core\nout vec4 c; void main() { c = oops; }\n", &error));
    EXPECT_NE(error.find("fragment shader failed to compile"), std::string::npos) << error;
}

TEST_F(RendererTest, BadSizesAreErrors) {
    const SkeletalModel m = load("0 0 0 -1\n");
    for (const auto& [w, h] : {std::pair{0, 10}, {10, -1}, {20000, 10}}) {
        Image image;
        std::string error;
        EXPECT_FALSE(renderer->render(m, {}, w, h, Style{}, image, &error));
        EXPECT_NE(error.find("image size"), std::string::npos) << error;
    }
}

// A model straight from a load has no matrices yet: drawing it is an error
// that says what to do, not an empty picture or a read past the lists.
TEST_F(RendererTest, AModelWithoutItsMatricesIsAnError) {
    SkeletalModel m;
    ASSERT_TRUE(m.loadSkeletonFromText("0 0 0 -1\n0 0.5 0 0\n", "t.skel"));
    m.jointMatList.clear();
    Image image;
    std::string error;
    EXPECT_FALSE(renderer->render(m, {}, 64, 48, Style{}, image, &error));
    EXPECT_NE(error.find("computeTransforms()"), std::string::npos) << error;
    m.computeTransforms();
    EXPECT_TRUE(renderer->render(m, {}, 64, 48, Style{}, image, &error)) << error;
}

namespace {

glm::vec2 toPixel(const ViewState& v, const glm::vec3& world, int w, int h) {
    const glm::vec4 c = render::Camera::projection(float(w) / float(h)) * render::Camera::view() *
                        render::modelMatrix(v, glm::vec3(0)) * glm::vec4(world, 1.0f);
    return {(c.x / c.w * 0.5f + 0.5f) * float(w), (0.5f - c.y / c.w * 0.5f) * float(h)};
}

bool differs(const Image& a, const Image& b, int x, int y) {
    const glm::ivec3 d = glm::abs(rgb(a, x, y) - rgb(b, x, y));
    return std::max({d.x, d.y, d.z}) > 40;
}

}  // namespace

// Where joints are drawn, bones are ray-cast tubes; with joints hidden, they
// are the closed cylinder mesh. Away from the two ends (where the mesh shows
// its caps and the tube ends inside a sphere) both must be the same picture,
// outline and shading, whichever way the bone points.
TEST_F(RendererTest, RayCastTubesLookLikeTheCylinderMesh) {
    constexpr int w = 400, h = 300;
    const ViewState view = render::viewFromEuler(glm::vec3(0), 3.0f);
    const float endMargin =
        3.0f * kBoneRadius * render::pixelsPerUnitAtPivot(view, glm::vec3(0), h) + 3.0f;
    Style tubes;
    tubes.jointRadius = kBoneRadius;  // The least that hides the ends.
    Style mesh;
    mesh.showJoints = false;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int n = 0; n < 24; ++n) {
        glm::vec3 dir(u(rng), u(rng), u(rng));
        if (glm::length(dir) < 0.2f) {
            continue;
        }
        const glm::vec3 end = 0.25f * glm::normalize(dir);
        const SkeletalModel m = load("0 0 0 -1\n" + std::to_string(end.x) + " " +
                                     std::to_string(end.y) + " " + std::to_string(end.z) + " 0\n");
        const Image a = draw(m, view, w, h, tubes);
        const Image b = draw(m, view, w, h, mesh);
        const glm::vec2 p0 = toPixel(view, glm::vec3(0), w, h);
        const glm::vec2 p1 = toPixel(view, end, w, h);
        // The mesh's outline may stray kMaxOutlineErrorPx inside the true
        // one, and MSAA turns that into a colour step in edge pixels; so the
        // colours are compared inside the bone, and the outline by which
        // pixels have any ink.
        int inside = 0, shadedDifferently = 0, inkedDifferently = 0;
        for (int y = 1; y + 1 < h; ++y) {
            for (int x = 1; x + 1 < w; ++x) {
                const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
                if (glm::distance(p, p0) < endMargin || glm::distance(p, p1) < endMargin) {
                    continue;
                }
                inkedDifferently += isBackground(a, x, y) != isBackground(b, x, y);
                bool interior = true;
                for (const auto& [dx, dy] : {std::pair{0, 0}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                    interior = interior && !isBackground(a, x + dx, y + dy) &&
                               !isBackground(b, x + dx, y + dy);
                }
                if (interior) {
                    ++inside;
                    shadedDifferently += differs(a, b, x, y);
                }
            }
        }
        const std::string what = "bone to (" + std::to_string(end.x) + ", " +
                                 std::to_string(end.y) + ", " + std::to_string(end.z) + ")";
        ASSERT_GT(inside, 50) << what;
        EXPECT_EQ(shadedDifferently, 0) << what << ": " << inside << " pixels inside";
        EXPECT_LE(inkedDifferently, inside / 20) << what << ": " << inside << " pixels inside";
    }
}

// The tube's depth is its surface's, not its quad's: a sphere whose front is
// between the two (the quad lies near the axis, the surface a radius in front
// of it) is hidden by the bone, and one whose front is nearer than the
// surface hides the bone.
TEST_F(RendererTest, RayCastTubesHaveTheirSurfacesDepth) {
    constexpr int w = 801, h = 601;
    const ViewState view = render::viewFromEuler(glm::vec3(0), 3.0f);
    for (const float z : {-0.015f, 0.005f}) {
        // A bone along x through (0.15, 0, 0), and joint 3 at (0.15, 0, z),
        // reached from below so that its own bone ends inside it.
        const SkeletalModel m =
            load("0 0 0 -1\n0.3 0 0 0\n0.15 -0.3 " + std::to_string(z) + " 0\n0 0.3 0 2\n");
        const Image image = draw(m, view, w, h, Style{}, 3);
        const glm::vec2 p = toPixel(view, glm::vec3(0.15f, 0.0f, 0.0f), w, h);
        const glm::ivec3 c = rgb(image, int(p.x), int(p.y));
        if (z < 0.0f) {
            EXPECT_GT(c.g, c.r + 40) << "the bone (green) in front of the sphere at z = " << z;
        } else {
            EXPECT_GT(c.r, c.b + 60) << "the sphere (orange) in front of the bone at z = " << z;
        }
    }
}

// Label glyphs are drawn last, over the figure, in their colour where the
// font covers a texel fully; nothing outside their quads changes.
TEST_F(RendererTest, LabelsAreDrawnOverEverythingAndOnlyInTheirQuads) {
    const SkeletalModel m = load("0 0 0 -1\n");
    const int w = 201, h = 151;
    render::Frame frame = headless::frameFor(m, {}, w, h);
    const Image bare = [&] {
        Image image;
        std::string error;
        EXPECT_TRUE(renderer->draw(frame, Style{}, image, &error)) << error;
        return image;
    }();
    // Over the joint at the centre, and in the empty corner.
    const glm::vec4 red(1.0f, 0.0f, 0.0f, 1.0f);
    std::vector<render::GlyphQuad> glyphs;
    render::labelFont().appendGlyphs("MM", {94.0f, 69.0f}, red, 1.0f, glyphs);
    render::labelFont().appendGlyphs("Wj", {5.0f, 5.0f}, red, 1.0f, glyphs);
    ASSERT_EQ(glyphs.size(), 4u);
    frame.glyphs = glyphs.data();
    frame.glyphCount = glyphs.size();
    Image labelled;
    std::string error;
    ASSERT_TRUE(renderer->draw(frame, Style{}, labelled, &error)) << error;
    const auto inQuad = [&](int x, int y) {
        const glm::vec2 centre(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        for (const render::GlyphQuad& q : glyphs) {
            if (centre.x > q.lo.x && centre.x < q.hi.x && centre.y > q.lo.y && centre.y < q.hi.y) {
                return true;
            }
        }
        return false;
    };
    int red0 = 0, red1 = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            if (!inQuad(x, y)) {
                ASSERT_EQ(rgb(labelled, x, y), rgb(bare, x, y)) << x << "," << y;
            } else if (rgb(labelled, x, y) == glm::ivec3(255, 0, 0)) {
                ++(y < 40 ? red1 : red0);
            }
        }
    }
    EXPECT_GT(red0, 10) << "over the joint";
    EXPECT_GT(red1, 10) << "in the corner";
}

// The figures from Frame::frontFrom on are drawn over the others (a
// strobe's newest moment): one sphere behind another shows through it.
TEST_F(RendererTest, FrontFiguresAreDrawnOverTheOthers) {
    const SkeletalModel m = load("0 0 0 -1\n");
    const int w = 201, h = 151;
    render::Frame frame = headless::frameFor(m, {}, w, h);
    const std::vector<glm::mat4> near{glm::mat4(1.0f)};
    const std::vector<glm::mat4> far{glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -0.01f))};
    render::Figure front = frame.figures[0], back = frame.figures[0];
    front.joints = near.data();
    front.colour = glm::vec3(1.0f, 0.0f, 0.0f);
    back.joints = far.data();
    back.colour = glm::vec3(0.0f, 0.0f, 1.0f);
    frame.figures = {front, back};
    const auto centre = [&] {
        Image image;
        std::string error;
        EXPECT_TRUE(renderer->draw(frame, Style{}, image, &error)) << error;
        return rgb(image, w / 2, h / 2);
    };
    const glm::ivec3 depthTested = centre();
    EXPECT_GT(depthTested.r, depthTested.b + 60) << "the nearer sphere, red";
    frame.frontFrom = 1;
    const glm::ivec3 inFront = centre();
    EXPECT_GT(inFront.b, inFront.r + 60) << "the farther sphere, blue, drawn over it";
}
