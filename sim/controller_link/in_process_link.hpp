#pragma once
// The controller library inside rowsim's own process, the fastest path:
// the built-in rowguide, or a rowguide.h plugin loaded with dlopen. A plugin
// that crashes, hangs or exits takes rowsim with it; `isolate:` is the same
// library behind a process boundary.

#include <filesystem>
#include <string>

#include "sim/controller_link/controller_link.hpp"
#include "sim/controller_link/controller_plugin.hpp"

namespace rowsim::controller_link {

class InProcessLink : public ControllerLink {
 public:
  // `library` empty: the built-in rowguide. Throws InputError (see ControllerPlugin).
  InProcessLink(LinkSettings settings, const std::filesystem::path& library,
                const std::string& config);

 protected:
  rg_command exchange(const rg_scan& scan, std::uint64_t face) override;
  void goodbye(std::uint64_t) override {}
  nlohmann::json identity() const override;

 private:
  std::filesystem::path library_;
  ControllerPlugin plugin_;
};

}  // namespace rowsim::controller_link
