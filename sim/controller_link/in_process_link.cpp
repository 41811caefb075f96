#include "sim/controller_link/in_process_link.hpp"

namespace rowsim::controller_link {

InProcessLink::InProcessLink(LinkSettings settings, const std::filesystem::path& library,
                             const std::string& config)
    : ControllerLink(std::move(settings)), library_(library), plugin_(library, config) {}

rg_command InProcessLink::exchange(const rg_scan& scan, std::uint64_t) {
  return plugin_.step(scan);
}

nlohmann::json InProcessLink::identity() const {
  return {{"transport", "in-process"},
          {"library", library_.empty() ? std::string("built-in rowguide") : library_.string()},
          {"name", plugin_.name()},
          {"abi_version", RG_ABI_VERSION}};
}

}  // namespace rowsim::controller_link
