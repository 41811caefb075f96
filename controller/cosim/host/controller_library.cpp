#include "controller_library.h"

#include <dlfcn.h>

namespace rowguide::host {
namespace {

template <typename F>
bool find_symbol(void* handle, const char* symbol, F* function) {
  void* address = dlsym(handle, symbol);
  *function = reinterpret_cast<F>(address);
  return address != nullptr;
}

}  // namespace

ControllerLibrary::ControllerLibrary(const std::string& path) {
  if (path.empty()) {
    name_ = "built-in rowguide";
    create_ = rg_create;
    step_ = rg_step;
    destroy_ = rg_destroy;
    return;
  }
  name_ = path;
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* why = dlerror();
    error_ = "cannot load the controller plugin " + path + ": " + (why ? why : "dlopen failed");
    return;
  }
  uint32_t (*abi_version)(void) = nullptr;
  const char* missing = !find_symbol(handle_, "rg_abi_version", &abi_version) ? "rg_abi_version"
                        : !find_symbol(handle_, "rg_create", &create_)        ? "rg_create"
                        : !find_symbol(handle_, "rg_step", &step_)            ? "rg_step"
                        : !find_symbol(handle_, "rg_destroy", &destroy_)      ? "rg_destroy"
                                                                              : nullptr;
  if (missing != nullptr) {
    error_ = path + ": the controller plugin lacks the rowguide.h symbol '" + missing + "'";
    return;
  }
  const uint32_t version = abi_version();
  if (version != RG_ABI_VERSION) {
    error_ = path + ": controller ABI version " + std::to_string(version) + ", expected " +
             std::to_string(RG_ABI_VERSION);
  }
}

ControllerLibrary::~ControllerLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

}  // namespace rowguide::host
