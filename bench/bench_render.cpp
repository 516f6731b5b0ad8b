// Rendering, headless (OSMesa llvmpipe) at 800x600: one frame including the
// read-back (glReadPixels, which waits for the GPU work like glFinish), as a
// playback frame draws it, for a 13-joint figure, the CMU motion-capture
// figure of ../shared/bvh/cmu_01_01_zyx.bvh (38 joints, at frame 1000 of its
// walk, framed to fit as skeleton-cli renders it) and a crowd of 10^4 joints.
//   (a) the project's Renderer: two instanced draws, detail by on-screen size,
//       back faces culled
//   (b) textbook: 50x50-segment spheres and 36-slice cylinders, one draw call
//       per joint and per bone with per-draw uniforms, no face culling
// The 13- and 38-joint cases also report whether the project's image passes
// the golden comparison against the baseline's high-detail image.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <memory>

#include "../tests/ImageCompare.h"
#include "BenchModels.h"
#include "headless/OffscreenRender.h"
#include "render/Mesh.h"
#include "render/Picture.h"
#include "render/RenderTarget.h"
#include "render/Shader.h"
#include "skeleton/formats/DefaultSkeleton.h"

namespace {

using namespace skel;

constexpr int kW = 800, kH = 600;
constexpr int kCmuJoints = 38;

headless::OffscreenRenderer& offscreen() {
    static headless::OffscreenRenderer* r = [] {
        auto* p = new headless::OffscreenRenderer;
        std::string error;
        if (!p->init(&error)) {
            std::fprintf(stderr, "bench_render: %s\n", error.c_str());
            std::exit(1);
        }
        return p;
    }();
    return *r;
}

const SkeletalModel& model(int joints) {
    static std::map<int, std::unique_ptr<SkeletalModel>> cache;
    auto& slot = cache[joints];
    if (!slot) {
        slot = std::make_unique<SkeletalModel>();
        if (joints == 13) {
            slot->loadSkeletonFromText(defaultSkeletonText(), "human.skel");
        } else if (joints == kCmuJoints) {
            if (!slot->loadSkeleton(SKELETON_CMU_BVH)) {
                std::fprintf(stderr, "bench_render: cannot load %s\n", SKELETON_CMU_BVH);
                std::exit(1);
            }
            slot->setFrame(1000);
        } else {
            slot->loadSkeletonFromText(skelbench::humanCrowd((joints - 1) / 13), "crowd.skel");
        }
    }
    return *slot;
}

// --- (b) the textbook renderer ------------------------------------------------

const char* const kNaiveVert = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_mvp;
uniform mat4 u_modelView;
out vec3 v_normal;
out vec3 v_viewPos;
void main() {
    v_normal = transpose(inverse(mat3(u_modelView))) * a_normal;
    v_viewPos = (u_modelView * vec4(a_position, 1.0)).xyz;
    gl_Position = u_mvp * vec4(a_position, 1.0);
})";
const char* const kNaiveFrag = R"(#version 330 core
in vec3 v_normal;
in vec3 v_viewPos;
uniform vec3 u_color;
out vec4 o_color;
void main() {
    vec3 n = normalize(v_normal);
    vec3 v = normalize(-v_viewPos);
    if (dot(n, v) < 0.0) n = -n;
    vec3 l = normalize(vec3(-0.3, 0.4, 1.0));
    vec3 h = normalize(l + v);
    vec3 c = u_color * (0.3 + 0.7 * max(dot(n, l), 0.0)) + vec3(0.25 * pow(max(dot(n, h), 0.0), 40.0));
    o_color = vec4(min(c, vec3(1.0)), 1.0);
})";

struct NaiveMesh {
    GLuint vao = 0, vbo = 0, ibo = 0;
    GLsizei count = 0;
    explicit NaiveMesh(const render::MeshData& m) {
        glGenVertexArrays(1, &vao);
        glBindVertexArray(vao);
        glGenBuffers(1, &vbo);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m.vertices.size() * sizeof(render::Vertex)),
                     m.vertices.data(), GL_STATIC_DRAW);
        glGenBuffers(1, &ibo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * 4), m.indices.data(),
                     GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(render::Vertex), nullptr);
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(render::Vertex),
                              reinterpret_cast<void*>(sizeof(glm::vec3)));
        count = GLsizei(m.indices.size());
        glBindVertexArray(0);
    }
};

struct NaiveRenderer {
    render::ShaderProgram program;
    std::unique_ptr<NaiveMesh> sphere, cylinder;
    render::RenderTarget target;
    NaiveRenderer() {
        offscreen();  // the context
        std::string error;
        program.build(kNaiveVert, kNaiveFrag, &error);
        sphere = std::make_unique<NaiveMesh>(render::makeSphere(50, 50));
        cylinder = std::make_unique<NaiveMesh>(render::makeCylinder(36));
        target.resize(kW, kH, &error);
    }
    // Joints and bones as the project's renderer sizes them: in model units
    // after the fit, as thick on screen as the assignment's figure's.
    Image draw(const SkeletalModel& m, const render::Fit& fit) {
        target.bind();
        glClearColor(0.95f, 0.95f, 0.95f, 1.0f);
        glEnable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(program.id());
        const glm::mat4 view = render::Camera::view();
        const glm::mat4 proj = render::Camera::projection(float(kW) / float(kH));
        glUniform3f(program.uniform("u_color"), 0.6f, 1.0f, 0.6f);
        const GLint mvp = program.uniform("u_mvp"), mv = program.uniform("u_modelView");
        const auto one = [&](const glm::mat4& model, const NaiveMesh& mesh) {
            const glm::mat4 modelView = view * model;
            glUniformMatrix4fv(mv, 1, GL_FALSE, glm::value_ptr(modelView));
            glUniformMatrix4fv(mvp, 1, GL_FALSE, glm::value_ptr(proj * modelView));
            glBindVertexArray(mesh.vao);
            glDrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
        };
        const float thin = 1.0f / fit.scale;
        for (const glm::mat4& j : m.jointMatList) {
            one(fit.matrix * glm::scale(j, glm::vec3(0.02f * thin)), *sphere);
        }
        for (const glm::mat4& b : m.boneMatList) {
            one(fit.matrix * glm::scale(b, glm::vec3(thin, thin, 1.0f)), *cylinder);
        }
        return Image{kW, kH, target.readPixels()};
    }
};

NaiveRenderer& naive() {
    static NaiveRenderer* r = new NaiveRenderer;
    return *r;
}

void perFrame(benchmark::State& state) {
    state.counters["ms/frame"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void Project(benchmark::State& state) {
    const SkeletalModel& m = model(int(state.range(0)));
    const render::Fit fit = render::fitFor(m, render::UpAxis::kY);
    Image image;
    std::string error;
    // Untimed: the context, the shaders' compilation and the first draw's
    // JIT (200-500 ms), which a run of one iteration would otherwise report.
    offscreen().render(m, {}, kW, kH, render::Style{}, image, &error, -1, &fit);
    for (auto _ : state) {
        offscreen().render(m, {}, kW, kH, render::Style{}, image, &error, -1, &fit);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    perFrame(state);
    if (state.range(0) <= kCmuJoints) {
        const Image reference = naive().draw(m, fit);
        const skeltest::Comparison c = skeltest::compareImages(reference, image);
        state.counters["matches_reference"] = c.matches() ? 1 : 0;
        state.counters["differing_pixels"] = double(c.differing);
        // SKELETON_BENCH_IMAGES=DIR keeps both images for a look.
        if (const char* dir = std::getenv("SKELETON_BENCH_IMAGES")) {
            const std::string n = std::to_string(state.range(0));
            skel::Diagnostic d;
            writePng(std::string(dir) + "/project-" + n + ".png", image, d);
            writePng(std::string(dir) + "/reference-" + n + ".png", reference, d);
        }
    }
}

void Baseline(benchmark::State& state) {
    const SkeletalModel& m = model(int(state.range(0)));
    const render::Fit fit = render::fitFor(m, render::UpAxis::kY);
    naive().draw(model(13), render::Fit{});  // Untimed, as the project's set-up.
    for (auto _ : state) {
        Image image = naive().draw(m, fit);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    perFrame(state);
}

// A strobe image (render --strobe) of `range(0)` frames of the CMU walk,
// every 10th from frame 1000 (1: frame 1000 alone, as render --frame draws
// it), with the ground: posing every figure, composing the picture,
// drawing it and reading it back. Issue 39 asks 100 frames at most 3x one.
void Strobe(benchmark::State& state) {
    static SkeletalModel walk;
    if (walk.empty() && !walk.loadSkeleton(SKELETON_CMU_BVH)) {
        std::fprintf(stderr, "bench_render: cannot load %s\n", SKELETON_CMU_BVH);
        std::exit(1);
    }
    const int figures = int(state.range(0));
    render::PictureOptions options;
    if (figures > 1) {
        options.strobe = render::planStrobe(1000, 1000 + 10 * (figures - 1), 10,
                                            walk.clip().frameTime, render::kDefaultFade, 0.0f,
                                            render::kSkeletonColour, options.background);
    }
    const skel::Bounds clip = skel::clipBounds(walk);
    Image image;
    std::string error;
    const auto once = [&] {
        if (figures == 1) {
            walk.setFrame(1000);
        }
        render::Picture picture;
        render::composePicture(walk, options, nullptr, clip, {}, kW, kH, 1000.0 / 120.0, picture);
        offscreen().draw(picture.frame, render::Style{}, image, &error);
    };
    once();  // Untimed: the set-up and the first draw's JIT.
    for (auto _ : state) {
        once();
        benchmark::DoNotOptimize(image.rgba.data());
    }
    perFrame(state);
}

}  // namespace

BENCHMARK(Strobe)->Arg(1)->Arg(100)->Unit(benchmark::kMillisecond)->MinTime(0.5)->UseRealTime();
BENCHMARK(Project)
    ->Arg(13)
    ->Arg(kCmuJoints)
    ->Arg(10011)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5)
    ->UseRealTime();
BENCHMARK(Baseline)
    ->Arg(13)
    ->Arg(kCmuJoints)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();
// A baseline frame of 10^4 joints takes about 20-30 s here: one.
BENCHMARK(Baseline)->Arg(10011)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_MAIN();
