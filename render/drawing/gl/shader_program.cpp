#include "render/drawing/gl/shader_program.hpp"

#include <stdexcept>
#include <vector>

namespace rowsim::render {
namespace {

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  gl::GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
  gl::GetShaderInfoLog(shader, length, nullptr, log.data());
  return log.data();
}

std::string programLog(GLuint program) {
  GLint length = 0;
  gl::GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
  gl::GetProgramInfoLog(program, length, nullptr, log.data());
  return log.data();
}

// Returns a compiled shader; the caller deletes it.
GLuint compile(const std::string& name, GLenum stage, const std::string& source) {
  const GLuint shader = gl::CreateShader(stage);
  const char* text = source.c_str();
  gl::ShaderSource(shader, 1, &text, nullptr);
  gl::CompileShader(shader);
  GLint ok = GL_FALSE;
  gl::GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = shaderLog(shader);
    gl::DeleteShader(shader);
    throw std::runtime_error("GLSL " +
                             std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             " shader of program '" + name + "' failed to compile: " + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& name, const std::string& vertex_source,
                             const std::string& fragment_source) {
  const GLuint vertex = compile(name, GL_VERTEX_SHADER, vertex_source);
  GLuint fragment = 0;
  try {
    fragment = compile(name, GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    gl::DeleteShader(vertex);
    throw;
  }
  program_ = gl::CreateProgram();
  gl::AttachShader(program_, vertex);
  gl::AttachShader(program_, fragment);
  gl::LinkProgram(program_);
  // The linked program keeps what it needs; the shader objects can go now.
  gl::DeleteShader(vertex);
  gl::DeleteShader(fragment);
  GLint ok = GL_FALSE;
  gl::GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = programLog(program_);
    gl::DeleteProgram(program_);
    throw std::runtime_error("GLSL program '" + name + "' failed to link: " + log);
  }
}

ShaderProgram::~ShaderProgram() { gl::DeleteProgram(program_); }

void ShaderProgram::use() const { gl::UseProgram(program_); }

GLint ShaderProgram::uniform(const char* uniform_name) const {
  return gl::GetUniformLocation(program_, uniform_name);
}

}  // namespace rowsim::render
