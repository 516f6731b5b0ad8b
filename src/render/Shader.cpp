#include "render/Shader.h"

#include <vector>

namespace skel::render {

namespace {

// The info log of a shader or program, read with that kind's two calls.
template <class GetInt, class GetLog>
std::string infoLog(GLuint object, GetInt getInt, GetLog getLog) {
    GLint length = 0;
    getInt(object, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1), '\0');
    getLog(object, static_cast<GLsizei>(log.size()), nullptr, log.data());
    return log.data();
}

std::string shaderLog(GLuint shader) {
    return infoLog(shader, glGetShaderiv, glGetShaderInfoLog);
}

std::string programLog(GLuint program) {
    return infoLog(program, glGetProgramiv, glGetProgramInfoLog);
}

GLuint compile(GLenum stage, std::string_view source, std::string* error) {
    const GLuint shader = glCreateShader(stage);
    const char* text = source.data();
    const GLint length = static_cast<GLint>(source.size());
    glShaderSource(shader, 1, &text, &length);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        if (error) {
            *error = std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                     " shader failed to compile:\n" + shaderLog(shader);
        }
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

}  // namespace

ShaderProgram::~ShaderProgram() {
    if (m_program) {
        glDeleteProgram(m_program);
    }
}

bool ShaderProgram::build(std::string_view vertexSource, std::string_view fragmentSource,
                          std::string* error) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertexSource, error);
    if (!vs) {
        return false;
    }
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragmentSource, error);
    if (!fs) {
        glDeleteShader(vs);
        return false;
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        if (error) {
            *error = "shader program failed to link:\n" + programLog(program);
        }
        glDeleteProgram(program);
        return false;
    }
    if (m_program) {
        glDeleteProgram(m_program);
    }
    m_program = program;
    return true;
}

}  // namespace skel::render
