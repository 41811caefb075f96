#include "sim/metrics/series.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace rowsim::metrics {
namespace {

// Results of a few additions and one division: a handful of ulps of values
// of order 1 to 100.
constexpr double kRoundingTolerance = 1e-12;

TEST(InterpolateAt, IsLinearBetweenSamplesAndExactAtThem) {
  const std::vector<double> x{0.0, 1.0, 3.0};
  const std::vector<double> y{10.0, 20.0, 0.0};
  const std::vector<double> result = interpolateAt(x, y, {0.0, 0.5, 1.0, 2.0, 3.0, 2.5});
  const std::vector<double> expected{10.0, 15.0, 20.0, 10.0, 0.0, 5.0};
  ASSERT_EQ(result.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(result[i], expected[i], kRoundingTolerance) << "query " << i;
  }
}

TEST(InterpolateAt, RefusesToExtrapolate) {
  const std::vector<double> x{0.0, 1.0};
  const std::vector<double> y{0.0, 1.0};
  EXPECT_THROW(interpolateAt(x, y, {1.0001}), std::invalid_argument);
  EXPECT_THROW(interpolateAt(x, y, {-0.0001}), std::invalid_argument);
  EXPECT_THROW(interpolateAt(x, y, {std::nan("")}), std::invalid_argument);
}

TEST(InterpolateAt, RejectsMalformedSamples) {
  EXPECT_THROW(interpolateAt({0.0, 1.0}, {0.0}, {0.5}), std::invalid_argument);
  EXPECT_THROW(interpolateAt({0.0, 0.0, 1.0}, {0.0, 1.0, 2.0}, {0.5}), std::invalid_argument);
  EXPECT_THROW(interpolateAt({1.0, 0.0}, {0.0, 1.0}, {0.5}), std::invalid_argument);
  EXPECT_THROW(interpolateAt({0.0}, {0.0}, {0.0}), std::invalid_argument);
}

TEST(StationGrid, CoversTheThesisRunAtItsSamplingSpacing) {
  // Field runs of about 20 m sampled every 0.2 m (thesis 6.2.2.2).
  const std::vector<double> stations = stationGrid(0.0, 20.0, 0.2);
  ASSERT_EQ(stations.size(), 101u);
  EXPECT_DOUBLE_EQ(stations.front(), 0.0);
  EXPECT_NEAR(stations.back(), 20.0, kRoundingTolerance);
  EXPECT_NEAR(stations[37], 7.4, kRoundingTolerance);
}

TEST(StationGrid, DoesNotDriftOverALongGrid) {
  // Adding 0.1 a million times drifts by about 1e-6; start + i * spacing
  // is within one rounding of the true station.
  constexpr double kSpacing_m = 0.1;
  const std::vector<double> stations = stationGrid(5.0, 100005.0, kSpacing_m);
  ASSERT_EQ(stations.size(), 1000001u);
  constexpr double kOneUlpAt1e5 = 2e-11;  // spacing of doubles near 1e5 is 1.5e-11
  EXPECT_NEAR(stations.back(), 100005.0, kOneUlpAt1e5);
  EXPECT_NEAR(stations[123456], 5.0 + 12345.6, kOneUlpAt1e5);
}

TEST(StationGrid, StopsAtTheLastStationNotBeyondTheEnd) {
  const std::vector<double> stations = stationGrid(1.0, 1.5, 0.2);
  ASSERT_EQ(stations.size(), 3u);
  EXPECT_NEAR(stations.back(), 1.4, kRoundingTolerance);
  EXPECT_EQ(stationGrid(2.0, 2.0, 0.2).size(), 1u);
}

TEST(StationGrid, RejectsBadSpacingAndReversedRange) {
  EXPECT_THROW(stationGrid(0.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(stationGrid(0.0, 1.0, -0.2), std::invalid_argument);
  EXPECT_THROW(stationGrid(1.0, 0.0, 0.2), std::invalid_argument);
  EXPECT_THROW(stationGrid(0.0, std::nan(""), 0.2), std::invalid_argument);
}

TEST(ErrorStats, RmsIsAboutZeroNotAboutTheMean) {
  // A constant offset is an error the RMS must include: {3, 4} has an RMS
  // about zero of sqrt(12.5) = 3.54, but a standard deviation of only 0.5.
  const ErrorStats stats = errorStats({3.0, 4.0});
  EXPECT_NEAR(stats.rms, std::sqrt(12.5), kRoundingTolerance);
  EXPECT_NEAR(stats.mean, 3.5, kRoundingTolerance);
  EXPECT_EQ(stats.count, 2u);
}

TEST(ErrorStats, MaxAbsMinAndMaxKeepTheirSigns) {
  const ErrorStats stats = errorStats({0.013, -0.037, 0.030, -0.005});
  EXPECT_DOUBLE_EQ(stats.max_abs, 0.037);
  EXPECT_DOUBLE_EQ(stats.min, -0.037);
  EXPECT_DOUBLE_EQ(stats.max, 0.030);
  const double expected_rms =
      std::sqrt((0.013 * 0.013 + 0.037 * 0.037 + 0.030 * 0.030 + 0.005 * 0.005) / 4.0);
  EXPECT_NEAR(stats.rms, expected_rms, kRoundingTolerance);
}

TEST(ErrorStats, OfASineIsAmplitudeOverRootTwo) {
  // The RMS of a whole number of sine cycles is A / sqrt(2); sampled at
  // 100 points a cycle the discrete sum is exact up to rounding.
  std::vector<double> e;
  constexpr double kAmplitude_m = 0.05;
  constexpr double kPi = 3.14159265358979323846;
  for (int i = 0; i < 300; ++i) e.push_back(kAmplitude_m * std::sin(2.0 * kPi * i / 100.0));
  EXPECT_NEAR(errorStats(e).rms, kAmplitude_m / std::sqrt(2.0), kRoundingTolerance);
}

TEST(ErrorStats, RejectsEmptyAndNonFinite) {
  EXPECT_THROW(errorStats({}), std::invalid_argument);
  EXPECT_THROW(errorStats({1.0, std::nan("")}), std::invalid_argument);
  EXPECT_THROW(errorStats({1.0, std::numeric_limits<double>::infinity()}), std::invalid_argument);
}

TEST(Spread, UsesTheSampleStandardDeviation) {
  // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, squared deviations sum to 32, so the
  // sample standard deviation is sqrt(32 / 7).
  const Spread s = spread({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_NEAR(s.mean, 5.0, kRoundingTolerance);
  EXPECT_NEAR(s.stddev, std::sqrt(32.0 / 7.0), kRoundingTolerance);
  EXPECT_DOUBLE_EQ(s.min, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 9.0);
  EXPECT_EQ(s.count, 8u);
}

TEST(Spread, OfOneValueHasNoDeviation) {
  const Spread s = spread({13.1});
  EXPECT_DOUBLE_EQ(s.mean, 13.1);
  EXPECT_DOUBLE_EQ(s.stddev, 0.0);
}

TEST(Spread, StaysAccurateForASmallSpreadAboutALargeMean) {
  // Values 1e6 + {-1, 0, 1}: a one-pass formula loses the 1 in the 1e12 of
  // the squares; two passes give exactly 1.
  const Spread s = spread({1e6 - 1.0, 1e6, 1e6 + 1.0});
  EXPECT_NEAR(s.stddev, 1.0, kRoundingTolerance);
}

TEST(Spread, RejectsEmptyAndNonFinite) {
  EXPECT_THROW(spread({}), std::invalid_argument);
  EXPECT_THROW(spread({std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::metrics
