// Owners of OpenGL object names (buffers, vertex arrays, framebuffers,
// renderbuffers, textures): generated on construction, deleted on destruction, movable
// so they can live in containers. The owning context must be current for
// both.
#pragma once

#include <utility>

#include "render/drawing/gl/gl_headers.hpp"

namespace rowsim::render {

// Which GL calls make and delete one kind of name.
#define ROWSIM_GL_NAME_KIND(Kind, plural)                                                \
  struct Kind##Names {                                                                   \
    static void generate(GLsizei n, GLuint* names) { gl::Gen##plural(n, names); }        \
    static void remove(GLsizei n, const GLuint* names) { gl::Delete##plural(n, names); } \
  };
ROWSIM_GL_NAME_KIND(Buffer, Buffers)
ROWSIM_GL_NAME_KIND(VertexArray, VertexArrays)
ROWSIM_GL_NAME_KIND(Framebuffer, Framebuffers)
ROWSIM_GL_NAME_KIND(Renderbuffer, Renderbuffers)
ROWSIM_GL_NAME_KIND(Texture, Textures)
#undef ROWSIM_GL_NAME_KIND

template <typename Kind>
class GlName {
 public:
  GlName() { Kind::generate(1, &name_); }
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
      Kind::remove(1, &name_);
    }
  }

  GLuint name_ = 0;  // 0: moved from
};

using GlBuffer = GlName<BufferNames>;
using GlVertexArray = GlName<VertexArrayNames>;
using GlFramebuffer = GlName<FramebufferNames>;
using GlRenderbuffer = GlName<RenderbufferNames>;
using GlTexture = GlName<TextureNames>;

}  // namespace rowsim::render
