// Golden images: every data/ model at rest and in two poses, and frames of
// BVH clips (skeltest::bvhPath: tests/data/bvh/), rendered headless exactly as
// `skeleton-cli render` does, compared with tests/golden/*.png.
//
// To regenerate after an intended change: scripts/update-goldens.sh (then
// open every image in tests/golden/ and look at it before committing).
#include <cstdlib>

#include "ImageCompare.h"
#include "SharedRenderer.h"
#include "TestUtil.h"
#include "headless/OffscreenRender.h"
#include "render/Picture.h"
#include "render/SceneFrame.h"
#include "render/ScenePicture.h"
#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/Export.h"

using namespace skel;

namespace {

struct GoldenCase {
    const char* name;
    const char* skel;
    const char* pose;  // "" for the rest pose
    glm::vec3 rotate;  // view rotation, degrees
    float zoom;
};

const GoldenCase kCases[] = {
    {"human-rest", "human.skel", "", {0, 0, 0}, 1.0f},
    {"human-kick", "human.skel", "poses/human-kick.pose", {0, 0, 0}, 1.0f},
    {"human-wave", "human.skel", "poses/human-wave.pose", {0, -35, 0}, 1.0f},
    {"quadruped-rest", "quadruped.skel", "", {0, 0, 0}, 1.0f},
    {"quadruped-sit", "quadruped.skel", "poses/quadruped-sit.pose", {0, 0, 0}, 1.0f},
    {"quadruped-walk", "quadruped.skel", "poses/quadruped-walk.pose", {20, -35, 0}, 1.3f},
    {"hand-rest", "hand.skel", "", {0, 0, 0}, 1.5f},
    {"hand-fist", "hand.skel", "poses/hand-fist.pose", {0, 0, 0}, 1.5f},
    {"hand-point", "hand.skel", "poses/hand-point.pose", {0, -40, 0}, 1.5f},
    {"snake-rest", "snake.skel", "", {0, 0, 0}, 1.0f},
    {"snake-coil", "snake.skel", "poses/snake-coil.pose", {0, 0, 0}, 1.0f},
    {"snake-rear", "snake.skel", "poses/snake-rear.pose", {15, 30, 0}, 1.0f},
};

constexpr int kWidth = 800;
constexpr int kHeight = 600;

class Golden : public ::testing::TestWithParam<GoldenCase> {
  protected:
    static void SetUpTestSuite() { renderer = &skeltest::sharedRenderer(); }
    static headless::OffscreenRenderer* renderer;
};
headless::OffscreenRenderer* Golden::renderer = nullptr;

Image renderCase(headless::OffscreenRenderer& r, const GoldenCase& c, const SkeletalModel& m) {
    Image image;
    std::string error;
    EXPECT_TRUE(r.render(m, render::viewFromEuler(c.rotate, c.zoom), kWidth, kHeight,
                         render::Style{}, image, &error))
        << error;
    return image;
}

SkeletalModel loadCase(const GoldenCase& c) {
    SkeletalModel m;
    Diagnostic d;
    EXPECT_TRUE(m.loadSkeleton(skeltest::dataPath(c.skel).c_str(), &d)) << d.str();
    m.computeTransforms();
    if (*c.pose) {
        EXPECT_TRUE(m.loadPose(skeltest::dataPath(c.pose).c_str(), &d)) << d.str();
    }
    return m;
}

std::string goldenPath(const char* name) {
    return std::string(SKELETON_GOLDEN_DIR) + "/" + name + ".png";
}

bool updating() {
    const char* v = std::getenv("SKELETON_UPDATE_GOLDENS");
    return v && *v && std::string(v) != "0";
}

}  // namespace

// Writes `actual` as the golden when updating; otherwise compares it with
// the committed image and, when they differ, writes the actual image and the
// difference into the build tree and names them.
void expectMatchesGolden(const char* name, const Image& actual) {
    Diagnostic d;
    if (updating()) {
        ASSERT_TRUE(writePng(goldenPath(name), actual, d)) << d.str();
        std::cout << "updated " << goldenPath(name) << "\n";
        return;
    }
    Image expected;
    ASSERT_TRUE(readPng(goldenPath(name), expected, d))
        << d.str() << "\n(regenerate with scripts/update-goldens.sh)";
    const skeltest::Comparison cmp = skeltest::compareImages(expected, actual);
    if (!cmp.matches()) {
        const std::string actualPath = skeltest::tmpPath(std::string(name) + "-actual.png");
        const std::string diffPath = skeltest::tmpPath(std::string(name) + "-diff.png");
        writePng(actualPath, actual, d);
        if (cmp.sameSize) {
            writePng(diffPath, cmp.diff, d);
        }
        ADD_FAILURE() << name << ": " << cmp.differing << " of " << cmp.total
                      << " pixels differ (at most " << skeltest::kMaxDifferingFraction * 100
                      << "% may)\n  expected: " << goldenPath(name)
                      << "\n  actual:   " << actualPath << "\n  diff:     " << diffPath;
    }
}

TEST_P(Golden, MatchesTheCommittedImage) {
    const GoldenCase& c = GetParam();
    expectMatchesGolden(c.name, renderCase(*renderer, c, loadCase(c)));
}
INSTANTIATE_TEST_SUITE_P(DataModels, Golden, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<GoldenCase>& param) {
                             std::string n = param.param.name;
                             for (char& ch : n) {
                                 ch = ch == '-' ? '_' : ch;
                             }
                             return n;
                         });

// Motion: frames of real BVH files (framed to fit, as render frames any BVH
// figure), and a posed .skel model converted to BVH and read back.
struct MotionCase {
    const char* name;
    const char* file;  // A skeltest::bvhPath name, or in data/ for a .skel to convert.
    int frame;
    glm::vec3 rotate;
    const char* pose;  // For a converted .skel; "" otherwise.
};

const MotionCase kMotionCases[] = {
    {"cmu-walk-0", "cmu_01_01_zyx.bvh", 0, {0, 0, 0}, ""},
    {"cmu-walk-900", "cmu_01_01_zyx.bvh", 900, {10, -50, 0}, ""},
    {"cmu-walk-1800", "cmu_01_01_zyx.bvh", 1800, {10, 60, 0}, ""},
    {"generated-bow-64", skeltest::kGeneratedBow, 64, {0, 70, 0}, ""},
    {"walk01-50", "walk01_zxy.bvh", 50, {0, -60, 0}, ""},
    {"human-wave-converted", "human.skel", 0, {0, -35, 0}, "poses/human-wave.pose"},
};

SkeletalModel loadMotionCase(const MotionCase& c) {
    SkeletalModel m;
    Diagnostic d;
    if (*c.pose) {
        SkeletalModel skelModel;
        EXPECT_TRUE(skelModel.loadSkeleton(skeltest::dataPath(c.file).c_str(), &d)) << d.str();
        EXPECT_TRUE(skelModel.loadPose(skeltest::dataPath(c.pose).c_str(), &d)) << d.str();
        SkelData data;
        Clip clip;
        exportRecords(skelModel, ExportMotion::kAsLoaded, data, clip);
        EXPECT_TRUE(m.loadSkeletonFromText(formatBvh(data, clip), "converted.bvh", &d)) << d.str();
        return m;
    }
    const std::string path = skeltest::bvhPath(c.file);
    EXPECT_TRUE(m.loadSkeleton(path.c_str(), &d)) << d.str();
    EXPECT_TRUE(m.setFrame(c.frame, &d)) << d.str();
    return m;
}

class MotionGolden : public ::testing::TestWithParam<MotionCase> {};

// The picture skeleton-cli render draws of frame `frame` (a strobe: its
// own frames) with `options` (render::composePicture, as the command calls it).
Image renderPicture(SkeletalModel& m, const render::PictureOptions& options, glm::vec3 rotate,
                    int frame) {
    const render::MotionSamples motion = render::sampleMotion(m, options);
    m.setFrame(frame);
    const double now =
        options.strobe.empty() ? frame * m.clip().frameTime : options.strobe.back().time;
    render::Picture picture;
    render::composePicture(m, options, &motion, skel::clipBounds(m),
                           render::viewFromEuler(rotate, 1.0f), kWidth, kHeight, now, picture);
    Image actual;
    std::string error;
    EXPECT_TRUE(skeltest::sharedRenderer().draw(picture.frame, render::Style{}, actual, &error))
        << error;
    return actual;
}

TEST_P(MotionGolden, MatchesTheCommittedImage) {
    const MotionCase& c = GetParam();
    SkeletalModel m = loadMotionCase(c);
    render::PictureOptions options;
    options.ground = render::groundByDefault(m);  // What render draws by default: the ground.
    expectMatchesGolden(c.name, renderPicture(m, options, c.rotate, c.frame));
}

INSTANTIATE_TEST_SUITE_P(Motion, MotionGolden, ::testing::ValuesIn(kMotionCases),
                         [](const ::testing::TestParamInfo<MotionCase>& param) {
                             std::string n = param.param.name;
                             for (char& ch : n) {
                                 ch = ch == '-' ? '_' : ch;
                             }
                             return n;
                         });

// The pictures of a motion on the CMU walk: a strobe spread along x, the
// trails of a hand and a foot, the footprints, and the labels.
struct PictureCase {
    const char* name;
    int frame;
    glm::vec3 rotate;
    render::PictureOptions options;
};

PictureCase strobeCase() {
    PictureCase c{"cmu-strobe-spread", 0, {15, -25, 0}, {}};
    c.options.strobe = render::planStrobe(1400, 1640, 40, 1.0 / 120.0, render::kDefaultFade, 12.0f,
                                          render::kSkeletonColour, c.options.background);
    return c;
}

PictureCase trailCase() {
    PictureCase c{"cmu-trail", 900, {20, -60, 0}, {}};
    c.options.trails = {23, 12};  // LeftHand, RightToeBase's End Site (checked below).
    c.options.trailWindow = 2.0;
    return c;
}

PictureCase footprintCase() {
    PictureCase c{"cmu-footprints", 900, {35, -60, 0}, {}};
    c.options.footprints = true;
    return c;
}

// The joints' labels (render --labels), over the figure and the ground.
PictureCase labelCase() {
    PictureCase c{"cmu-labels", 900, {10, -50, 0}, {}};
    c.options.labels = true;
    return c;
}

TEST(PictureGolden, MatchTheCommittedImages) {
    for (const PictureCase& c : {strobeCase(), trailCase(), footprintCase(), labelCase()}) {
        SCOPED_TRACE(c.name);
        SkeletalModel m;
        Diagnostic d;
        ASSERT_TRUE(m.loadSkeleton(skeltest::bvhPath("cmu_01_01_zyx.bvh").c_str(), &d)) << d.str();
        ASSERT_EQ(m.jointName(23), "LeftHand");
        ASSERT_EQ(m.jointName(12), "RightToeBase_End");
        expectMatchesGolden(c.name, renderPicture(m, c.options, c.rotate, c.frame));
    }
}

// The tolerance must not hide real changes: turning one joint by 5 degrees,
// or moving the camera a little, fails the comparison...
TEST_F(Golden, ToleranceCatchesSmallRealChanges) {
    const GoldenCase& rest = kCases[0];
    SkeletalModel m = loadCase(rest);
    const Image base = renderCase(*renderer, rest, m);
    ASSERT_TRUE(skeltest::compareImages(base, base).matches());

    for (const int joint : {3, 4, 9, 11, 1}) {
        SkeletalModel turned = loadCase(rest);
        ASSERT_TRUE(turned.setJointTransform(joint, 0, 0, 5));
        const skeltest::Comparison c =
            skeltest::compareImages(base, renderCase(*renderer, rest, turned));
        EXPECT_FALSE(c.matches()) << "joint " << joint << " turned 5 degrees: only " << c.differing
                                  << " pixels differ";
    }
    const struct {
        const char* what;
        render::ViewState view;
    } moved[] = {
        {"camera tilted 1 degree", render::viewFromEuler({1, 0, 0}, 1.0f)},
        {"camera turned 2 degrees about the spine", render::viewFromEuler({0, 2, 0}, 1.0f)},
        {"camera zoomed 1%", render::viewFromEuler({0, 0, 0}, 1.01f)},
        {"camera panned 0.005",
         [] {
             render::ViewState v;
             v.pan = {0.005f, 0.0f};
             return v;
         }()},
    };
    for (const auto& mv : moved) {
        Image image;
        std::string error;
        ASSERT_TRUE(renderer->render(m, mv.view, kWidth, kHeight, render::Style{}, image, &error));
        const skeltest::Comparison c = skeltest::compareImages(base, image);
        EXPECT_FALSE(c.matches()) << mv.what << ": only " << c.differing << " pixels differ";
    }
}

// ...while what differs between rasterisers passes: a shade off everywhere,
// and a scatter of edge pixels.
TEST_F(Golden, ToleranceAbsorbsRasteriserNoise) {
    const GoldenCase& rest = kCases[0];
    const Image base = renderCase(*renderer, rest, loadCase(rest));
    Image shaded = base;
    for (std::size_t i = 0; i < shaded.rgba.size(); ++i) {
        if (i % 4 != 3) {
            shaded.rgba[i] = static_cast<std::uint8_t>(std::max(0, shaded.rgba[i] - 12));
        }
    }
    EXPECT_TRUE(skeltest::compareImages(base, shaded).matches());
    Image speckled = base;
    std::mt19937 rng(1);
    for (int k = 0; k < 150; ++k) {
        std::uint8_t* p = &speckled.rgba[(rng() % (kWidth * kHeight)) * 4];
        p[0] = static_cast<std::uint8_t>(255 - p[0]);
    }
    EXPECT_TRUE(skeltest::compareImages(base, speckled).matches());
}

TEST(GoldenFiles, DifferentSizeNeverMatches) {
    Image a{2, 2, std::vector<std::uint8_t>(16, 0)};
    Image b{2, 1, std::vector<std::uint8_t>(8, 0)};
    EXPECT_FALSE(skeltest::compareImages(a, b).matches());
}

// Scenes (issue 37): several real clips in one picture, drawn as `render A
// B --layout L --time T` draws them, and a scene of one character drawing
// exactly the pixels of the model alone.
namespace {

struct SceneCase {
    const char* name;
    std::vector<const char*> files;  // skeltest::bvhPath names
    SceneLayout layout;
    double time;
    glm::vec3 rotate;
};

const SceneCase kSceneCases[] = {
    {"scene-overlay",
     {"cmu_01_01_zyx.bvh", "walk01_zxy.bvh"},
     SceneLayout::kOverlay,
     0.5,
     {0, -30, 0}},
    {"scene-row", {"cmu_01_01_zyx.bvh", "walk01_zxy.bvh"}, SceneLayout::kRow, 1.0, {10, -20, 0}},
};

// The scene as render draws it: with `ground`, on the ground of its clips.
Image renderScene(const Scene& scene, const render::ViewState& view, bool ground = false) {
    render::Frame frame = render::sceneFrame(scene, view, kWidth, kHeight,
                                             render::sceneFit(scene, render::UpAxis::kY));
    render::LineList lines;
    if (ground) {
        render::appendSceneGround(scene, frame, render::UpAxis::kY, lines);
        frame.lines = lines.data();
        frame.lineCount = lines.size();
    }
    Image image;
    std::string error;
    EXPECT_TRUE(skeltest::sharedRenderer().draw(frame, render::Style{}, image, &error)) << error;
    return image;
}

class SceneGolden : public ::testing::TestWithParam<SceneCase> {};

}  // namespace

TEST_P(SceneGolden, MatchesTheCommittedImage) {
    const SceneCase& c = GetParam();
    Scene scene;
    for (const char* file : c.files) {
        SkeletalModel m;
        Diagnostic d;
        ASSERT_TRUE(m.loadSkeleton(skeltest::bvhPath(file).c_str(), &d)) << d.str();
        scene.add(std::move(m), file);
    }
    scene.arrange(c.layout, 1);
    scene.setTime(c.time);
    expectMatchesGolden(c.name, renderScene(scene, render::viewFromEuler(c.rotate, 1.0f), true));
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneGolden, ::testing::ValuesIn(kSceneCases),
                         [](const ::testing::TestParamInfo<SceneCase>& param) {
                             std::string n = param.param.name;
                             for (char& ch : n) {
                                 ch = ch == '-' ? '_' : ch;
                             }
                             return n;
                         });

// A scene of one character, in any layout, is the model drawn alone, pixel
// for pixel: .skel models posed, BVH clips on a frame and between frames.
TEST(SceneOfOne, DrawsExactlyTheSamePixelsAsTheModelAlone) {
    for (const GoldenCase& c : kCases) {
        Scene scene;
        scene.add(loadCase(c), c.skel);
        scene.arrange(SceneLayout::kRow, 1);
        const render::ViewState view = render::viewFromEuler(c.rotate, c.zoom);
        const Image alone = renderCase(skeltest::sharedRenderer(), c, scene[0].model);
        EXPECT_EQ(renderScene(scene, view).rgba, alone.rgba) << c.name;
    }
    for (const MotionCase& c : kMotionCases) {
        Scene scene;
        scene.add(loadMotionCase(c), c.file);
        scene.arrange(SceneLayout::kGrid, 1);
        const double t =
            c.frame * scene[0].model.clip().frameTime + 0.3 * scene[0].model.clip().frameTime;
        for (const double time : {c.frame * scene[0].model.clip().frameTime, t}) {
            scene.setTime(time);
            const render::ViewState view = render::viewFromEuler(c.rotate, 1.0f);
            Image alone;
            std::string error;
            ASSERT_TRUE(skeltest::sharedRenderer().render(scene[0].model, view, kWidth, kHeight,
                                                          render::Style{}, alone, &error))
                << error;
            EXPECT_EQ(renderScene(scene, view).rgba, alone.rgba) << c.name << " at " << time;
        }
    }
}

// A scene's strobe (issue 39), as `render CMU WALK --layout row --strobe
// 0:480:60` draws it: each character at the scene's frames 0, 60, ... 480
// of the first file's 120 fps, in its own colour, the older fainter.
TEST(ScenePictureGolden, TwoFileStrobeInARow) {
    Scene scene;
    for (const char* file : {"cmu_01_01_zyx.bvh", "walk01_zxy.bvh"}) {
        SkeletalModel m;
        Diagnostic d;
        ASSERT_TRUE(m.loadSkeleton(skeltest::bvhPath(file).c_str(), &d)) << d.str();
        scene.add(std::move(m), file);
    }
    scene.arrange(SceneLayout::kRow, 1);
    render::ScenePictureOptions options;
    options.strobe = render::planStrobe(0, 480, 60, 1.0 / 120.0, render::kDefaultFade, 0.0f,
                                        render::kSkeletonColour, options.background);
    render::ScenePicture picture;
    render::composeScenePicture(scene, options, nullptr, render::viewFromEuler({10, -20, 0}, 1.0f),
                                kWidth, kHeight, 0.0, picture);
    Image image;
    std::string error;
    ASSERT_TRUE(skeltest::sharedRenderer().draw(picture.frame, render::Style{}, image, &error))
        << error;
    expectMatchesGolden("scene-strobe-row", image);
}
