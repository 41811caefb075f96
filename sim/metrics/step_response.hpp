// Indoor step response (thesis 6.2.2.1, table 6.2, figure 6.6): the target
// jumps sideways at once; the controller answers with a voltage after the
// controller delay, the cylinder starts after the dead time, and the
// implement settles on the new target.
#pragma once

#include <limits>
#include <vector>

namespace rowsim::metrics {

// One logged step. All series share t_s (strictly ascending, s, any
// sampling rate) and must start before the step.
struct StepTrace {
  std::vector<double> t_s;            // sample times [s]
  std::vector<double> target_y_m;     // target (V-model) lateral position [m], y left of travel
  std::vector<double> implement_y_m;  // implement (sensor centre) lateral position [m], same frame
  std::vector<double> voltage_v;      // control voltage to the valve [V]; sign = direction
  double step_time_s = 0.0;           // instant the target jumped [s]
  // The instant the first voltage after the step was output, where it is
  // known more finely than the samples show it (a simulated controller's
  // mirror-face end) [s]; NaN: the first sample with a voltage above
  // voltage_on_v. A sample shows a voltage up to one sample interval after
  // it was output, which would shorten the dead time by as much.
  double first_voltage_s = std::numeric_limits<double>::quiet_NaN();
};

// What counts as output, motion and rest. The defaults suit the thesis's
// rig and N = 3, D = 10 mm; every field must be positive.
struct StepCriteria {
  // |voltage| above this is "a voltage is output" [V]. The controller
  // outputs either 0 or 1..8 V in magnitude (the valve's linear range), so
  // half the smallest output separates the two with margin for logging noise.
  double voltage_on_v = 0.5;
  // Displacement from the position held at the first voltage beyond which
  // the implement "has started to move" [m]. Above logging noise (about
  // 0.5 mm), far below the smallest step (60 mm).
  double moving_threshold_m = 0.002;
  // Window of the least-squares speed estimates and line fits [s]: ten
  // samples at 100 Hz, so quantisation and noise average out, yet short
  // against a settling time of about 1 s.
  double speed_window_s = 0.1;
  // |speed| below this is "at rest" [m/s]: an order of magnitude below the
  // mean cylinder speeds of table 6.2 (60-100 mm/s).
  double rest_speed_m_s = 0.005;
  // How long the implement must stay at rest to have "stopped" [s]. Longer
  // than the controller delay plus dead time (0.22 + 0.07 s, figure 6.6),
  // so a pause that the controller would still end is not taken as rest.
  double rest_duration_s = 0.4;
  // The band around the target that the rest must lie in to count as
  // having "reached the target" [m]: the controller's dead band (10 mm).
  // Widen it to allow for the sensor's detection error.
  double deadband_m = 0.010;
};

// When no rest inside the band follows the start of motion (settled is
// false), settling_time_s and cylinder_speed_mm_s are NaN and
// residual_error_mm is the error at the last sample.
struct StepMetrics {
  double step_distance_mm;     // |target after - target before| [mm]
  double controller_delay_s;   // step_time_s -> first voltage output (first_voltage_s) [s]
  double dead_time_s;          // first voltage -> start of motion [s]
  double settling_time_s;      // start of motion -> settling instant [s]
  double residual_error_mm;    // |target - implement| averaged over the rest [mm]
  double cylinder_speed_mm_s;  // step_distance_mm / settling_time_s, as in table 6.2 [mm/s]
  bool settled;                // a rest inside the band was found after the start of motion
};

// Measures one step response.
//
// Start of motion. y0 is the mean implement position over the speed window
// ending at the first voltage. The crossing is the first sample after the
// voltage at which the implement is more than moving_threshold_m beyond y0
// towards the final target and stays beyond it for a whole speed window (so
// a noise spike is no crossing). A crossing lags the true start by
// threshold / speed, so the start is the instant at which the line fitted to
// the positions over the speed window after the crossing meets y0 (a
// forward window, because a centred one would reach back into the rest).
// For a cylinder that accelerates in a few milliseconds this is the start of
// the ramp; a slower acceleration shows as part of the dead time.
//
// Settling. The rest is the first dwell after the crossing (|centred speed|
// < rest_speed_m_s for rest_duration_s, see findDwells) whose mean error
// |target - implement| lies within deadband_m; dwells outside the band (a
// pause on the way, an overshoot) are passed over. The settling instant
// mirrors the start: the line fitted over the speed window before the last
// sample more than moving_threshold_m from the rest position, extended
// until it meets that rest position.
//
// Throws std::invalid_argument on malformed series, on a trace that does not
// start before the step, on a target that does not step, when no voltage is
// output after the step, or when the implement never starts to move.
StepMetrics analyseStep(const StepTrace& trace, const StepCriteria& criteria = StepCriteria{});

}  // namespace rowsim::metrics
