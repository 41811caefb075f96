// A linked GLSL program built from a vertex and a fragment shader.
#pragma once

#include <string>

#include "render/drawing/gl/gl_headers.hpp"

namespace rowsim::render {

class ShaderProgram {
 public:
  // Compiles and links; throws std::runtime_error with the compiler's log,
  // naming `name`, on failure. The owning context must be current.
  ShaderProgram(const std::string& name, const std::string& vertex_source,
                const std::string& fragment_source);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  // Location of a uniform; -1 if the program has none of that name (GL then
  // ignores what is set there).
  GLint uniform(const char* uniform_name) const;

 private:
  GLuint program_ = 0;
};

}  // namespace rowsim::render
