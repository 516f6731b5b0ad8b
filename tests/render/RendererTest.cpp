// The renderer through a real (OSMesa) GL context: draw-call counts, mesh
// detail, colours where joints project, shader errors and bad sizes.
#include "render/Renderer.h"

#include <glm/gtc/matrix_transform.hpp>

#include "SharedRenderer.h"
#include "TestUtil.h"
#include "headless/OffscreenRender.h"
#include "render/Mesh.h"
#include "render/Shader.h"
#include "skeleton/DefaultSkeleton.h"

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
    return m;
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
        draw(load(text));
        EXPECT_EQ(renderer->lastStats().drawCalls, 2) << n << " joints";
    }
}

TEST_F(RendererTest, DetailFollowsOnScreenSize) {
    const SkeletalModel m = load(std::string(skel::defaultSkeletonText()));
    draw(m, ViewState{}, 800, 600);
    const int normal = renderer->lastStats().cylinderLevel;
    draw(m, ViewState{}, 80, 60);
    const int small = renderer->lastStats().cylinderLevel;
    draw(m, render::viewFromEuler(glm::vec3(0), 6.0f), 800, 600);
    const int zoomed = renderer->lastStats().cylinderLevel;
    EXPECT_LT(small, normal);
    EXPECT_GT(zoomed, normal);
    // Joints are ray-cast on one quad each: four vertices, at any size. Bones
    // are the open tube, as their caps lie inside the joints' spheres...
    const std::size_t tube =
        skel::render::cylinderSideIndexCount(skel::render::kSliceLevels[zoomed]);
    EXPECT_EQ(renderer->lastStats().vertices, 4 * m.jointCount() + m.boneCount() * tube);
    // ...but closed when the joints are hidden.
    Style noJoints;
    noJoints.showJoints = false;
    draw(m, render::viewFromEuler(glm::vec3(0), 6.0f), 800, 600, noJoints);
    const std::size_t closed =
        skel::render::makeCylinder(skel::render::kSliceLevels[zoomed]).indices.size();
    EXPECT_EQ(renderer->lastStats().vertices, m.boneCount() * closed);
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
