// The plugin ABI, linked statically: argument checks, configuration errors
// and their truncation, and that it drives the controller.
#include <cstring>
#include <string>
#include <vector>

#include "check.h"
#include "rowguide/rowguide.h"
#include "synthetic_scan.h"

namespace {

using rowguide::testing::ScannerSetup;

// Detection tolerance (m), as in target_detection_test: half the largest
// sample spacing of the default scanner.
const double kCentreTolerance_m = 0.5 * rowguide::testing::largest_sample_spacing_m(ScannerSetup{});

std::vector<rg_sample> to_abi(const std::vector<rowguide::Sample>& samples) {
  std::vector<rg_sample> out;
  for (const rowguide::Sample& s : samples) {
    out.push_back({s.t_s, s.angle_rad, s.range_m, s.valid ? 1 : 0});
  }
  return out;
}

std::vector<rg_sample> groove_face(double offset_m) {
  return to_abi(rowguide::testing::scan_surface(
      rowguide::testing::with_groove(rowguide::testing::flat_soil(), offset_m, 0.060, 0.070),
      ScannerSetup{}));
}

rg_scan scan_of(const std::vector<rg_sample>& samples) {
  return {samples.data(), static_cast<uint32_t>(samples.size()), 0u, 0.0714};
}

std::string create_error(const char* config) {
  char error[512];
  std::memset(error, 'x', sizeof error);
  rg_controller* c = rg_create(config, error, sizeof error);
  rg_destroy(c);
  return c ? std::string("(created)") : std::string(error);
}

void version_is_one(check::Checker& t) {
  CHECK(t, rg_abi_version() == 1u);
  CHECK(t, rg_abi_version() == RG_ABI_VERSION);
}

void defaults_from_null_and_empty(check::Checker& t) {
  char error[64] = "stale";
  rg_controller* from_null = rg_create(nullptr, error, sizeof error);
  CHECK(t, from_null != nullptr);
  CHECK(t, error[0] == '\0');  // success clears the message
  rg_controller* from_empty = rg_create("", nullptr, 0);
  CHECK(t, from_empty != nullptr);
  rg_destroy(from_null);
  rg_destroy(from_empty);
  rg_destroy(nullptr);  // allowed
}

void bad_configs_are_refused_naming_the_key(check::Checker& t) {
  CHECK(t, create_error("moving_average=0").find("moving_average = 0") != std::string::npos);
  CHECK(t, create_error("mode=ridge").find("mode") != std::string::npos);
  CHECK(t, create_error("deadband=10").find("unknown key 'deadband'") != std::string::npos);
  CHECK(t, create_error("gain_v_per_mm=1.5").find("gain_v_per_mm") != std::string::npos);
  CHECK(t, create_error("v_min_v=9").find("v_min_v") != std::string::npos);
}

void error_message_is_truncated_safely(check::Checker& t) {
  char error[8];
  std::memset(error, 'x', sizeof error);
  CHECK(t, rg_create("speed=3", error, sizeof error) == nullptr);
  CHECK(t, std::memchr(error, '\0', sizeof error) == error + 7);  // 7 characters and the NUL
  CHECK(t, std::string(error) == "unknown");
  char one[1] = {'x'};
  CHECK(t, rg_create("speed=3", one, 1) == nullptr);
  CHECK(t, one[0] == '\0');
  CHECK(t, rg_create("speed=3", nullptr, 100) == nullptr);  // no buffer: just NULL
}

void bad_arguments_are_refused(check::Checker& t) {
  rg_controller* c = rg_create(nullptr, nullptr, 0);
  const auto samples = groove_face(0.0);
  const rg_scan scan = scan_of(samples);
  rg_command out{5.0, 1.0, 1};
  CHECK(t, rg_step(nullptr, &scan, &out) == RG_ERROR_ARGUMENT);
  CHECK(t, out.voltage_v == 0.0 && out.target_found == 0);  // the safe command
  CHECK(t, rg_step(c, nullptr, &out) == RG_ERROR_ARGUMENT);
  CHECK(t, rg_step(c, &scan, nullptr) == RG_ERROR_ARGUMENT);
  const rg_scan missing = {nullptr, 10u, 0u, 0.0};
  CHECK(t, rg_step(c, &missing, &out) == RG_ERROR_ARGUMENT);
  const rg_scan empty = {nullptr, 0u, 0u, 0.0};
  CHECK(t, rg_step(c, &empty, &out) == RG_OK);  // an empty face is a lost target
  CHECK(t, out.target_found == 0 && out.voltage_v == 0.0 && out.target_y_m == 0.0);
  rg_destroy(c);
}

void steps_drive_toward_the_groove(check::Checker& t) {
  rg_controller* c = rg_create("mode=groove;moving_average=1", nullptr, 0);
  CHECK(t, c != nullptr);
  if (!c) return;
  const auto samples = groove_face(0.05);
  const rg_scan scan = scan_of(samples);
  rg_command out{};
  CHECK(t, rg_step(c, &scan, &out) == RG_OK);
  CHECK(t, out.target_found == 1);
  CHECK_NEAR(t, out.target_y_m, 0.05, kCentreTolerance_m);
  CHECK_NEAR(t, out.voltage_v, 3.0, 0.06e3 * kCentreTolerance_m);  // 0.06 V/mm x 50 mm
  rg_destroy(c);
}

void help_documents_the_keys(check::Checker& t) {
  const std::string help = rg_config_help();
  for (const char* key :
       {"mode", "mount_height_m", "deadband_mm", "moving_average", "gain_v_per_mm", "v_min_v",
        "v_max_v", "window_mm", "threshold_mm", "min_width_mm", "max_width_mm", "max_gap_mm",
        "min_points", "lost_target"}) {
    CHECK(t, help.find(key) != std::string::npos);
  }
  CHECK(t, rg_config_help() == rg_config_help());  // one static text
}

}  // namespace

int main() {
  check::Suite suite;
  suite.run("version is 1", version_is_one);
  suite.run("defaults from NULL and empty", defaults_from_null_and_empty);
  suite.run("bad configs are refused naming the key", bad_configs_are_refused_naming_the_key);
  suite.run("error message is truncated safely", error_message_is_truncated_safely);
  suite.run("bad arguments are refused", bad_arguments_are_refused);
  suite.run("steps drive toward the groove", steps_drive_toward_the_groove);
  suite.run("help documents the keys", help_documents_the_keys);
  return suite.finish();
}
