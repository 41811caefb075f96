// Steps 4 and 5: dead band, proportional law, clamps, sign.
#include "valve_command.h"

#include "check.h"
#include "config.h"

namespace rowguide {
namespace {

constexpr double kMm = 1e-3;           // m per mm
constexpr double kRounding_v = 1e-12;  // gain x error in double precision

void inside_the_dead_band_no_voltage(check::Checker& t) {
  const Config config;  // D = 10 mm
  for (double error_mm : {0.0, 3.0, -7.5, 9.99, -9.99}) {
    CHECK(t, valve_voltage_v(error_mm * kMm, config) == 0.0);
  }
}

void just_outside_the_dead_band_the_minimum(check::Checker& t) {
  // 0.06 V/mm x 10.5 mm = 0.63 V is below the valve's linear range: 1 V.
  const Config config;
  CHECK_NEAR(t, valve_voltage_v(10.5 * kMm, config), 1.0, kRounding_v);
  CHECK_NEAR(t, valve_voltage_v(-10.5 * kMm, config), -1.0, kRounding_v);
}

void proportional_in_the_linear_range(check::Checker& t) {
  const Config config;
  CHECK_NEAR(t, valve_voltage_v(20.0 * kMm, config), 1.2, kRounding_v);
  CHECK_NEAR(t, valve_voltage_v(60.0 * kMm, config), 3.6, kRounding_v);
  CHECK_NEAR(t, valve_voltage_v(-100.0 * kMm, config), -6.0, kRounding_v);
}

void large_errors_clamped_to_the_maximum(check::Checker& t) {
  // 8 V is reached at 8 / 0.06 = 133 mm.
  const Config config;
  CHECK_NEAR(t, valve_voltage_v(140.0 * kMm, config), 8.0, kRounding_v);
  CHECK_NEAR(t, valve_voltage_v(-180.0 * kMm, config), -8.0, kRounding_v);
}

void sign_drives_toward_the_target(check::Checker& t) {
  // Target on the left (+y) -> positive voltage -> implement moves left.
  const Config config;
  CHECK(t, valve_voltage_v(50.0 * kMm, config) > 0.0);
  CHECK(t, valve_voltage_v(-50.0 * kMm, config) < 0.0);
}

void zero_dead_band_and_other_limits(check::Checker& t) {
  Config config;
  config.deadband_mm = 0.0;
  config.v_min_v = 0.5;
  config.v_max_v = 5.0;
  config.gain_v_per_mm = 0.1;
  CHECK(t, valve_voltage_v(0.0, config) == 0.0);  // |0| <= 0: still inside
  CHECK_NEAR(t, valve_voltage_v(1.0 * kMm, config), 0.5, kRounding_v);
  CHECK_NEAR(t, valve_voltage_v(30.0 * kMm, config), 3.0, kRounding_v);
  CHECK_NEAR(t, valve_voltage_v(-80.0 * kMm, config), -5.0, kRounding_v);
}

}  // namespace
}  // namespace rowguide

int main() {
  using namespace rowguide;
  check::Suite suite;
  suite.run("inside the dead band no voltage", inside_the_dead_band_no_voltage);
  suite.run("just outside the dead band the minimum", just_outside_the_dead_band_the_minimum);
  suite.run("proportional in the linear range", proportional_in_the_linear_range);
  suite.run("large errors clamped to the maximum", large_errors_clamped_to_the_maximum);
  suite.run("sign drives toward the target", sign_drives_toward_the_target);
  suite.run("zero dead band and other limits", zero_dead_band_and_other_limits);
  return suite.finish();
}
