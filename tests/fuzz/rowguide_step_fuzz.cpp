// Fuzz target: rg_step fed arbitrary faces (controller/include/rowguide/
// rowguide.h): any sample count, NaN and infinite samples, unsorted times,
// any angle. The input's first byte picks a configuration; then each face
// is a little-endian uint16 sample count followed by that many raw
// rg_sample records (t_s, angle_rad, range_m as doubles, valid as int32),
// cut short where the input ends. Every command must keep rowguide.h's
// promises.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "rowguide/rowguide.h"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

struct Setting {
  const char* config;
  double v_min_v, v_max_v;  // voltage magnitude outside the dead band [V]
  double window_mm;         // largest |target_y_m| accepted [mm]
  bool hold;                // lost_target=hold
};

// The defaults of both modes and the extremes of every key's range.
constexpr Setting kSettings[] = {
    {"", 1.0, 8.0, 180, false},
    {"mode=groove", 1.0, 8.0, 180, false},
    {"lost_target=hold;moving_average=9;deadband_mm=0", 1.0, 8.0, 180, true},
    {"mode=groove;threshold_mm=1;min_points=1;min_width_mm=0;max_width_mm=750;max_gap_mm=200;"
     "window_mm=500;mount_height_m=0.25",
     1.0, 8.0, 500, false},
    {"threshold_mm=100;min_points=100;max_gap_mm=0;window_mm=0.001;mount_height_m=0.75;"
     "moving_average=1;deadband_mm=100;gain_v_per_mm=1;v_min_v=12;v_max_v=12;lost_target=hold",
     12.0, 12.0, 0.001, true},
    {"gain_v_per_mm=1e-300;v_min_v=0;v_max_v=1e-300;min_width_mm=500;max_width_mm=500", 0.0, 1e-300,
     180, false},
};
constexpr std::size_t kSettingCount = sizeof kSettings / sizeof kSettings[0];

constexpr std::size_t kSampleBytes = 3 * sizeof(double) + sizeof(std::int32_t);

rg_sample readSample(const std::uint8_t* bytes) {
  rg_sample sample;
  std::memcpy(&sample.t_s, bytes, sizeof(double));
  std::memcpy(&sample.angle_rad, bytes + 8, sizeof(double));
  std::memcpy(&sample.range_m, bytes + 16, sizeof(double));
  std::memcpy(&sample.valid, bytes + 24, sizeof(std::int32_t));
  return sample;
}

void requirePromises(const rg_command& command, const Setting& setting, double previous_v) {
  FUZZ_REQUIRE(command.target_found == 0 || command.target_found == 1);
  FUZZ_REQUIRE(std::isfinite(command.voltage_v) && std::isfinite(command.target_y_m));
  FUZZ_REQUIRE(std::abs(command.voltage_v) <= setting.v_max_v);
  if (command.target_found) {
    // As rowguide compares, in metres.
    FUZZ_REQUIRE(std::abs(command.target_y_m) <= setting.window_mm * 1e-3);
    FUZZ_REQUIRE(command.voltage_v == 0.0 || std::abs(command.voltage_v) >= setting.v_min_v);
  } else {
    FUZZ_REQUIRE(command.target_y_m == 0.0);
    FUZZ_REQUIRE(command.voltage_v == (setting.hold ? previous_v : 0.0));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const Setting& setting = kSettings[data[0] % kSettingCount];
  char error[256];
  rg_controller* controller = rg_create(setting.config, error, sizeof error);
  if (controller == nullptr) {
    std::fprintf(stderr, "rowguide_step_fuzz: '%s' refused: %s\n", setting.config, error);
    std::abort();
  }

  std::size_t at = 1;
  double previous_v = 0.0;
  std::vector<rg_sample> samples;
  for (std::uint32_t face = 0; at + 2 <= size; ++face) {
    const std::size_t wanted = data[at] | static_cast<std::size_t>(data[at + 1]) << 8;
    at += 2;
    const std::size_t count = std::min(wanted, (size - at) / kSampleBytes);
    samples.resize(count);
    for (std::size_t i = 0; i < count; ++i, at += kSampleBytes) samples[i] = readSample(data + at);
    const rg_scan scan{samples.data(), static_cast<std::uint32_t>(count), face % 6, 0.0};
    rg_command command;
    FUZZ_REQUIRE(rg_step(controller, &scan, &command) == RG_OK);
    requirePromises(command, setting, previous_v);
    previous_v = command.voltage_v;
  }
  rg_destroy(controller);
  return 0;
}
