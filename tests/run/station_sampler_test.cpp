// Tests of sim/run/station_sampler: stations at exact multiples of the
// spacing, read by linear interpolation between physics steps of any size,
// and the thesis's RMS / max statistics of a sine sampled at the stations
// (sim/metrics errorStats) against the analytic RMS of a sampled sine.

#include "sim/run/station_sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sim/metrics/series.hpp"

namespace rowsim::run {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Station positions and linear interpolation of linear functions: a few
// double operations on values of order 10 m [m].
constexpr double kExact_m = 1e-12;

// The travel speed the feeds assume: the time is x / speed [m/s].
constexpr double kSpeed_m_s = 2.0;

// Feeds the sampler from x_begin to x_end in steps drawn from [min, max];
// the offsets are given by two functions of x.
template <typename F, typename G>
void feed(StationSampler& sampler, double x_begin, double x_end, double step_min, double step_max,
          F tractor, G implement, unsigned seed = 5) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(step_min, step_max);
  for (double x = x_begin; x <= x_end; x += step(rng)) {
    sampler.add(x, x / kSpeed_m_s, tractor(x), implement(x));
  }
  sampler.add(x_end, x_end / kSpeed_m_s, tractor(x_end), implement(x_end));
}

TEST(StationSampler, TwentyMetresAtTwentyCentimetresAreOneHundredAndOneStations) {
  StationSampler sampler(5.0, 20.0, 0.2);
  feed(
      sampler, 4.0, 26.0, 0.001, 0.003, [](double) { return 0.0; }, [](double) { return 0.0; });
  ASSERT_EQ(sampler.stations().size(), 101u);
  for (std::size_t i = 0; i < 101; ++i) {
    // Distances from the run's start, each i * spacing: no accumulated drift.
    EXPECT_NEAR(sampler.stations()[i].distance_m, static_cast<double>(i) * 0.2, kExact_m);
  }
  EXPECT_NEAR(sampler.stations().back().distance_m, 20.0, kExact_m);
}

TEST(StationSampler, InterpolatesLinearlyBetweenStepsOfAnySize) {
  // Linear offsets are reproduced exactly by linear interpolation, whatever
  // the steps: smaller than the spacing, larger (several stations in one
  // step) or mixed.
  const auto tractor = [](double x) { return 0.03 - 0.002 * x; };
  const auto implement = [](double x) { return -0.01 + 0.0005 * x; };
  for (const auto& [step_min, step_max] : {std::pair{0.0005, 0.0015}, std::pair{0.05, 0.15},
                                           std::pair{0.3, 0.9}, std::pair{0.001, 1.3}}) {
    StationSampler sampler(5.0, 20.0, 0.2);
    feed(sampler, 4.9, 25.0, step_min, step_max, tractor, implement);
    ASSERT_EQ(sampler.stations().size(), 101u) << "steps " << step_min << ".." << step_max;
    for (std::size_t i = 0; i < 101; ++i) {
      const double x = 5.0 + static_cast<double>(i) * 0.2;
      const StationRow& row = sampler.stations()[i];
      EXPECT_NEAR(row.tractor_offset_m, tractor(x), kExact_m) << "station " << i;
      EXPECT_NEAR(row.implement_offset_m, implement(x), kExact_m) << "station " << i;
      EXPECT_NEAR(row.t_s, x / kSpeed_m_s, kExact_m) << "station " << i;  // time is linear too
    }
  }
}

TEST(StationSampler, CurvedOffsetsAreReadToTheInterpolationErrorBound) {
  // Linear interpolation over a step h misses a curve by at most
  // h^2 / 8 * max|f''|; for 0.5 m steps of a 30 mm sine of 4 m wavelength,
  // 0.25 / 8 * 0.03 * (2 pi / 4)^2 = 2.3 mm.
  constexpr double kAmplitude_m = 0.03;
  constexpr double kWavelength_m = 4.0;
  constexpr double kStep_m = 0.5;
  const double k = 2.0 * kPi / kWavelength_m;
  const double bound_m = kStep_m * kStep_m / 8.0 * kAmplitude_m * k * k;
  const auto f = [&](double x) { return kAmplitude_m * std::sin(k * x); };
  StationSampler sampler(5.0, 20.0, 0.2);
  feed(sampler, 4.9, 25.0, 0.1, kStep_m, f, f);
  ASSERT_EQ(sampler.stations().size(), 101u);
  double worst_m = 0;
  for (std::size_t i = 0; i < 101; ++i) {
    const double x = 5.0 + static_cast<double>(i) * 0.2;
    worst_m = std::max(worst_m, std::abs(sampler.stations()[i].tractor_offset_m - f(x)));
  }
  EXPECT_LE(worst_m, bound_m);
  EXPECT_GT(worst_m, 0.0);  // the steps really were coarse
}

TEST(StationSampler, CompletesAtTheLastStationAndAddsNoMore) {
  StationSampler sampler(5.0, 20.0, 0.2);
  EXPECT_FALSE(sampler.complete());
  sampler.add(4.99, 0.0, 0.0, 0.0);
  sampler.add(24.9, 1.0, 0.0, 0.0);
  EXPECT_FALSE(sampler.complete());
  EXPECT_EQ(sampler.stations().size(), 100u);  // 5.0 .. 24.8 m
  sampler.add(25.0, 1.1, 0.0, 0.0);            // the last station exactly
  EXPECT_TRUE(sampler.complete());
  EXPECT_EQ(sampler.stations().size(), 101u);
  sampler.add(30.0, 1.2, 0.0, 0.0);
  EXPECT_TRUE(sampler.complete());
  EXPECT_EQ(sampler.stations().size(), 101u);
}

TEST(StationSampler, NonWholeLengthKeepsTheLastWholeStation) {
  // floor(20.1 / 0.2) + 1 = 101 stations: 20.1 m reaches no further one.
  StationSampler sampler(0.0, 20.1, 0.2);
  feed(
      sampler, -0.1, 21.0, 0.01, 0.02, [](double) { return 0.0; }, [](double) { return 0.0; });
  EXPECT_EQ(sampler.stations().size(), 101u);
  // 0.3 m at 0.1 m spacing is 3.0000000000000004 spacings or 2.9999999999999996:
  // either way 4 stations.
  StationSampler short_run(0.0, 0.3, 0.1);
  feed(
      short_run, -0.1, 1.0, 0.01, 0.02, [](double) { return 0.0; }, [](double) { return 0.0; });
  EXPECT_EQ(short_run.stations().size(), 4u);
}

TEST(StationSampler, SampledSineHasTheAnalyticRmsAndMax) {
  // A 50 mm sine of 4 m wavelength starting at the run's start, at stations
  // every 0.2 m over 20 m: x_i = 0.2 i, i = 0..100. The sum of
  // sin^2(pi i / 10) over i = 0..99 (five whole periods, 100 samples) is 50,
  // and i = 100 adds sin^2(10 pi) = 0, so
  //   RMS = A sqrt(50 / 101),  max |e| = A (at i = 5, 25, ...),
  // while the continuous sine's RMS would be A / sqrt(2).
  constexpr double kAmplitude_m = 0.05;
  constexpr double kWavelength_m = 4.0;
  const double k = 2.0 * kPi / kWavelength_m;
  const double start_x_m = 5.0;
  const auto sine = [&](double x) { return kAmplitude_m * std::sin(k * (x - start_x_m)); };
  StationSampler sampler(start_x_m, 20.0, 0.2);
  // 1 m/s at 1 kHz: 1 mm steps; interpolation misses the sine by at most
  // (1 mm)^2 / 8 * A k^2 = 1.5e-8 m.
  feed(sampler, 4.9, 25.1, 0.001, 0.001, sine, [](double) { return 0.0; });
  const double kInterpolation_m = 0.001 * 0.001 / 8.0 * kAmplitude_m * k * k;
  ASSERT_EQ(sampler.stations().size(), 101u);
  std::vector<double> offsets;
  for (const StationRow& row : sampler.stations()) offsets.push_back(row.tractor_offset_m);
  const metrics::ErrorStats stats = metrics::errorStats(offsets);
  EXPECT_EQ(stats.count, 101u);
  EXPECT_NEAR(stats.rms, kAmplitude_m * std::sqrt(50.0 / 101.0), kInterpolation_m);
  EXPECT_NEAR(stats.max_abs, kAmplitude_m, kInterpolation_m);
  EXPECT_NEAR(stats.max, kAmplitude_m, kInterpolation_m);
  EXPECT_NEAR(stats.min, -kAmplitude_m, kInterpolation_m);
  // Whole periods plus a zero: the mean is zero to the interpolation error.
  EXPECT_NEAR(stats.mean, 0.0, kInterpolation_m);
}

}  // namespace
}  // namespace rowsim::run
