#include "sim/controller_link/controller_factory.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "rowguide/cosim_protocol.h"
#include "sim/controller_link/controller_fault.hpp"
#include "sim/controller_link/controller_spec.hpp"
#include "sim/controller_link/in_process_link.hpp"
#include "sim/controller_link/wire_link.hpp"
#include "sim/core/input_error.hpp"
#include "sim/core/units.hpp"
#include "sim/os/interrupt.hpp"
#include "sim/process/child_process.hpp"
#include "sim/process/shell_words.hpp"
#include "sim/process/tcp_connection.hpp"

#ifndef ROWGUIDE_HOST_PATH
#error "ROWGUIDE_HOST_PATH must be defined by the build"
#endif

namespace rowsim::controller_link {
namespace {

double facePeriod_s(const scenario::SensorParams& sensor) {
  return 60.0 / sensor.mirror_rpm / sensor.mirror_faces;
}

rowguide::cosim::Hello hello(const scenario::Scenario& s, const std::string& config) {
  rowguide::cosim::Hello h;
  h.mirror_faces = static_cast<std::uint32_t>(s.sensor.mirror_faces);
  h.mirror_speed_rad_s = rpmToRadPerS(s.sensor.mirror_rpm);
  h.mirror_inradius_m = mmToM(s.sensor.mirror_inradius_mm);
  h.face_period_s = facePeriod_s(s.sensor);
  h.sample_rate_hz = s.sensor.sample_rate_hz;
  h.scan_half_angle_rad = degToRad(s.sensor.scan_half_angle_deg);
  h.range_min_m = mmToM(s.sensor.range_min_mm);
  h.range_max_m = mmToM(s.sensor.range_max_mm);
  h.mount_height_m = mmToM(s.sensor.mount_height_mm);
  h.reply_timeout_s = s.controller.reply_timeout_s;
  h.config = config;
  return h;
}

std::string where(const scenario::Scenario& s) {
  return s.source.empty() ? std::string("scenario") : s.source.string();
}

std::filesystem::path pluginPath(const scenario::Scenario& s) {
  return s.controller.library.empty() ? std::filesystem::path() : s.resolve(s.controller.library);
}

// rowguide-host next to the running rowsim (a build or an install tree),
// else where this build put it.
std::filesystem::path rowguideHost() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error && std::filesystem::exists(self.parent_path() / "rowguide-host")) {
    return self.parent_path() / "rowguide-host";
  }
  const std::filesystem::path built(ROWGUIDE_HOST_PATH);
  if (std::filesystem::exists(built)) return built;
  throw InputError(std::string("controller.transport isolate"),
                   "rowguide-host is neither next to rowsim nor at " + built.string() +
                       "; build it: cmake --build build --target rowguide-host");
}

std::unique_ptr<ByteStream> startChild(const std::vector<std::string>& argv,
                                       const std::string& name, const std::string& stderr_prefix) {
  try {
    return std::make_unique<ChildProcess>(argv, stderr_prefix);
  } catch (const std::runtime_error& e) {
    throw InputError("controller '" + name + "'", e.what());
  }
}

}  // namespace

LinkSettings linkSettings(const scenario::Scenario& s) {
  LinkSettings settings;
  settings.name = controllerName(s.controller);
  settings.face_period_s = facePeriod_s(s.sensor);
  settings.reply_timeout_s = s.controller.reply_timeout_s;
  settings.startup_timeout_s = s.controller.startup_timeout_s;
  settings.realtime = s.sim.realtime;
  return settings;
}

std::unique_ptr<ControllerLink> makeControllerLink(const scenario::Scenario& s,
                                                   const std::string& config) {
  const LinkSettings settings = linkSettings(s);
  const scenario::ControllerParams& c = s.controller;
  if (c.transport == "in-process") {
    return std::make_unique<InProcessLink>(settings, pluginPath(s), config);
  }
  nlohmann::json identity{{"transport", c.transport}};
  std::unique_ptr<ByteStream> stream;
  if (c.transport == "isolate") {
    const std::filesystem::path library = pluginPath(s);
    if (!library.empty() && !std::filesystem::exists(library)) {
      throw InputError(library, "controller plugin not found");
    }
    const std::filesystem::path host = rowguideHost();
    std::vector<std::string> argv{host.string()};
    if (!library.empty()) argv.push_back(library.string());
    stream = startChild(argv, settings.name, "[rowguide-host] ");
    identity["library"] = library.empty() ? std::string("built-in rowguide") : library.string();
    identity["host"] = host.string();
  } else if (c.transport == "exec") {
    std::vector<std::string> argv;
    try {
      argv = splitShellWords(c.command);
    } catch (const std::invalid_argument& e) {
      throw InputError(where(s), std::string("controller.command: ") + e.what());
    }
    if (argv.empty()) {
      throw InputError(where(s),
                       "controller.transport 'exec' needs controller.command, the "
                       "controller's command line");
    }
    stream = startChild(argv, settings.name, "[controller] ");
    identity["command"] = c.command;
    identity["argv"] = argv;
  } else if (c.transport == "connect") {
    HostPort address;
    try {
      address = parseHostPort(c.address);
    } catch (const std::invalid_argument& e) {
      throw InputError(where(s), std::string("controller.address: ") + e.what());
    }
    const Deadline deadline = std::chrono::steady_clock::now() +
                              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(c.startup_timeout_s));
    try {
      stream = std::make_unique<TcpConnection>(address, deadline);
    } catch (const Interrupted&) {
      throw;
    } catch (const std::runtime_error& e) {
      throw ControllerFault(settings.name, "while connecting", e.what());
    }
    identity["address"] = c.address;
  } else {
    throw InputError(where(s), "controller.transport: unknown transport '" + c.transport + "'");
  }
  return std::make_unique<WireLink>(settings, std::move(stream), hello(s, config), identity);
}

}  // namespace rowsim::controller_link
