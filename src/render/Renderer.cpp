#include "render/Renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <string_view>

#include "render/GlCheck.h"
#include "render/Mesh.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel {
std::string_view shader_bone_vert();
std::string_view shader_bone_frag();
std::string_view shader_tube_vert();
std::string_view shader_tube_frag();
std::string_view shader_sphere_vert();
std::string_view shader_sphere_frag();
std::string_view shader_lighting_glsl();
std::string_view shader_lines_vert();
std::string_view shader_lines_frag();
}  // namespace skel

namespace skel::render {

namespace {

// Vertex attribute `location` of the bound vertex array: `size` floats at
// byte `offset` of each `stride` bytes of the bound GL_ARRAY_BUFFER, advancing
// per vertex, or per instance when `perInstance`.
void floatAttribute(GLuint location, GLint size, std::size_t stride, std::size_t offset,
                    bool perInstance = false) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(stride),
                          reinterpret_cast<void*>(offset));
    if (perInstance) {
        glVertexAttribDivisor(location, 1);
    }
}

}  // namespace

Renderer::~Renderer() {
    glDeleteVertexArrays(1, &m_spheres.vao);
    glDeleteVertexArrays(1, &m_cylinders.vao);
    glDeleteVertexArrays(1, &m_tubes.vao);
    glDeleteVertexArrays(1, &m_lineVao);
    const GLuint buffers[] = {m_vbo,
                              m_ibo,
                              m_spheres.instances,
                              m_cylinders.instances,
                              m_tubes.instances,
                              m_spheres.colours,
                              m_cylinders.colours,
                              m_tubes.colours,
                              m_lineVbo,
                              m_quadVbo};
    glDeleteBuffers(10, buffers);
}

bool Renderer::init(std::string* error) {
    if (!buildPrograms(error)) {
        return false;
    }
    setUpMeshes();
    setUpQuads();
    setUpLines();
    if (!m_labels.init(error)) {
        return false;
    }
    checkGl("Renderer::init");
    return true;
}

bool Renderer::buildPrograms(std::string* error) {
    // The skeleton fragment shaders start with the shared lighting code.
    const std::string lighting(shader_lighting_glsl());
    if (!m_boneProgram.build(shader_bone_vert(), lighting + std::string(shader_bone_frag()),
                             error) ||
        !m_tubeProgram.build(shader_tube_vert(), lighting + std::string(shader_tube_frag()),
                             error) ||
        !m_sphereProgram.build(shader_sphere_vert(), lighting + std::string(shader_sphere_frag()),
                               error) ||
        !m_lineProgram.build(shader_lines_vert(), shader_lines_frag(), error)) {
        return false;
    }
    return true;
}

// The closed cylinder's levels, with the bone matrices per instance.
void Renderer::setUpMeshes() {
    // Every level of both meshes in one vertex and one index buffer.
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    const auto append = [&](const MeshData& data) {
        Mesh mesh;
        mesh.baseVertex = static_cast<GLint>(vertices.size());
        mesh.firstIndex = indices.size();
        mesh.indexCount = static_cast<GLsizei>(data.indices.size());
        mesh.vertexCount = static_cast<GLsizei>(data.vertices.size());
        vertices.insert(vertices.end(), data.vertices.begin(), data.vertices.end());
        indices.insert(indices.end(), data.indices.begin(), data.indices.end());
        return mesh;
    };
    for (const int slices : kSliceLevels) {
        m_cylinders.levels.push_back(append(makeCylinder(slices)));
    }
    glGenBuffers(1, &m_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                 vertices.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &m_ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    // The bones' VAO: the mesh at locations 0-1 (position, normal).
    glGenVertexArrays(1, &m_cylinders.vao);
    glBindVertexArray(m_cylinders.vao);
    glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
    floatAttribute(0, 3, sizeof(Vertex), offsetof(Vertex, position));
    floatAttribute(1, 3, sizeof(Vertex), offsetof(Vertex, normal));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_ibo);
    setUpInstances(m_cylinders);
}

// The quad of a ray-cast joint or tube: four corners at location 0, drawn as
// a triangle strip per instance.
void Renderer::setUpQuads() {
    const float corners[] = {-1.0f, -1.0f, 1.0f, -1.0f, -1.0f, 1.0f, 1.0f, 1.0f};
    glGenBuffers(1, &m_quadVbo);
    glBindBuffer(GL_ARRAY_BUFFER, m_quadVbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    for (Batch* batch : {&m_spheres, &m_tubes}) {
        glGenVertexArrays(1, &batch->vao);
        glBindVertexArray(batch->vao);
        glBindBuffer(GL_ARRAY_BUFFER, m_quadVbo);
        floatAttribute(0, 2, 2 * sizeof(float), 0);
        setUpInstances(*batch);
    }
}

// The guide lines: position and colour at locations 0-1, refilled each draw.
void Renderer::setUpLines() {
    glGenVertexArrays(1, &m_lineVao);
    glBindVertexArray(m_lineVao);
    glGenBuffers(1, &m_lineVbo);
    glBindBuffer(GL_ARRAY_BUFFER, m_lineVbo);
    floatAttribute(0, 3, sizeof(LineVertex), offsetof(LineVertex, position));
    floatAttribute(1, 3, sizeof(LineVertex), offsetof(LineVertex, color));
    glBindVertexArray(0);
}

// The batch's instance matrices at locations 2-5 (one column each) and
// colours at location 6, advancing once per instance.
void Renderer::setUpInstances(Batch& batch) {
    glGenBuffers(1, &batch.instances);
    glBindBuffer(GL_ARRAY_BUFFER, batch.instances);
    for (GLuint c = 0; c < 4; ++c) {
        floatAttribute(2 + c, 4, sizeof(glm::mat4), sizeof(glm::vec4) * c, true);
    }
    glGenBuffers(1, &batch.colours);
    glBindBuffer(GL_ARRAY_BUFFER, batch.colours);
    floatAttribute(6, 3, sizeof(glm::vec3), 0, true);
}

// Orphan and refill: the driver need not wait for last frame's draw.
void Renderer::upload(Batch& batch, const glm::mat4* matrices, const glm::vec3* colours,
                      std::size_t count) {
    glBindVertexArray(batch.vao);
    glBindBuffer(GL_ARRAY_BUFFER, batch.instances);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count * sizeof(glm::mat4)), matrices,
                 GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, batch.colours);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count * sizeof(glm::vec3)), colours,
                 GL_STREAM_DRAW);
}

bool Renderer::capsHidden(const Figure& figure, const Style& style) {
    // A bone's end caps sit at its two joints' centres, inside their spheres
    // whenever joints are drawn at least as thick as bones: then the open
    // tube is enough, and it is ray-cast. Otherwise the closed cylinder mesh.
    return style.showJoints && figure.jointCount > 0 && style.jointRadius >= kBoneRadius;
}

void Renderer::gather(const Frame& frame, const Style& style, Kind kind, Instances& out) {
    out.matrices = nullptr;
    out.count = 0;
    out.merged.clear();
    out.colours.clear();
    const bool joints = kind == Kind::kJoints;
    std::size_t taken = 0;
    for (const Figure& figure : frame.figures) {
        const bool take =
            joints ? style.showJoints
                   : style.showBones && capsHidden(figure, style) == (kind == Kind::kTubes);
        const std::size_t n = joints ? figure.jointCount : figure.boneCount;
        if (!take || n == 0) {
            continue;
        }
        const glm::mat4* matrices = joints ? figure.joints : figure.bones;
        if (++taken == 2) {  // A second figure: copy from here on.
            out.merged.assign(out.matrices, out.matrices + out.count);
        }
        if (taken >= 2) {
            out.merged.insert(out.merged.end(), matrices, matrices + n);
        } else {
            out.matrices = matrices;
        }
        const std::size_t first = out.colours.size();
        out.colours.resize(first + n, figure.colour);
        if (joints && figure.highlightJoint >= 0 &&
            static_cast<std::size_t>(figure.highlightJoint) < n) {
            out.colours[first + static_cast<std::size_t>(figure.highlightJoint)] = style.highlight;
        }
        out.count = out.colours.size();
    }
    if (taken >= 2) {
        out.matrices = out.merged.data();
    }
}

void Renderer::drawInstances(Batch& batch, const Mesh* mesh, const Instances& instances) {
    const glm::mat4* matrices = instances.matrices;
    const std::size_t count = instances.count;
    // A driver may take draws faster than it carries them out, and keep each
    // waiting one's work (llvmpipe: its binned triangles). So each run waits
    // until the one before it is drawn: one is drawn while the next is queued.
    GLsync previous = nullptr;
    for (std::size_t first = 0; first < count; first += kInstancesPerDraw) {
        const std::size_t n = std::min(kInstancesPerDraw, count - first);
        upload(batch, matrices + first, instances.colours.data() + first, n);
        if (mesh) {
            glDrawElementsInstancedBaseVertex(
                GL_TRIANGLES, mesh->indexCount, GL_UNSIGNED_INT,
                reinterpret_cast<void*>(mesh->firstIndex * sizeof(std::uint32_t)),
                static_cast<GLsizei>(n), mesh->baseVertex);
        } else {
            glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(n));
        }
        if (first + n < count || previous) {  // Not for a model drawn in one run.
            const GLsync drawn = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
            if (previous) {
                glClientWaitSync(previous, GL_SYNC_FLUSH_COMMANDS_BIT, GL_TIMEOUT_IGNORED);
                glDeleteSync(previous);
            }
            previous = drawn;
        }
    }
    if (previous) {
        glDeleteSync(previous);
    }
}

void Renderer::drawSpheres(const Frame& frame, const Style& style, const glm::mat4& modelView,
                           const glm::mat4& projection) {
    glUseProgram(m_sphereProgram.id());
    setCommonUniforms(m_sphereProgram, modelView, projection);
    glUniform1f(m_sphereProgram.uniform("u_radius"), style.jointRadius / frame.fit.scale);
    glUniform1f(m_sphereProgram.uniform("u_pixelSize"),
                2.0f / (projection[1][1] * static_cast<float>(frame.height)));
    setSamplePositions(m_sphereProgram);
    // Each quad faces the eye. The fragment's alpha is the share of the
    // pixel's samples inside the outline: alpha-to-coverage covers that many
    // samples, as a mesh's edge would, and the alpha itself is not stored
    // (the image stays opaque; llvmpipe ignores GL_SAMPLE_ALPHA_TO_ONE).
    glDisable(GL_CULL_FACE);
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    drawInstances(m_spheres, nullptr, m_joints);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glEnable(GL_CULL_FACE);
}

void Renderer::drawTubes(const Frame& frame, const glm::mat4& modelView,
                         const glm::mat4& projection) {
    glUseProgram(m_tubeProgram.id());
    setCommonUniforms(m_tubeProgram, modelView, projection);
    glUniform1f(m_tubeProgram.uniform("u_boneWidth"), 1.0f / frame.fit.scale);
    // Each quad faces the eye whichever way round its corners go.
    glDisable(GL_CULL_FACE);
    drawInstances(m_tubes, nullptr, m_bones);
    glEnable(GL_CULL_FACE);
}

// The offsets from the pixel centre of the bound framebuffer's samples, for
// sphere.frag's coverage. Four are passed whatever the target has: with fewer
// they repeat (two samples count twice each), with none all four are the
// centre (an aliased edge, as without multisampling).
void Renderer::setSamplePositions(const ShaderProgram& program) {
    GLint samples = 0;
    glGetIntegerv(GL_SAMPLES, &samples);
    glm::vec4 x(0.0f);
    glm::vec4 y(0.0f);
    for (int i = 0; i < 4 && samples > 0; ++i) {
        float position[2] = {0.5f, 0.5f};
        glGetMultisamplefv(GL_SAMPLE_POSITION, static_cast<GLuint>(i % samples), position);
        x[i] = position[0] - 0.5f;
        y[i] = position[1] - 0.5f;
    }
    glUniform4fv(program.uniform("u_sampleX"), 1, glm::value_ptr(x));
    glUniform4fv(program.uniform("u_sampleY"), 1, glm::value_ptr(y));
}

void Renderer::setCommonUniforms(const ShaderProgram& program, const glm::mat4& modelView,
                                 const glm::mat4& projection) {
    glUniformMatrix4fv(program.uniform("u_modelView"), 1, GL_FALSE, glm::value_ptr(modelView));
    glUniformMatrix4fv(program.uniform("u_projection"), 1, GL_FALSE, glm::value_ptr(projection));
}

// Every figure's joints in one run of draws, then their tubes, then their
// cylinders: the depth test makes the order of figures invisible.
void Renderer::drawFigures(const Frame& frame, const Style& style, const glm::mat4& modelView,
                           const glm::mat4& projection, int cylinderLevel) {
    gather(frame, style, Kind::kJoints, m_joints);
    if (m_joints.count > 0) {
        drawSpheres(frame, style, modelView, projection);
    }
    gather(frame, style, Kind::kTubes, m_bones);
    if (m_bones.count > 0) {
        drawTubes(frame, modelView, projection);
    }
    gather(frame, style, Kind::kCylinders, m_bones);
    if (m_bones.count > 0) {
        glUseProgram(m_boneProgram.id());
        setCommonUniforms(m_boneProgram, modelView, projection);
        glUniform1f(m_boneProgram.uniform("u_boneWidth"), 1.0f / frame.fit.scale);
        const Mesh& mesh = m_cylinders.levels[static_cast<std::size_t>(cylinderLevel)];
        drawInstances(m_cylinders, &mesh, m_bones);
    }
}

void Renderer::draw(const Frame& frame, const Style& style) {
    glClearColor(style.background.r, style.background.g, style.background.b, 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_BLEND);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (frame.width <= 0 || frame.height <= 0) {
        return;
    }

    const float aspect = static_cast<float>(frame.width) / static_cast<float>(frame.height);
    const glm::mat4 modelView = Camera::view(frame.view.orthographic) *
                                modelMatrix(frame.view, frame.pivot) * frame.fit.matrix;
    const glm::mat4 projection = Camera::projection(aspect, frame.view.orthographic);
    // Bone detail from the on-screen radius at the pivot's depth: one level
    // for all the bones.
    const float pixelsPerUnit = pixelsPerUnitAtPivot(frame.view, frame.pivot, frame.height);
    const int cylinderLevel = detailLevel(kBoneRadius * pixelsPerUnit);

    if (frame.frontFrom < frame.figures.size()) {
        Frame back = frame;
        back.figures.resize(frame.frontFrom);
        Frame front = frame;
        front.figures.erase(front.figures.begin(),
                            front.figures.begin() + static_cast<std::ptrdiff_t>(frame.frontFrom));
        drawFigures(back, style, modelView, projection, cylinderLevel);
        if (frame.lineCount > 0) {
            drawLines(frame, modelView, projection);
        }
        glClear(GL_DEPTH_BUFFER_BIT);  // The front figures hide all that is drawn.
        drawFigures(front, style, modelView, projection, cylinderLevel);
    } else {
        drawFigures(frame, style, modelView, projection, cylinderLevel);
        if (frame.lineCount > 0) {
            drawLines(frame, modelView, projection);
        }
    }
    m_labels.draw(frame.glyphs, frame.glyphCount, frame.width, frame.height);
    glBindVertexArray(0);
    glUseProgram(0);
    checkGl("Renderer::draw");
}

void Renderer::drawLines(const Frame& frame, const glm::mat4& modelView,
                         const glm::mat4& projection) {
    glUseProgram(m_lineProgram.id());
    glUniformMatrix4fv(m_lineProgram.uniform("u_modelView"), 1, GL_FALSE,
                       glm::value_ptr(modelView));
    glUniformMatrix4fv(m_lineProgram.uniform("u_projection"), 1, GL_FALSE,
                       glm::value_ptr(projection));
    glBindVertexArray(m_lineVao);
    glBindBuffer(GL_ARRAY_BUFFER, m_lineVbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(frame.lineCount * sizeof(LineVertex)),
                 frame.lines, GL_STREAM_DRAW);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(frame.lineCount));
}

}  // namespace skel::render
