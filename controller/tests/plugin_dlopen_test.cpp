// Loads librowguide.so the way a host loads a plugin, with dlopen, and
// drives it only through the rowguide.h function pointers.
#include <dlfcn.h>

#include <string>
#include <vector>

#include "check.h"
#include "rowguide/rowguide.h"
#include "synthetic_scan.h"

#ifndef ROWGUIDE_PLUGIN_PATH
#error "ROWGUIDE_PLUGIN_PATH (the path of librowguide.so) must be defined by the build"
#endif

namespace {

using rowguide::testing::ScannerSetup;

// The rowguide.h entry points, looked up by name.
struct Plugin {
  void* handle = nullptr;
  uint32_t (*abi_version)(void) = nullptr;
  rg_controller* (*create)(const char*, char*, size_t) = nullptr;
  int (*step)(rg_controller*, const rg_scan*, rg_command*) = nullptr;
  void (*destroy)(rg_controller*) = nullptr;
  const char* (*config_help)(void) = nullptr;

  bool complete() const { return abi_version && create && step && destroy && config_help; }
};

template <typename Function>
void look_up(void* handle, const char* name, Function* function) {
  *function = reinterpret_cast<Function>(dlsym(handle, name));
}

Plugin load() {
  Plugin plugin;
  plugin.handle = dlopen(ROWGUIDE_PLUGIN_PATH, RTLD_NOW | RTLD_LOCAL);
  if (!plugin.handle) return plugin;
  look_up(plugin.handle, "rg_abi_version", &plugin.abi_version);
  look_up(plugin.handle, "rg_create", &plugin.create);
  look_up(plugin.handle, "rg_step", &plugin.step);
  look_up(plugin.handle, "rg_destroy", &plugin.destroy);
  look_up(plugin.handle, "rg_config_help", &plugin.config_help);
  return plugin;
}

std::vector<rg_sample> groove_face(double offset_m) {
  std::vector<rg_sample> out;
  for (const rowguide::Sample& s : rowguide::testing::scan_surface(
           rowguide::testing::with_groove(rowguide::testing::flat_soil(), offset_m, 0.060, 0.070),
           ScannerSetup{})) {
    out.push_back({s.t_s, s.angle_rad, s.range_m, s.valid ? 1 : 0});
  }
  return out;
}

void loads_and_finds_every_entry_point(check::Checker& t) {
  const Plugin plugin = load();
  CHECK(t, plugin.handle != nullptr);
  CHECK(t, plugin.complete());
  if (plugin.complete()) CHECK(t, plugin.abi_version() == RG_ABI_VERSION);
  if (plugin.handle) dlclose(plugin.handle);
}

void internals_are_not_exported(check::Checker& t) {
  const Plugin plugin = load();
  if (!plugin.handle) {
    CHECK(t, plugin.handle != nullptr);
    return;
  }
  // A C++ function of the library, by its mangled name: hidden.
  CHECK(t,
        dlsym(plugin.handle,
              "_ZN8rowguide12parse_configESt17basic_string_viewIcSt11char_traitsIcEE") == nullptr);
  dlclose(plugin.handle);
}

void tracks_a_step_through_the_plugin(check::Checker& t) {
  const Plugin plugin = load();
  if (!plugin.complete()) {
    CHECK(t, plugin.complete());
    return;
  }
  char error[256];
  rg_controller* c =
      plugin.create("mode=groove; moving_average=3; deadband_mm=10", error, sizeof error);
  CHECK(t, c != nullptr);
  if (c) {
    // Three faces at 0 mm, then the groove jumps 60 mm left: the voltage
    // ramps 1.2, 2.4, 3.6 V over three faces (0.06 V/mm x 20, 40, 60 mm).
    const double tolerance_v =
        0.06e3 * 0.5 * rowguide::testing::largest_sample_spacing_m(ScannerSetup{});
    rg_command out{};
    for (int face = 0; face < 3; ++face) {
      const auto samples = groove_face(0.0);
      const rg_scan scan{samples.data(), static_cast<uint32_t>(samples.size()),
                         static_cast<uint32_t>(face % 6), 0.0714 * (face + 1)};
      CHECK(t, plugin.step(c, &scan, &out) == RG_OK);
      CHECK(t, out.voltage_v == 0.0);
    }
    for (int k = 1; k <= 3; ++k) {
      const auto samples = groove_face(0.06);
      const rg_scan scan{samples.data(), static_cast<uint32_t>(samples.size()),
                         static_cast<uint32_t>((2 + k) % 6), 0.0714 * (3 + k)};
      CHECK(t, plugin.step(c, &scan, &out) == RG_OK);
      CHECK(t, out.target_found == 1);
      CHECK_NEAR(t, out.voltage_v, 1.2 * k, tolerance_v);
    }
    plugin.destroy(c);
  }
  CHECK(t, plugin.create("moving_average=10", error, sizeof error) == nullptr);
  CHECK(t, std::string(error).find("moving_average") != std::string::npos);
  CHECK(t, std::string(plugin.config_help()).find("lost_target") != std::string::npos);
  dlclose(plugin.handle);
}

}  // namespace

int main() {
  check::Suite suite;
  suite.run("loads and finds every entry point", loads_and_finds_every_entry_point);
  suite.run("internals are not exported", internals_are_not_exported);
  suite.run("tracks a step through the plugin", tracks_a_step_through_the_plugin);
  return suite.finish();
}
