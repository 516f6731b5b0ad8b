#include "render/Renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <string_view>

#include "render/GlCheck.h"
#include "render/Mesh.h"
#include "skeleton/SkeletalModel.h"

namespace skel {
std::string_view shader_skeleton_vert();
std::string_view shader_skeleton_frag();
std::string_view shader_lines_vert();
std::string_view shader_lines_frag();
}  // namespace skel

namespace skel::render {

Renderer::~Renderer() {
    glDeleteVertexArrays(1, &m_spheres.vao);
    glDeleteVertexArrays(1, &m_cylinders.vao);
    glDeleteVertexArrays(1, &m_lineVao);
    const GLuint buffers[] = {m_vbo, m_ibo, m_spheres.instances, m_cylinders.instances, m_lineVbo};
    glDeleteBuffers(5, buffers);
}

bool Renderer::init(std::string* error) {
    if (!m_program.build(shader_skeleton_vert(), shader_skeleton_frag(), error) ||
        !m_lineProgram.build(shader_lines_vert(), shader_lines_frag(), error)) {
        return false;
    }
    const GLuint p = m_program.id();
    m_uModelView = glGetUniformLocation(p, "u_modelView");
    m_uProjection = glGetUniformLocation(p, "u_projection");
    m_uMeshScale = glGetUniformLocation(p, "u_meshScale");
    m_uColor = glGetUniformLocation(p, "u_color");
    m_uHighlightColor = glGetUniformLocation(p, "u_highlightColor");
    m_uHighlight = glGetUniformLocation(p, "u_highlight");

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
        m_spheres.levels.push_back(append(makeSphere(slices, sphereStacks(slices))));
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
    setUp(m_spheres, m_vbo, m_ibo);
    setUp(m_cylinders, m_vbo, m_ibo);

    glGenVertexArrays(1, &m_lineVao);
    glBindVertexArray(m_lineVao);
    glGenBuffers(1, &m_lineVbo);
    glBindBuffer(GL_ARRAY_BUFFER, m_lineVbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                          reinterpret_cast<void*>(offsetof(LineVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                          reinterpret_cast<void*>(offsetof(LineVertex, color)));
    glBindVertexArray(0);
    checkGl("Renderer::init");
    return true;
}

// One VAO per mesh kind: the shared mesh buffers at locations 0-1, and that
// kind's instance matrices at 2-5, advancing once per instance.
void Renderer::setUp(Batch& batch, GLuint vbo, GLuint ibo) {
    glGenVertexArrays(1, &batch.vao);
    glBindVertexArray(batch.vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, normal)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glGenBuffers(1, &batch.instances);
    glBindBuffer(GL_ARRAY_BUFFER, batch.instances);
    for (GLuint c = 0; c < 4; ++c) {
        glEnableVertexAttribArray(2 + c);
        glVertexAttribPointer(2 + c, 4, GL_FLOAT, GL_FALSE, sizeof(glm::mat4),
                              reinterpret_cast<void*>(sizeof(glm::vec4) * c));
        glVertexAttribDivisor(2 + c, 1);
    }
}

void Renderer::drawBatch(Batch& batch, const Mesh& mesh, const glm::mat4* matrices,
                         std::size_t count) {
    glBindVertexArray(batch.vao);
    glBindBuffer(GL_ARRAY_BUFFER, batch.instances);
    // Orphan and refill: the driver need not wait for last frame's draw.
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count * sizeof(glm::mat4)), matrices,
                 GL_STREAM_DRAW);
    glDrawElementsInstancedBaseVertex(
        GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT,
        reinterpret_cast<void*>(mesh.firstIndex * sizeof(std::uint32_t)),
        static_cast<GLsizei>(count), mesh.baseVertex);
    ++m_stats.drawCalls;
    m_stats.vertices += count * static_cast<std::size_t>(mesh.indexCount);
}

void Renderer::draw(const Frame& frame, const Style& style) {
    m_stats = Stats{};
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
    const glm::mat4 modelView = Camera::view() * modelMatrix(frame.view, frame.pivot);
    const glm::mat4 projection = Camera::projection(aspect);
    // Detail from the on-screen radius at the pivot's depth: one level per
    // draw call, so the call count stays two.
    const float pixelsPerUnit = pixelsPerUnitAtPivot(frame.view, frame.pivot, frame.height);
    m_stats.sphereLevel = detailLevel(style.jointRadius * pixelsPerUnit);
    m_stats.cylinderLevel = detailLevel(kBoneRadius * pixelsPerUnit);

    glUseProgram(m_program.id());
    glUniformMatrix4fv(m_uModelView, 1, GL_FALSE, glm::value_ptr(modelView));
    glUniformMatrix4fv(m_uProjection, 1, GL_FALSE, glm::value_ptr(projection));
    glUniform3fv(m_uColor, 1, glm::value_ptr(style.skeleton));
    glUniform3fv(m_uHighlightColor, 1, glm::value_ptr(style.highlight));

    if (style.showJoints && frame.jointCount > 0) {
        glUniform1f(m_uMeshScale, style.jointRadius);
        glUniform1i(m_uHighlight, frame.highlightJoint);
        drawBatch(m_spheres, m_spheres.levels[static_cast<std::size_t>(m_stats.sphereLevel)],
                  frame.joints, frame.jointCount);
    }
    if (style.showBones && frame.boneCount > 0) {
        glUniform1f(m_uMeshScale, 1.0f);
        glUniform1i(m_uHighlight, -1);
        drawBatch(m_cylinders, m_cylinders.levels[static_cast<std::size_t>(m_stats.cylinderLevel)],
                  frame.bones, frame.boneCount);
    }
    if (frame.lineCount > 0) {
        drawLines(frame, modelView, projection);
    }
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
    ++m_stats.drawCalls;
}

}  // namespace skel::render
