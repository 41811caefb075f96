#include "sim/metrics/sine_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "synthetic_signals.hpp"

namespace rowsim::metrics {
namespace {

using test::kPi;

// An exact sine is inside the fitted model: only rounding remains.
constexpr double kExactTolerance = 1e-9;

TEST(FitSine, RecoversOffsetAmplitudeAndPhaseOfAnExactSine) {
  constexpr double kFrequency_hz = 0.2;
  const std::vector<double> t = test::uniformTimes(100.0, 20.0);
  const std::vector<double> y = test::sampled(
      t, [](double s) { return 0.01 + 0.075 * std::sin(2.0 * kPi * kFrequency_hz * s - 1.0); });
  const SineFit fit = fitSine(t, y, kFrequency_hz, 5.0, 15.0);
  EXPECT_NEAR(fit.offset, 0.01, kExactTolerance);
  EXPECT_NEAR(fit.amplitude, 0.075, kExactTolerance);
  EXPECT_NEAR(fit.phase_rad, -1.0, kExactTolerance);
  EXPECT_NEAR(fit.rms_residual, 0.0, kExactTolerance);
}

TEST(FitSine, NeedsNoWholeCyclesForAnExactSine) {
  // A third of a cycle, unevenly sampled, still determines a pure sine.
  const std::vector<double> t{0.0, 0.3, 0.35, 0.9, 1.2, 1.6};
  const std::vector<double> y =
      test::sampled(t, [](double s) { return 0.05 * std::sin(2.0 * kPi * 0.2 * s + 2.5); });
  const SineFit fit = fitSine(t, y, 0.2, 0.0, 1.7);
  EXPECT_NEAR(fit.amplitude, 0.05, kExactTolerance);
  EXPECT_NEAR(fit.phase_rad, 2.5, kExactTolerance);
}

TEST(FitSine, IgnoresHarmonicsOverWholeCycles) {
  // A square wave's fundamental has amplitude 4/pi of the square's; over
  // whole cycles sampled evenly the harmonics are orthogonal to it.
  constexpr double kFrequency_hz = 0.5;
  const std::vector<double> t = test::uniformTimes(1000.0, 10.0);
  std::vector<double> y;
  for (std::size_t i = 0; i < t.size(); ++i) {
    // Square wave through 0 at t = 0: +1 in the first half of each 2 s
    // cycle, on the sample grid by index.
    y.push_back((i / 1000) % 2 == 0 ? 1.0 : -1.0);
  }
  const SineFit fit = fitSine(t, y, kFrequency_hz, 2.0, 8.0);
  // Each level is held for 1000 samples, a discrete square wave: its
  // fundamental is 4/pi times 1 + (pi/2000)^2 / 6, and it leads the ideal
  // square by half a sample (its levels are centred 0.5 ms early).
  constexpr double kDiscreteSquareTolerance = 1e-5;
  constexpr double kHalfSample_s = 0.0005;
  EXPECT_NEAR(fit.amplitude, 4.0 / kPi, kDiscreteSquareTolerance);
  EXPECT_NEAR(fit.phase_rad, 2.0 * kPi * kFrequency_hz * kHalfSample_s, kDiscreteSquareTolerance);
  EXPECT_NEAR(fit.offset, 0.0, kDiscreteSquareTolerance);
}

TEST(FitSine, RejectsTooFewSamplesAndTooShortWindows) {
  const std::vector<double> t = test::uniformTimes(100.0, 10.0);
  const std::vector<double> y = test::sampled(t, [](double s) { return std::sin(s); });
  // The window is half-open: [1.00, 1.03) holds 3 samples.
  EXPECT_THROW(fitSine(t, y, 0.1, 1.0, 1.03), std::invalid_argument);
  // Samples a whole period apart all see the same phase: the sine and the
  // offset cannot be told apart.
  const std::vector<double> same_phase_t{0.0, 10.0, 20.0, 30.0, 40.0};
  const std::vector<double> same_phase_y{1.0, 1.1, 0.9, 1.0, 1.05};
  EXPECT_THROW(fitSine(same_phase_t, same_phase_y, 0.1, 0.0, 50.0), std::invalid_argument);
  EXPECT_THROW(fitSine(t, y, 0.0, 0.0, 10.0), std::invalid_argument);
  EXPECT_THROW(fitSine(t, {1.0}, 0.1, 0.0, 10.0), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::metrics
