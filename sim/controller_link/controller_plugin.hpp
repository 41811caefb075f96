#pragma once
// The simulator's only door to a controller: the rowguide.h plugin ABI. The
// built-in rowguide is linked in; any other library implementing the ABI is
// loaded with dlopen. Either way every call goes through the same table of
// rowguide.h functions.

#include <filesystem>
#include <string>

#include "rowguide/rowguide.h"

namespace rowsim::controller_link {

class ControllerPlugin {
 public:
  // The built-in rowguide (library empty) or the plugin at `library`.
  // Throws InputError naming the library when it cannot be loaded, lacks a
  // symbol, has another ABI version, or refuses the configuration.
  ControllerPlugin(const std::filesystem::path& library, const std::string& config);
  ~ControllerPlugin();
  ControllerPlugin(const ControllerPlugin&) = delete;
  ControllerPlugin& operator=(const ControllerPlugin&) = delete;

  // One face's scan in, the valve command out. Throws std::runtime_error
  // if the controller reports a failure.
  rg_command step(const rg_scan& scan);

  const std::string& name() const { return name_; }

 private:
  struct Api {
    uint32_t (*abi_version)(void);
    rg_controller* (*create)(const char*, char*, size_t);
    int (*step)(rg_controller*, const rg_scan*, rg_command*);
    void (*destroy)(rg_controller*);
  };
  Api api_{};
  void* handle_ = nullptr;  // dlopen handle; null for the built-in
  rg_controller* controller_ = nullptr;
  std::string name_;
};

}  // namespace rowsim::controller_link
