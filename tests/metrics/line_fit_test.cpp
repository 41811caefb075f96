#include "sim/metrics/line_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "synthetic_signals.hpp"

namespace rowsim::metrics {
namespace {

using test::quantised;
using test::sampled;
using test::uniformTimes;
using test::withNoise;

// Least squares reproduces an exact line up to the rounding of sums of a
// few hundred terms.
constexpr double kExactFitTolerance = 1e-9;

TEST(FitLine, ReproducesAnExactLineAndFindsItsCrossing) {
  const std::vector<double> t = uniformTimes(100.0, 2.0);
  const std::vector<double> y = sampled(t, [](double s) { return 0.02 + 0.08 * s; });
  const Line line = fitLine(t, y, 0.5, 1.5);
  EXPECT_NEAR(line.slope_per_s, 0.08, kExactFitTolerance);
  EXPECT_NEAR(line.valueAt(1.0), 0.10, kExactFitTolerance);
  EXPECT_NEAR(line.timeAt(0.10), 1.0, kExactFitTolerance);
}

TEST(FitLine, NeedsTwoSamplesInTheWindow) {
  const std::vector<double> t = uniformTimes(10.0, 1.0);
  const std::vector<double> y(t.size(), 0.0);
  EXPECT_THROW(fitLine(t, y, 0.51, 0.59), std::invalid_argument);
  EXPECT_THROW(fitLine(t, y, 0.45, 0.55), std::invalid_argument);
  EXPECT_NO_THROW(fitLine(t, y, 0.5, 0.6));
  EXPECT_THROW(fitLine(t, {0.0}, 0.0, 1.0), std::invalid_argument);
}

TEST(CentredSpeed, IsExactOnARamp) {
  const std::vector<double> t = uniformTimes(1000.0, 1.0);
  const std::vector<double> y = sampled(t, [](double s) { return -0.1 * s; });
  for (const double v : centredSpeed(t, y, 0.1)) EXPECT_NEAR(v, -0.1, kExactFitTolerance);
}

TEST(CentredSpeed, AveragesQuantisationAndNoiseAway) {
  // 100 mm/s logged at 1 kHz with 0.1 mm steps and 0.3 mm noise. A
  // difference of neighbouring samples would scatter by about
  // 0.3 mm * sqrt(2) / 1 ms = 420 mm/s; the 0.1 s fit over 101 samples by
  // 0.3 mm * sqrt(12 / 101) / 0.1 s = 1.0 mm/s. 5 mm/s is five of those.
  constexpr double kSpeed_m_s = 0.1;
  constexpr double kSpeedTolerance_m_s = 0.005;
  const std::vector<double> t = uniformTimes(1000.0, 2.0);
  const std::vector<double> y =
      quantised(withNoise(sampled(t, [](double s) { return kSpeed_m_s * s; }), 0.0003, 7), 0.0001);
  const std::vector<double> v = centredSpeed(t, y, 0.1);
  // The ends use half a window (a one-sided fit, twice as noisy): check
  // from a half window in.
  for (std::size_t i = 50; i + 50 < v.size(); ++i) {
    ASSERT_NEAR(v[i], kSpeed_m_s, kSpeedTolerance_m_s) << "at t = " << t[i];
  }
}

TEST(CentredSpeed, FallsBackToNeighboursWhenTheWindowIsShorterThanASample) {
  const std::vector<double> t{0.0, 1.0, 2.0};
  const std::vector<double> y{0.0, 1.0, 4.0};
  const std::vector<double> v = centredSpeed(t, y, 0.1);
  EXPECT_NEAR(v[0], 1.0, kExactFitTolerance);  // forward difference
  EXPECT_NEAR(v[1], 2.0, kExactFitTolerance);  // central difference
  EXPECT_NEAR(v[2], 3.0, kExactFitTolerance);  // backward difference
}

TEST(CentredSpeed, RejectsBadInput) {
  EXPECT_THROW(centredSpeed({0.0, 1.0}, {0.0, 1.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(centredSpeed({0.0, 1.0}, {0.0}, 0.1), std::invalid_argument);
  EXPECT_THROW(centredSpeed({1.0, 0.0}, {0.0, 1.0}, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::metrics
