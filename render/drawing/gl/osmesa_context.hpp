// An OSMesa (software, llvmpipe) OpenGL context that is not tied to any
// window. It draws nothing itself: callers render into framebuffer objects.
#pragma once

#include <array>
#include <cstdint>

#include "render/drawing/gl/gl_headers.hpp"

namespace rowsim::render {

class OsMesaContext {
 public:
  // Creates an OpenGL 3.3+ core-profile context, loading libOSMesa first if
  // no context was made before (loadOsMesa). Throws std::runtime_error if
  // the library is missing or cannot create or bind one.
  OsMesaContext();
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Makes this the calling thread's current context. Every GL call of an
  // owner goes after this, so several contexts can share a thread.
  void makeCurrent();

 private:
  OSMesaContext context_ = nullptr;
  // OSMesa binds a context to a client colour buffer. All drawing goes to
  // framebuffer objects, so this one is a single RGBA pixel.
  std::array<std::uint8_t, 4> default_buffer_{};
};

}  // namespace rowsim::render
