// Owners of OpenGL object names (buffers, vertex arrays, framebuffers,
// renderbuffers, textures): generated on construction, deleted on destruction, movable
// so they can live in containers. The owning context must be current for
// both.
#pragma once

#include <utility>

#include "render/drawing/gl/gl_headers.hpp"

namespace rowsim::render {

template <void (*Generate)(GLsizei, GLuint*), void (*Delete)(GLsizei, const GLuint*)>
class GlName {
 public:
  GlName() { Generate(1, &name_); }
  ~GlName() { release(); }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;
  GlName(GlName&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlName& operator=(GlName&& other) noexcept {
    if (this != &other) {
      release();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }

  GLuint get() const { return name_; }

 private:
  void release() {
    if (name_ != 0) {
      Delete(1, &name_);
    }
  }

  GLuint name_ = 0;  // 0: moved from
};

using GlBuffer = GlName<glGenBuffers, glDeleteBuffers>;
using GlVertexArray = GlName<glGenVertexArrays, glDeleteVertexArrays>;
using GlFramebuffer = GlName<glGenFramebuffers, glDeleteFramebuffers>;
using GlRenderbuffer = GlName<glGenRenderbuffers, glDeleteRenderbuffers>;
using GlTexture = GlName<glGenTextures, glDeleteTextures>;

}  // namespace rowsim::render
