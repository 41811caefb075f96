#include "sim/metrics/dwell.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "synthetic_signals.hpp"

namespace rowsim::metrics {
namespace {

// A speed series at 10 Hz: samples 0-9 still, 10-14 moving, 15-29 still.
std::vector<double> speedWithOneMove() {
  std::vector<double> v(30, 0.001);
  for (std::size_t i = 10; i < 15; ++i) v[i] = 0.05;
  return v;
}

TEST(FindDwells, FindsTheRunsOnEitherSideOfAMove) {
  const std::vector<double> t = test::uniformTimes(10.0, 2.9);
  const std::vector<Dwell> dwells = findDwells(t, speedWithOneMove(), 0.005, 0.5, 0.0);
  ASSERT_EQ(dwells.size(), 2u);
  EXPECT_EQ(dwells[0].first, 0u);
  EXPECT_EQ(dwells[0].last, 9u);
  EXPECT_EQ(dwells[1].first, 15u);
  EXPECT_EQ(dwells[1].last, 29u);
  constexpr double kRoundingTolerance = 1e-12;  // a difference of two times
  EXPECT_NEAR(dwells[1].durationS(), 1.4, kRoundingTolerance);
}

TEST(FindDwells, DropsRunsShorterThanTheMinimum) {
  const std::vector<double> t = test::uniformTimes(10.0, 2.9);
  // The first run lasts 0.9 s, the second 1.4 s.
  const std::vector<Dwell> dwells = findDwells(t, speedWithOneMove(), 0.005, 1.0, 0.0);
  ASSERT_EQ(dwells.size(), 1u);
  EXPECT_EQ(dwells[0].first, 15u);
}

TEST(FindDwells, MergesAcrossGapsShorterThanTheMergeGap) {
  const std::vector<double> t = test::uniformTimes(10.0, 2.9);
  // The move spans 0.6 s from the last still sample to the next still one.
  EXPECT_EQ(findDwells(t, speedWithOneMove(), 0.005, 0.5, 0.55).size(), 2u);
  const std::vector<Dwell> merged = findDwells(t, speedWithOneMove(), 0.005, 0.5, 0.65);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(merged[0].first, 0u);
  EXPECT_EQ(merged[0].last, 29u);
}

TEST(FindDwells, TreatsTheSignOfTheSpeedAlike) {
  const std::vector<double> t = test::uniformTimes(10.0, 0.9);
  const std::vector<double> v{-0.004, 0.004, -0.004, 0.004, -0.006,
                              -0.004, 0.004, 0.004,  0.004, 0.004};
  const std::vector<Dwell> dwells = findDwells(t, v, 0.005, 0.3, 0.0);
  ASSERT_EQ(dwells.size(), 2u);
  EXPECT_EQ(dwells[0].last, 3u);
  EXPECT_EQ(dwells[1].first, 5u);
}

TEST(FindDwells, RejectsBadInput) {
  EXPECT_THROW(findDwells({0.0, 1.0}, {0.0}, 0.005, 0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(findDwells({0.0, 1.0}, {0.0, 0.0}, 0.0, 0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(findDwells({0.0, 1.0}, {0.0, 0.0}, 0.005, -0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(findDwells({0.0, 0.0}, {0.0, 0.0}, 0.005, 0.1, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::metrics
