// Shader: compiles and links a GLSL program, reporting the driver's log.
// A ShaderProgram owns its GL program: build and destroy it with the same
// context current.
#pragma once

#include <string>
#include <string_view>

#include "render/Gl.h"

namespace skel::render {

class ShaderProgram {
  public:
    ShaderProgram() = default;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;
    ~ShaderProgram();

    // Compiles both stages and links them. On failure returns false and sets
    // *error to the stage and the driver's log.
    bool build(std::string_view vertexSource, std::string_view fragmentSource, std::string* error);

    GLuint id() const { return m_program; }
    GLint uniform(const char* name) const { return glGetUniformLocation(m_program, name); }

  private:
    GLuint m_program = 0;
};

}  // namespace skel::render
