#include "sim/metrics/bode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace rowsim::metrics {
namespace {

// Interpolation of a few values of order 1: rounding only.
constexpr double kRoundingTolerance = 1e-12;

// Shaped like figure 6.30: gain falling, lag growing fast above 0.1 Hz.
std::vector<BodePoint> thesisLikePoints() {
  return {{0.025, 0.2, 4.0},  {0.05, -0.1, 8.0},  {0.1, -0.6, 17.0},
          {0.17, -1.4, 33.0}, {0.25, -2.5, 56.0}, {0.33, -4.5, 80.0}};
}

TEST(Bandwidth3dB, InterpolatesTheCrossingInLogFrequency) {
  const Bandwidth bw = bandwidth3dB(thesisLikePoints());
  ASSERT_TRUE(bw.found);
  EXPECT_FALSE(bw.beyond_measured_range);
  // -2.5 dB at 0.25 Hz, -4.5 dB at 0.33 Hz: -3 dB is a quarter of the way
  // in log10(f), and the lag a quarter of the way from 56 to 80 deg.
  const double expected_hz =
      std::pow(10.0, std::log10(0.25) + 0.25 * (std::log10(0.33) - std::log10(0.25)));
  EXPECT_NEAR(bw.bandwidth_3db_hz, expected_hz, kRoundingTolerance);
  EXPECT_NEAR(bw.phase_lag_deg, 62.0, kRoundingTolerance);
  // The thesis's reading: the highest measured point within -3 dB.
  EXPECT_DOUBLE_EQ(bw.highest_in_band_hz, 0.25);
  EXPECT_DOUBLE_EQ(bw.highest_in_band_phase_lag_deg, 56.0);
}

TEST(Bandwidth3dB, SortsItsInput) {
  std::vector<BodePoint> shuffled = thesisLikePoints();
  std::swap(shuffled[0], shuffled[5]);
  std::swap(shuffled[2], shuffled[3]);
  const Bandwidth sorted = bandwidth3dB(thesisLikePoints());
  const Bandwidth bw = bandwidth3dB(shuffled);
  EXPECT_DOUBLE_EQ(bw.bandwidth_3db_hz, sorted.bandwidth_3db_hz);
  EXPECT_DOUBLE_EQ(bw.phase_lag_deg, sorted.phase_lag_deg);
}

TEST(Bandwidth3dB, APointExactlyAtMinus3dBIsInBand) {
  const Bandwidth bw = bandwidth3dB({{0.1, -1.0, 10.0}, {0.2, -3.0, 40.0}, {0.4, -6.0, 90.0}});
  EXPECT_NEAR(bw.bandwidth_3db_hz, 0.2, kRoundingTolerance);
  EXPECT_NEAR(bw.phase_lag_deg, 40.0, kRoundingTolerance);
}

TEST(Bandwidth3dB, TakesTheHighestInBandPointWhenTheGainDipsAndRecovers) {
  const Bandwidth bw =
      bandwidth3dB({{0.05, -1.0, 5.0}, {0.1, -3.5, 20.0}, {0.2, -2.0, 40.0}, {0.4, -5.0, 100.0}});
  EXPECT_DOUBLE_EQ(bw.highest_in_band_hz, 0.2);
  // A third of the way from -2 to -5 dB.
  EXPECT_NEAR(bw.bandwidth_3db_hz, std::pow(10.0, std::log10(0.2) + std::log10(2.0) / 3.0),
              kRoundingTolerance);
  EXPECT_NEAR(bw.phase_lag_deg, 60.0, kRoundingTolerance);
}

TEST(Bandwidth3dB, FlagsABandwidthAboveTheMeasuredRange) {
  const Bandwidth bw = bandwidth3dB({{0.1, -0.5, 10.0}, {0.2, -1.5, 30.0}});
  ASSERT_TRUE(bw.found);
  EXPECT_TRUE(bw.beyond_measured_range);
  EXPECT_DOUBLE_EQ(bw.bandwidth_3db_hz, 0.2);
  EXPECT_DOUBLE_EQ(bw.phase_lag_deg, 30.0);
}

TEST(ExtrapolatedBandwidth3dB, ExtendsTheLastTwoPointsSlopeInLogFrequency) {
  // -1 dB at 0.1 Hz, -2 dB at 1 Hz: -1 dB per decade reaches -3 dB at 10 Hz.
  const double bw = extrapolatedBandwidth3dB({{1.0, -2.0, 40.0}, {0.1, -1.0, 20.0}});
  EXPECT_NEAR(bw, 10.0, 10.0 * kRoundingTolerance);
}

TEST(ExtrapolatedBandwidth3dB, UsesOnlyTheTwoHighestFrequencies) {
  const double bw =
      extrapolatedBandwidth3dB({{0.01, 0.0, 1.0}, {0.1, -1.0, 20.0}, {1.0, -2.0, 40.0}});
  EXPECT_NEAR(bw, 10.0, 10.0 * kRoundingTolerance);
}

TEST(ExtrapolatedBandwidth3dB, IsInfiniteWhenTheGainDoesNotFall) {
  EXPECT_TRUE(std::isinf(extrapolatedBandwidth3dB({{0.1, -1.0, 20.0}, {0.2, -1.0, 30.0}})));
  EXPECT_TRUE(std::isinf(extrapolatedBandwidth3dB({{0.1, -1.0, 20.0}, {0.2, -0.5, 30.0}})));
}

TEST(ExtrapolatedBandwidth3dB, NeedsTwoGoodPoints) {
  EXPECT_THROW(extrapolatedBandwidth3dB({{0.1, -1.0, 20.0}}), std::invalid_argument);
  EXPECT_THROW(extrapolatedBandwidth3dB({{0.1, -1.0, 20.0}, {0.1, -2.0, 30.0}}),
               std::invalid_argument);
}

TEST(Bandwidth3dB, FindsNoneWhenTheLowestFrequencyIsAlreadyOutOfBand) {
  const Bandwidth bw = bandwidth3dB({{0.1, -3.5, 10.0}, {0.2, -2.0, 30.0}});
  EXPECT_FALSE(bw.found);
  EXPECT_TRUE(std::isnan(bw.bandwidth_3db_hz));
  EXPECT_TRUE(std::isnan(bw.phase_lag_deg));
}

TEST(Bandwidth3dB, RejectsBadPoints) {
  EXPECT_THROW(bandwidth3dB({}), std::invalid_argument);
  EXPECT_THROW(bandwidth3dB({{0.0, 0.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(bandwidth3dB({{0.1, std::nan(""), 0.0}}), std::invalid_argument);
  EXPECT_THROW(bandwidth3dB({{0.1, 0.0, 0.0}, {0.1, -1.0, 5.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::metrics
