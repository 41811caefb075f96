// The OpenGL and OSMesa entry points rowsim's renderer calls, as pointers
// resolved from Mesa's libOSMesa when the first context is made
// (loadOsMesa). rowsim does not link OSMesa: its LLVM and some twenty
// libraries would load at every start of every command, and only
// `--render` draws (docs/performance.md, "Start-up"). Call gl::Clear(...)
// where GL's C API says glClear(...). Every pointer is taken from
// libOSMesa itself, never from a libGL (GLVND) that may also be loaded: a
// libGL's entry points have no current context, and the image would come
// out black.
#pragma once

// GL_GLEXT_PROTOTYPES declares the GL 2.0+ functions, so that each
// pointer's type is the function's own (decltype; nothing is linked).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// osmesa.h includes GL/gl.h, which includes GL/glext.h.

// Every GL function the renderer calls, without its "gl" prefix.
#define ROWSIM_GL_ENTRY_POINTS(X)   \
  X(ActiveTexture)                  \
  X(AttachShader)                   \
  X(BindBuffer)                     \
  X(BindFramebuffer)                \
  X(BindRenderbuffer)               \
  X(BindTexture)                    \
  X(BindVertexArray)                \
  X(BlitFramebuffer)                \
  X(BufferData)                     \
  X(CheckFramebufferStatus)         \
  X(Clear)                          \
  X(ClearColor)                     \
  X(CompileShader)                  \
  X(CreateProgram)                  \
  X(CreateShader)                   \
  X(DeleteBuffers)                  \
  X(DeleteFramebuffers)             \
  X(DeleteProgram)                  \
  X(DeleteRenderbuffers)            \
  X(DeleteShader)                   \
  X(DeleteTextures)                 \
  X(DeleteVertexArrays)             \
  X(Disable)                        \
  X(DrawArrays)                     \
  X(DrawElements)                   \
  X(Enable)                         \
  X(EnableVertexAttribArray)        \
  X(Finish)                         \
  X(FramebufferRenderbuffer)        \
  X(FramebufferTexture2D)           \
  X(GenBuffers)                     \
  X(GenFramebuffers)                \
  X(GenRenderbuffers)               \
  X(GenTextures)                    \
  X(GenVertexArrays)                \
  X(GetError)                       \
  X(GetFloatv)                      \
  X(GetIntegerv)                    \
  X(GetProgramInfoLog)              \
  X(GetProgramiv)                   \
  X(GetShaderInfoLog)               \
  X(GetShaderiv)                    \
  X(GetUniformLocation)             \
  X(LineWidth)                      \
  X(LinkProgram)                    \
  X(PixelStorei)                    \
  X(ReadPixels)                     \
  X(RenderbufferStorage)            \
  X(RenderbufferStorageMultisample) \
  X(ShaderSource)                   \
  X(TexImage2D)                     \
  X(TexParameteri)                  \
  X(Uniform1f)                      \
  X(Uniform1i)                      \
  X(Uniform2f)                      \
  X(Uniform3f)                      \
  X(UniformMatrix4fv)               \
  X(UseProgram)                     \
  X(VertexAttribPointer)            \
  X(Viewport)

// Every OSMesa function the renderer calls, without its "OSMesa" prefix.
#define ROWSIM_OSMESA_ENTRY_POINTS(X) \
  X(CreateContextAttribs)             \
  X(DestroyContext)                   \
  X(MakeCurrent)

namespace rowsim::render {

namespace gl {
#define ROWSIM_GL_POINTER(name) extern decltype(&::gl##name) name;
ROWSIM_GL_ENTRY_POINTS(ROWSIM_GL_POINTER)
#undef ROWSIM_GL_POINTER
}  // namespace gl

namespace osmesa {
#define ROWSIM_OSMESA_POINTER(name) extern decltype(&::OSMesa##name) name;
ROWSIM_OSMESA_ENTRY_POINTS(ROWSIM_OSMESA_POINTER)
#undef ROWSIM_OSMESA_POINTER
}  // namespace osmesa

// Opens libOSMesa and resolves every pointer above, once per process
// (later calls return at once; safe from any thread). Throws
// std::runtime_error naming the library and what is missing when it cannot:
// a machine without Debian's libosmesa6 still runs everything but
// `--render`.
void loadOsMesa();

}  // namespace rowsim::render
