// The rowguide.h functions rowguide-host drives: the built-in rowguide, or
// those of an ABI v1 plugin library loaded with dlopen.
#ifndef ROWGUIDE_HOST_CONTROLLER_LIBRARY_H
#define ROWGUIDE_HOST_CONTROLLER_LIBRARY_H

#include <cstdint>
#include <string>

#include "rowguide/rowguide.h"

namespace rowguide::host {

class ControllerLibrary {
 public:
  // The built-in rowguide when `path` is empty, else the plugin at `path`.
  // Never throws: a library that cannot be used is reported by error().
  explicit ControllerLibrary(const std::string& path);
  ~ControllerLibrary();
  ControllerLibrary(const ControllerLibrary&) = delete;
  ControllerLibrary& operator=(const ControllerLibrary&) = delete;

  // Empty when the functions are usable; else why not (missing file or
  // symbol, another ABI version), naming the library.
  const std::string& error() const { return error_; }
  // "built-in rowguide" or the path.
  const std::string& name() const { return name_; }

  rg_controller* create(const char* config, char* error, size_t error_len) const {
    return create_(config, error, error_len);
  }
  int step(rg_controller* c, const rg_scan* scan, rg_command* out) const {
    return step_(c, scan, out);
  }
  void destroy(rg_controller* c) const { destroy_(c); }

 private:
  void* handle_ = nullptr;  // dlopen handle; null for the built-in
  rg_controller* (*create_)(const char*, char*, size_t) = nullptr;
  int (*step_)(rg_controller*, const rg_scan*, rg_command*) = nullptr;
  void (*destroy_)(rg_controller*) = nullptr;
  std::string name_;
  std::string error_;
};

}  // namespace rowguide::host

#endif  // ROWGUIDE_HOST_CONTROLLER_LIBRARY_H
