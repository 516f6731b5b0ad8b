// Renderer: turns jointMatList, boneMatList and a view into draw calls.
//
// The only place in the program that calls glDraw*. Joints are spheres of
// Style::jointRadius at each joint matrix, ray-cast on one screen-facing quad
// each (shaders/sphere.vert): exactly round at any zoom, four vertices a joint
// however many there are. Bones are the assignment's unit cylinder drawn with
// each bone matrix as it is. When joints are drawn, a bone's ends are inside
// their spheres and only its side shows: that open tube is ray-cast on one
// quad whose edges are its outline (shaders/tube.vert). With joints hidden,
// the closed cylinder is a mesh whose detail follows the on-screen size of a
// bone: more segments when zoomed in, fewer when it is a few pixels wide.
// Joints and bones are drawn instanced, each instance with its own colour, so
// the joints of every figure of a frame are one draw call (and their bones
// another) up to kInstancesPerDraw matrices a call; each call waits until the
// one before it is drawn: however large the model, the driver holds the work
// of a few calls instead of a whole frame's (bench/NOTES.md has the
// measurements). Last,
// over everything, the frame's label glyphs (its LabelPass, Labels.h).
//
// Needs a current GL 3.3 core context whose entry points glad has loaded;
// construct, init() and destroy the Renderer with that context current.
#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "render/Frame.h"
#include "render/Gl.h"
#include "render/LabelPass.h"
#include "render/Lines.h"
#include "render/Shader.h"

namespace skel::render {

// The most instances one draw call draws; their matrices are uploaded before it.
inline constexpr std::size_t kInstancesPerDraw = 65536;

class Renderer {
  public:
    Renderer() = default;
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;
    ~Renderer();

    // Compiles the shaders and uploads the meshes. Returns false with the
    // shader log in *error when the driver refuses them.
    bool init(std::string* error);

    // Clears the bound framebuffer to the background and draws the frame.
    void draw(const Frame& frame, const Style& style);

  private:
    struct Mesh {
        GLint baseVertex = 0;
        std::size_t firstIndex = 0;
        GLsizei indexCount = 0;
        GLsizei vertexCount = 0;
    };
    struct Batch {
        GLuint vao = 0;
        GLuint instances = 0;      // Their matrices (locations 2-5).
        GLuint colours = 0;        // Their colours (location 6).
        std::vector<Mesh> levels;  // Bones only: one mesh per detail level.
    };
    // The instances of one kind across the figures, in figure order.
    struct Instances {
        const glm::mat4* matrices = nullptr;  // Into `merged`, or the one figure's list.
        std::size_t count = 0;
        std::vector<glm::mat4> merged;  // Kept across frames for its memory.
        std::vector<glm::vec3> colours;
    };
    enum class Kind { kJoints, kTubes, kCylinders };
    // Fills `out` with the figures' instances of `kind` (the bones of a
    // figure are tubes or cylinders by capsHidden), each in its figure's
    // colour (a highlighted joint in the style's).
    static void gather(const Frame& frame, const Style& style, Kind kind, Instances& out);
    // Whether a figure's bone ends are inside its joints' spheres.
    static bool capsHidden(const Figure& figure, const Style& style);
    bool buildPrograms(std::string* error);
    void setUpMeshes();
    void setUpQuads();
    void setUpLines();
    void setUpInstances(Batch& batch);
    void upload(Batch& batch, const glm::mat4* matrices, const glm::vec3* colours,
                std::size_t count);
    // Draws `instances` with `batch` (the quad, or `mesh` of its levels) in
    // runs of kInstancesPerDraw.
    void drawInstances(Batch& batch, const Mesh* mesh, const Instances& instances);
    void drawFigures(const Frame& frame, const Style& style, const glm::mat4& modelView,
                     const glm::mat4& projection, int cylinderLevel);
    void drawSpheres(const Frame& frame, const Style& style, const glm::mat4& modelView,
                     const glm::mat4& projection);
    void drawTubes(const Frame& frame, const glm::mat4& modelView, const glm::mat4& projection);
    static void setSamplePositions(const ShaderProgram& program);
    static void setCommonUniforms(const ShaderProgram& program, const glm::mat4& modelView,
                                  const glm::mat4& projection);

    void drawLines(const Frame& frame, const glm::mat4& modelView, const glm::mat4& projection);

    ShaderProgram m_boneProgram;
    ShaderProgram m_tubeProgram;
    ShaderProgram m_sphereProgram;
    ShaderProgram m_lineProgram;
    GLuint m_lineVao = 0, m_lineVbo = 0;
    GLuint m_vbo = 0, m_ibo = 0, m_quadVbo = 0;
    Batch m_spheres, m_cylinders, m_tubes;
    Instances m_joints, m_bones;
    LabelPass m_labels;
};

}  // namespace skel::render
