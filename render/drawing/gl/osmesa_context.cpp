#include "render/drawing/gl/osmesa_context.hpp"

#include <stdexcept>
#include <string>

namespace rowsim::render {

OsMesaContext::OsMesaContext() {
  loadOsMesa();
  // Core profile 3.3: all drawing goes through this library's shaders, and
  // core keeps deprecated fixed-function state out. Mesa returns its newest
  // core version (4.5 with Mesa 22). No depth buffer here: the framebuffer
  // objects carry their own.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  context_ = osmesa::CreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error(
        "OSMesaCreateContextAttribs failed to create an OpenGL 3.3 core context (is "
        "libosmesa6 from Mesa 11.2 or newer installed?)");
  }
  try {
    makeCurrent();
  } catch (...) {
    osmesa::DestroyContext(context_);
    throw;
  }
}

OsMesaContext::~OsMesaContext() { osmesa::DestroyContext(context_); }

void OsMesaContext::makeCurrent() {
  if (!osmesa::MakeCurrent(context_, default_buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    throw std::runtime_error("OSMesaMakeCurrent failed to bind the OpenGL context");
  }
}

}  // namespace rowsim::render
