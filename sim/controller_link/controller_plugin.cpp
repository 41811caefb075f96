#include "sim/controller_link/controller_plugin.hpp"

#include <dlfcn.h>

#include <stdexcept>

#include "sim/core/input_error.hpp"

namespace rowsim::controller_link {
namespace {

template <typename F>
F symbol(void* handle, const char* name, const std::filesystem::path& library) {
  void* address = dlsym(handle, name);
  if (address == nullptr) {
    throw InputError(library,
                     std::string("controller plugin lacks the rowguide.h symbol '") + name + "'");
  }
  return reinterpret_cast<F>(address);
}

}  // namespace

ControllerPlugin::ControllerPlugin(const std::filesystem::path& library,
                                   const std::string& config) {
  if (library.empty()) {
    api_ = {rg_abi_version, rg_create, rg_step, rg_destroy};
    name_ = "rowguide (built-in)";
  } else {
    if (!std::filesystem::exists(library)) {
      throw InputError(library, "controller plugin not found");
    }
    handle_ = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle_ == nullptr) {
      const char* why = dlerror();
      throw InputError(library, std::string("cannot load the controller plugin: ") +
                                    (why ? why : "unknown dlopen error"));
    }
    try {
      api_.abi_version = symbol<decltype(api_.abi_version)>(handle_, "rg_abi_version", library);
      api_.create = symbol<decltype(api_.create)>(handle_, "rg_create", library);
      api_.step = symbol<decltype(api_.step)>(handle_, "rg_step", library);
      api_.destroy = symbol<decltype(api_.destroy)>(handle_, "rg_destroy", library);
    } catch (...) {
      dlclose(handle_);
      throw;
    }
    name_ = library.string();
  }
  const uint32_t version = api_.abi_version();
  if (version != RG_ABI_VERSION) {
    if (handle_) dlclose(handle_);
    throw InputError(library.empty() ? std::filesystem::path("rowguide") : library,
                     "controller ABI version " + std::to_string(version) + ", expected " +
                         std::to_string(RG_ABI_VERSION));
  }
  char error[512] = {0};
  controller_ = api_.create(config.c_str(), error, sizeof error);
  if (controller_ == nullptr) {
    if (handle_) dlclose(handle_);
    throw InputError(library.empty() ? std::filesystem::path("controller") : library,
                     "the controller refused its configuration '" + config + "': " + error);
  }
}

ControllerPlugin::~ControllerPlugin() {
  if (controller_) api_.destroy(controller_);
  if (handle_) dlclose(handle_);
}

rg_command ControllerPlugin::step(const rg_scan& scan) {
  rg_command command{};
  const int status = api_.step(controller_, &scan, &command);
  if (status != 0) {
    throw std::runtime_error(name_ + ": rg_step failed with status " + std::to_string(status));
  }
  return command;
}

}  // namespace rowsim::controller_link
