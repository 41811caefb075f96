#include "sim/metrics/step_response.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "synthetic_signals.hpp"

namespace rowsim::metrics {
namespace {

// A step answered by an ideal ramp: the target jumps at step_time_s, the
// voltage follows after controller_delay_s, the implement starts dead_time_s
// later at a constant speed, stops residual_m short of the target (inside
// the 10 mm dead band) and stays there. An optional pause on the way holds
// it still at pause_after_m (travelled) for pause_s. Defaults: figure 6.6's
// delays, a 100 mm step at 100 mm/s.
struct RampStep {
  double rate_hz = 1000.0;
  double duration_s = 4.0;
  double step_time_s = 1.0;
  double target_before_m = 0.0;
  double target_after_m = 0.100;
  double controller_delay_s = 0.22;
  double dead_time_s = 0.07;
  double speed_m_s = 0.100;
  double residual_m = 0.005;
  double pause_after_m = std::numeric_limits<double>::infinity();
  double pause_s = 0.0;
  double voltage_v = 5.0;

  double travel_m() const { return std::abs(target_after_m - target_before_m) - residual_m; }
  double motion_s() const { return travel_m() / speed_m_s + pause_s; }
};

StepTrace makeTrace(const RampStep& r) {
  StepTrace trace;
  trace.t_s = test::uniformTimes(r.rate_hz, r.duration_s);
  trace.step_time_s = r.step_time_s;
  const double direction = r.target_after_m > r.target_before_m ? 1.0 : -1.0;
  const double voltage_on_s = r.step_time_s + r.controller_delay_s;
  const double start_s = voltage_on_s + r.dead_time_s;
  // Events fall on sample instants; half a sample keeps the rounding of
  // their sums from moving them one sample later.
  const double half_sample_s = 0.5 / r.rate_hz;
  for (const double t : trace.t_s) {
    trace.target_y_m.push_back(t > r.step_time_s - half_sample_s ? r.target_after_m
                                                                 : r.target_before_m);
    const double moving_s = std::max(0.0, t - start_s);
    double travelled_m = r.speed_m_s * moving_s;
    if (travelled_m > r.pause_after_m) {
      const double after_pause_s =
          std::max(0.0, moving_s - r.pause_after_m / r.speed_m_s - r.pause_s);
      travelled_m = r.pause_after_m + r.speed_m_s * after_pause_s;
    }
    travelled_m = std::min(travelled_m, r.travel_m());
    trace.implement_y_m.push_back(r.target_before_m + direction * travelled_m);
    const bool valve_open = t > voltage_on_s - half_sample_s && t < start_s + r.motion_s();
    trace.voltage_v.push_back(valve_open ? direction * r.voltage_v : 0.0);
  }
  return trace;
}

// On an ideal ramp the line fits are exact; what remains is the rounding
// of least-squares sums over about a hundred samples.
constexpr double kExactTime_s = 1e-9;
constexpr double kExactDistance_mm = 1e-6;

void expectExact(const StepMetrics& m, const RampStep& r) {
  ASSERT_TRUE(m.settled);
  EXPECT_NEAR(m.step_distance_mm, std::abs(r.target_after_m - r.target_before_m) * 1e3,
              kExactDistance_mm);
  EXPECT_NEAR(m.controller_delay_s, r.controller_delay_s, kExactTime_s);
  EXPECT_NEAR(m.dead_time_s, r.dead_time_s, kExactTime_s);
  EXPECT_NEAR(m.settling_time_s, r.motion_s(), kExactTime_s);
  EXPECT_NEAR(m.residual_error_mm, r.residual_m * 1e3, kExactDistance_mm);
  EXPECT_NEAR(m.cylinder_speed_mm_s, m.step_distance_mm / r.motion_s(), 1e-6);
}

TEST(AnalyseStep, MeasuresAnIdealRampExactlyAt1kHz) {
  const RampStep ramp;
  const StepMetrics m = analyseStep(makeTrace(ramp));
  expectExact(m, ramp);
  // 100 mm in 0.95 s: the "cylinder speed" of table 6.2 is distance over
  // settling time.
  EXPECT_NEAR(m.cylinder_speed_mm_s, 100.0 / 0.95, 1e-6);
}

TEST(AnalyseStep, MeasuresAnIdealRampExactlyAt100Hz) {
  RampStep ramp;
  ramp.rate_hz = 100.0;
  expectExact(analyseStep(makeTrace(ramp)), ramp);
}

TEST(AnalyseStep, TimesTheVoltageFromItsOwnInstantWhenTheTraceGivesIt) {
  // At 100 Hz a voltage output at 1.2266 s first shows in the 1.23 s
  // sample: read from the samples, the controller delay grows and the dead
  // time shrinks by 3.4 ms. Given the instant, both are exact.
  RampStep ramp;
  ramp.rate_hz = 100.0;
  ramp.controller_delay_s = 0.2266;
  StepTrace trace = makeTrace(ramp);
  const StepMetrics sampled = analyseStep(trace);
  EXPECT_NEAR(sampled.controller_delay_s, 0.23, kExactTime_s);
  EXPECT_NEAR(sampled.dead_time_s, 0.07 - 0.0034, kExactTime_s);
  trace.first_voltage_s = ramp.step_time_s + ramp.controller_delay_s;
  const StepMetrics timed = analyseStep(trace);
  EXPECT_NEAR(timed.controller_delay_s, ramp.controller_delay_s, kExactTime_s);
  EXPECT_NEAR(timed.dead_time_s, ramp.dead_time_s, kExactTime_s);
  trace.first_voltage_s = ramp.step_time_s - 0.1;  // before the step: refused
  EXPECT_THROW(analyseStep(trace), std::invalid_argument);
}

TEST(AnalyseStep, HandlesAStepToTheRight) {
  // 140 mm to the right (negative y) at 100 mm/s, stopping on the target:
  // 1.4 s and 100 mm/s, the 140 mm column of table 6.2.
  RampStep ramp;
  ramp.target_after_m = -0.140;
  ramp.residual_m = 0.0;
  const StepMetrics m = analyseStep(makeTrace(ramp));
  expectExact(m, ramp);
  EXPECT_NEAR(m.settling_time_s, 1.4, kExactTime_s);
  EXPECT_NEAR(m.cylinder_speed_mm_s, 100.0, 1e-6);
}

// 0.1 mm quantisation and 0.3 mm noise. The start is the line fitted over
// the 0.1 s after the 2 mm crossing, extended 20 ms back before that window:
// 0.07 s from the window's centre, where a line through n samples is known
// to sigma * sqrt(1/n + 0.07^2 / (n w^2 / 12)), 0.08 mm for n = 101 at
// 1 kHz, i.e. 0.8 ms at 100 mm/s. The settling time, the difference of two
// such instants, scatters by sqrt(2) times that, 1.1 ms. (300 seeds gave
// 0.9 and 1.3 ms.) The tolerances are five of those; at 100 Hz, with a
// tenth of the samples, sqrt(10) times wider. The rest is averaged over more
// than 100 samples (0.03 mm), and quantisation can bias it by at most half
// a step (0.05 mm).
void expectNearDespiteNoise(double rate_hz, double time_tolerance_s, unsigned seed) {
  constexpr double kNoisyResidual_mm = 0.1;
  RampStep ramp;
  ramp.rate_hz = rate_hz;
  StepTrace trace = makeTrace(ramp);
  trace.implement_y_m = test::quantised(test::withNoise(trace.implement_y_m, 0.0003, seed), 0.0001);
  const StepMetrics m = analyseStep(trace);
  ASSERT_TRUE(m.settled);
  EXPECT_NEAR(m.controller_delay_s, ramp.controller_delay_s, kExactTime_s);
  EXPECT_NEAR(m.dead_time_s, ramp.dead_time_s, time_tolerance_s);
  EXPECT_NEAR(m.settling_time_s, ramp.motion_s(), std::sqrt(2.0) * time_tolerance_s);
  EXPECT_NEAR(m.residual_error_mm, ramp.residual_m * 1e3, kNoisyResidual_mm);
}

TEST(AnalyseStep, IsNotFooledByQuantisationAndNoiseAt1kHz) {
  constexpr double kNoisyStart_s = 5 * 0.0008;
  expectNearDespiteNoise(1000.0, kNoisyStart_s, 42);
}

TEST(AnalyseStep, IsNotFooledByQuantisationAndNoiseAt100Hz) {
  constexpr double kNoisyStart_s = 5 * 0.0008 * 3.17;  // sqrt(10) = 3.16
  expectNearDespiteNoise(100.0, kNoisyStart_s, 43);
}

TEST(AnalyseStep, ANoiseSpikeBeforeTheMotionIsNotItsStart) {
  // A 5 mm glitch of one sample 30 ms after the voltage, 40 ms before the
  // cylinder moves: beyond the 2 mm threshold, but not for a whole window.
  const RampStep ramp;
  StepTrace trace = makeTrace(ramp);
  trace.implement_y_m[1250] += 0.005;
  expectExact(analyseStep(trace), ramp);
}

TEST(AnalyseStep, APauseOutsideTheDeadBandIsNotTheSettling) {
  // A 0.6 s stop after 50 mm (longer than the 0.4 s rest duration, but
  // 50 mm from the target), then on to the target.
  RampStep ramp;
  ramp.duration_s = 4.5;
  ramp.pause_after_m = 0.050;
  ramp.pause_s = 0.6;
  const StepMetrics m = analyseStep(makeTrace(ramp));
  expectExact(m, ramp);
  EXPECT_NEAR(m.settling_time_s, 0.95 + 0.6, kExactTime_s);
}

TEST(AnalyseStep, ReportsARunThatNeverReachesTheTargetAsNotSettled) {
  RampStep ramp;
  ramp.residual_m = 0.050;  // stops 50 mm short, far outside the 10 mm band
  const StepMetrics m = analyseStep(makeTrace(ramp));
  EXPECT_FALSE(m.settled);
  EXPECT_TRUE(std::isnan(m.settling_time_s));
  EXPECT_TRUE(std::isnan(m.cylinder_speed_mm_s));
  EXPECT_NEAR(m.residual_error_mm, 50.0, kExactDistance_mm);
  EXPECT_NEAR(m.dead_time_s, ramp.dead_time_s, kExactTime_s);
}

TEST(AnalyseStep, AWiderBandAcceptsALargerResidual) {
  RampStep ramp;
  ramp.residual_m = 0.015;
  EXPECT_FALSE(analyseStep(makeTrace(ramp)).settled);
  StepCriteria wide;
  wide.deadband_m = 0.020;
  EXPECT_TRUE(analyseStep(makeTrace(ramp), wide).settled);
}

TEST(AnalyseStep, RejectsTracesWithoutAStepResponse) {
  const StepTrace good = makeTrace(RampStep{});

  StepTrace no_voltage = good;
  std::fill(no_voltage.voltage_v.begin(), no_voltage.voltage_v.end(), 0.0);
  EXPECT_THROW(analyseStep(no_voltage), std::invalid_argument);

  StepTrace no_motion = good;
  std::fill(no_motion.implement_y_m.begin(), no_motion.implement_y_m.end(), 0.0);
  EXPECT_THROW(analyseStep(no_motion), std::invalid_argument);

  StepTrace no_step = good;
  std::fill(no_step.target_y_m.begin(), no_step.target_y_m.end(), 0.0);
  EXPECT_THROW(analyseStep(no_step), std::invalid_argument);

  StepTrace step_before_start = good;
  step_before_start.step_time_s = -1.0;
  EXPECT_THROW(analyseStep(step_before_start), std::invalid_argument);
}

TEST(AnalyseStep, RejectsMalformedSeriesAndCriteria) {
  const StepTrace good = makeTrace(RampStep{});

  StepTrace short_voltage = good;
  short_voltage.voltage_v.pop_back();
  EXPECT_THROW(analyseStep(short_voltage), std::invalid_argument);

  StepTrace not_finite = good;
  not_finite.implement_y_m[10] = std::nan("");
  EXPECT_THROW(analyseStep(not_finite), std::invalid_argument);

  StepTrace unordered = good;
  std::swap(unordered.t_s[5], unordered.t_s[6]);
  EXPECT_THROW(analyseStep(unordered), std::invalid_argument);

  StepCriteria no_window;
  no_window.speed_window_s = 0.0;
  EXPECT_THROW(analyseStep(good, no_window), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::metrics
