// The controller step on synthetic faces: moving-average delay, dead band,
// lost-target policies, determinism, and a closed loop with a toy cylinder.
#include "controller.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "check.h"
#include "synthetic_scan.h"

namespace rowguide {
namespace {

using testing::ScannerSetup;

constexpr double kMm = 1e-3;  // m per mm
// Detection is within half the largest sample spacing (2.3 mm for the
// default scanner, see target_detection_test); through the gain that is
// 0.06 V/mm x 2.3 mm = 0.14 V on a voltage.
const double kCentreTolerance_m = 0.5 * testing::largest_sample_spacing_m(ScannerSetup{});
const double kVoltageTolerance_v = Config{}.gain_v_per_mm * kCentreTolerance_m / kMm;

// A face with the 60 x 70 mm groove at offset_m from the sensor centre.
std::vector<Sample> groove_face(double offset_m) {
  return testing::scan_surface(testing::with_groove(testing::flat_soil(), offset_m, 0.060, 0.070),
                               ScannerSetup{});
}

// A face of bare soil: nothing to find.
std::vector<Sample> bare_face() {
  return testing::scan_surface(testing::flat_soil(), ScannerSetup{});
}

Command step(Controller& controller, const std::vector<Sample>& face) {
  return controller.step(face.data(), face.size());
}

Config groove_config(int moving_average, LostTargetPolicy lost_target = LostTargetPolicy::kStop) {
  Config config = default_config(Mode::kGroove);
  config.moving_average = moving_average;
  config.lost_target = lost_target;
  return config;
}

void moving_average_delays_a_step_by_n_faces(check::Checker& t) {
  // Target steps 0 -> 100 mm: after k faces the average is k/N x 100 mm and
  // the voltage 0.06 V/mm times that; the full 6 V arrives at face N.
  constexpr double kStep_m = 0.1;
  for (int n : {1, 3, 5}) {
    Controller controller(groove_config(n));
    for (int face = 0; face < n; ++face) {
      const Command before = step(controller, groove_face(0.0));
      CHECK(t, before.target_found && before.voltage_v == 0.0);
    }
    for (int k = 1; k <= n + 2; ++k) {
      const Command after = step(controller, groove_face(kStep_m));
      const double average_mm = kStep_m / kMm * std::min(k, n) / n;
      CHECK(t, after.target_found);
      CHECK_NEAR(t, after.target_y_m, kStep_m, kCentreTolerance_m);  // unfiltered: at once
      CHECK_NEAR(t, after.voltage_v, 0.06 * average_mm, kVoltageTolerance_v);
    }
  }
}

void dead_band_holds_back_the_first_face(check::Checker& t) {
  // A 25 mm step with N = 3, D = 10 mm: 8.3 mm (inside, 0 V), then 16.7 mm
  // (0.06 x 16.7 = 1.0 V), then 25 mm (1.5 V).
  Controller controller(groove_config(3));
  for (int face = 0; face < 3; ++face) step(controller, groove_face(0.0));
  CHECK(t, step(controller, groove_face(0.025)).voltage_v == 0.0);
  CHECK_NEAR(t, step(controller, groove_face(0.025)).voltage_v, 1.0, kVoltageTolerance_v);
  CHECK_NEAR(t, step(controller, groove_face(0.025)).voltage_v, 1.5, kVoltageTolerance_v);
}

void voltage_sign_and_clamps(check::Checker& t) {
  Controller controller(groove_config(1));
  // 12 mm right: just outside the dead band, 0.72 V raised to -1 V.
  CHECK_NEAR(t, step(controller, groove_face(-0.012)).voltage_v, -1.0, 1e-12);
  // 150 mm left: 9 V clamped to +8 V.
  CHECK_NEAR(t, step(controller, groove_face(0.15)).voltage_v, 8.0, 1e-12);
  // 5 mm: inside the dead band.
  CHECK(t, step(controller, groove_face(0.005)).voltage_v == 0.0);
}

void lost_target_stop_outputs_zero_and_keeps_history(check::Checker& t) {
  Controller controller(groove_config(3, LostTargetPolicy::kStop));
  for (int face = 0; face < 3; ++face) step(controller, groove_face(0.05));
  for (int face = 0; face < 2; ++face) {
    const Command lost = step(controller, bare_face());
    CHECK(t, !lost.target_found);
    CHECK(t, lost.target_y_m == 0.0);
    CHECK(t, lost.voltage_v == 0.0);
  }
  // Back at -50 mm: averaged with the two latest positions from before the
  // loss, (50 + 50 - 50) / 3 = 16.7 mm -> +1.0 V; a cleared history would
  // give -3 V.
  const Command back = step(controller, groove_face(-0.05));
  CHECK(t, back.target_found);
  CHECK_NEAR(t, back.voltage_v, 1.0, kVoltageTolerance_v);
}

void lost_target_hold_repeats_the_last_command(check::Checker& t) {
  Controller controller(groove_config(3, LostTargetPolicy::kHold));
  // Nothing commanded yet: holding means 0 V.
  CHECK(t, step(controller, bare_face()).voltage_v == 0.0);
  Command tracking;
  for (int face = 0; face < 3; ++face) tracking = step(controller, groove_face(0.05));
  CHECK_NEAR(t, tracking.voltage_v, 3.0, kVoltageTolerance_v);
  for (int face = 0; face < 4; ++face) {
    const Command lost = step(controller, bare_face());
    CHECK(t, !lost.target_found && lost.target_y_m == 0.0);
    CHECK(t, lost.voltage_v == tracking.voltage_v);
  }
  const Command back = step(controller, groove_face(-0.05));
  CHECK_NEAR(t, back.voltage_v, 1.0, kVoltageTolerance_v);  // history kept, as with stop
}

void empty_face_is_a_lost_target(check::Checker& t) {
  Controller controller(groove_config(3));
  const Command command = controller.step(nullptr, 0);
  CHECK(t, !command.target_found && command.voltage_v == 0.0);
  CHECK(t, controller.last_detection().outcome == DetectionOutcome::kNoPoints);
}

void row_mode_drives_toward_the_canopy(check::Checker& t) {
  Controller controller(default_config(Mode::kRow));
  const auto face = testing::scan_surface(
      testing::with_canopy(testing::flat_soil(), -0.08, 0.100, 0.060), ScannerSetup{});
  Command command;
  for (int i = 0; i < 3; ++i) command = step(controller, face);
  CHECK(t, command.target_found);
  CHECK_NEAR(t, command.voltage_v, -4.8, kVoltageTolerance_v);  // right: negative
}

void same_faces_same_commands_bit_for_bit(check::Checker& t) {
  Controller first(groove_config(3));
  Controller second(groove_config(3));
  for (double offset_m : {0.0, 0.03, 0.07, -0.02, 0.11, 0.11, -0.15}) {
    const auto face = groove_face(offset_m);
    const Command a = step(first, face);
    const Command b = step(second, face);
    CHECK(t, a.voltage_v == b.voltage_v && a.target_y_m == b.target_y_m &&
                 a.target_found == b.target_found);
  }
}

void invalid_config_is_refused(check::Checker& t) {
  Config config;
  config.moving_average = 0;
  bool refused = false;
  try {
    Controller controller(config);
  } catch (const std::invalid_argument& error) {
    refused = std::string(error.what()).find("moving_average = 0") != std::string::npos;
  }
  CHECK(t, refused);
}

void closed_loop_with_a_toy_cylinder_settles_in_the_dead_band(check::Checker& t) {
  // The implement (and the sensor on it) moves at a speed proportional to
  // the voltage: 100 mm/s at 8 V, as in the thesis's 140 mm step. The groove
  // steps 100 mm to the left; one face every 60 / 140 / 6 s.
  constexpr double kSpeed_m_per_s_per_v = 0.1 / 8.0;
  constexpr double kFace_s = 60.0 / 140.0 / 6.0;
  constexpr double kTarget_m = 0.1;
  constexpr int kFaces = 100;  // 7 s, far longer than the thesis's 1.4 s settling
  Controller controller(groove_config(3));
  double implement_m = 0.0;
  double voltage_v = 0.0;
  for (int face = 0; face < kFaces; ++face) {
    implement_m += kSpeed_m_per_s_per_v * voltage_v * kFace_s;
    voltage_v = step(controller, groove_face(kTarget_m - implement_m)).voltage_v;
  }
  // It stops with the average inside the dead band. The average lags by up
  // to N = 3 faces at the slowest speed (1 V: 12.5 mm/s), 2.7 mm, and each
  // detection may be off by kCentreTolerance_m.
  const double lag_m = 3.0 * kSpeed_m_per_s_per_v * 1.0 * kFace_s;
  CHECK(t, voltage_v == 0.0);
  CHECK(t, std::abs(kTarget_m - implement_m) <= 10.0 * kMm + lag_m + kCentreTolerance_m);
}

}  // namespace
}  // namespace rowguide

int main() {
  using namespace rowguide;
  check::Suite suite;
  suite.run("moving average delays a step by N faces", moving_average_delays_a_step_by_n_faces);
  suite.run("dead band holds back the first face", dead_band_holds_back_the_first_face);
  suite.run("voltage sign and clamps", voltage_sign_and_clamps);
  suite.run("lost target, stop: 0 V, history kept",
            lost_target_stop_outputs_zero_and_keeps_history);
  suite.run("lost target, hold: last command repeated", lost_target_hold_repeats_the_last_command);
  suite.run("empty face is a lost target", empty_face_is_a_lost_target);
  suite.run("row mode drives toward the canopy", row_mode_drives_toward_the_canopy);
  suite.run("same faces, same commands, bit for bit", same_faces_same_commands_bit_for_bit);
  suite.run("invalid config is refused", invalid_config_is_refused);
  suite.run("closed loop with a toy cylinder settles in the dead band",
            closed_loop_with_a_toy_cylinder_settles_in_the_dead_band);
  return suite.finish();
}
