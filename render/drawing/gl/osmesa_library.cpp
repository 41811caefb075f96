// Resolves the renderer's GL and OSMesa entry points from libOSMesa
// (gl_headers.hpp), on the first context a process makes.
#include <dlfcn.h>

#include <mutex>
#include <stdexcept>
#include <string>

#include "render/drawing/gl/gl_headers.hpp"

// ROWSIM_OSMESA_SONAME: the library's soname, "libOSMesa.so.8" with Debian
// 12's libosmesa6, read from the installed library by CMake.
#ifndef ROWSIM_OSMESA_SONAME
#error "ROWSIM_OSMESA_SONAME must name libOSMesa's soname"
#endif

namespace rowsim::render {

namespace gl {
#define ROWSIM_GL_DEFINE(name) decltype(&::gl##name) name = nullptr;
ROWSIM_GL_ENTRY_POINTS(ROWSIM_GL_DEFINE)
#undef ROWSIM_GL_DEFINE
}  // namespace gl

namespace osmesa {
#define ROWSIM_OSMESA_DEFINE(name) decltype(&::OSMesa##name) name = nullptr;
ROWSIM_OSMESA_ENTRY_POINTS(ROWSIM_OSMESA_DEFINE)
#undef ROWSIM_OSMESA_DEFINE
}  // namespace osmesa

namespace {

constexpr const char* kLibrary = ROWSIM_OSMESA_SONAME;

template <typename Pointer>
void resolve(void* library, const char* symbol, Pointer& pointer) {
  void* address = dlsym(library, symbol);
  if (address == nullptr) {
    throw std::runtime_error(std::string("rendering: ") + kLibrary + " has no " + symbol +
                             " (Mesa 11.2 or newer is needed: Debian's libosmesa6)");
  }
  pointer = reinterpret_cast<Pointer>(address);
}

void openAndResolve() {
  // RTLD_LOCAL: the symbols are taken from this handle only, so a libGL
  // loaded by anything else never answers for them. The library stays
  // loaded for the process's life (contexts may be made again).
  void* library = dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = dlerror();
    throw std::runtime_error(
        std::string("rendering needs Mesa's OSMesa library (") + kLibrary +
        ", Debian package libosmesa6): " + (why != nullptr ? why : "not found"));
  }
#define ROWSIM_GL_RESOLVE(name) resolve(library, "gl" #name, gl::name);
  ROWSIM_GL_ENTRY_POINTS(ROWSIM_GL_RESOLVE)
#undef ROWSIM_GL_RESOLVE
#define ROWSIM_OSMESA_RESOLVE(name) resolve(library, "OSMesa" #name, osmesa::name);
  ROWSIM_OSMESA_ENTRY_POINTS(ROWSIM_OSMESA_RESOLVE)
#undef ROWSIM_OSMESA_RESOLVE
}

}  // namespace

void loadOsMesa() {
  // A failed load is retried by the next caller (call_once's exception rule),
  // and says the same again.
  static std::once_flag loaded;
  std::call_once(loaded, openAndResolve);
}

}  // namespace rowsim::render
