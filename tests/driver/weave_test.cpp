// Tests of sim/driver/weave: the tabulated lateral profile and the seeded
// human weave: its normalised RMS, its determinism, its autocorrelation
// against the analytic one of a twice-filtered Gauss-Markov process, and its
// stationarity.

#include "sim/driver/weave.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace rowsim::driver {
namespace {

// Interpolation of a few values of order 1: rounding only [m].
constexpr double kExact_m = 1e-15;

TEST(LateralProfile, InterpolatesLinearlyBetweenPoints) {
  const LateralProfile profile(1.0, 0.5, {0.0, 1.0, 3.0, 2.0});  // at x = 1, 1.5, 2, 2.5
  EXPECT_NEAR(profile.y_m(1.0), 0.0, kExact_m);
  EXPECT_NEAR(profile.y_m(1.25), 0.5, kExact_m);
  EXPECT_NEAR(profile.y_m(1.5), 1.0, kExact_m);
  EXPECT_NEAR(profile.y_m(1.6), 1.4, kExact_m * 4);
  EXPECT_NEAR(profile.y_m(2.0), 3.0, kExact_m);
  EXPECT_NEAR(profile.y_m(2.375), 2.25, kExact_m * 4);
  EXPECT_NEAR(profile.y_m(2.5), 2.0, kExact_m);
  EXPECT_EQ(profile.x0_m(), 1.0);
  EXPECT_EQ(profile.spacing_m(), 0.5);
  EXPECT_EQ(profile.values().size(), 4u);
}

TEST(LateralProfile, HoldsTheEndValuesBeyondTheEnds) {
  const LateralProfile profile(1.0, 0.5, {0.25, 1.0, 3.0, 2.0});
  EXPECT_EQ(profile.y_m(0.99), 0.25);
  EXPECT_EQ(profile.y_m(-100.0), 0.25);
  EXPECT_EQ(profile.y_m(2.51), 2.0);
  EXPECT_EQ(profile.y_m(1e6), 2.0);
}

TEST(LateralProfile, RejectsFewerThanTwoPointsOrANonPositiveSpacing) {
  EXPECT_THROW(LateralProfile(0.0, 0.1, {1.0}), std::invalid_argument);
  EXPECT_THROW(LateralProfile(0.0, 0.1, {}), std::invalid_argument);
  EXPECT_THROW(LateralProfile(0.0, 0.0, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(LateralProfile(0.0, -0.1, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(LateralProfile(0.0, std::numeric_limits<double>::quiet_NaN(), {1.0, 2.0}),
               std::invalid_argument);
}

WeaveParams weave(double rms_m, double correlation_m, double drift_fraction) {
  WeaveParams p;
  p.rms_m = rms_m;
  p.correlation_m = correlation_m;
  p.drift_fraction = drift_fraction;
  return p;
}

// RMS of the tabulated points whose x lies in [begin, end]. The window's
// ends are put half-way between points so that no rounding decides which
// points count.
double tableRms(const LateralProfile& profile, double begin_m, double end_m) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < profile.values().size(); ++i) {
    const double x = profile.x0_m() + static_cast<double>(i) * profile.spacing_m();
    if (x < begin_m || x > end_m) continue;
    sum += profile.values()[i] * profile.values()[i];
    ++n;
  }
  return std::sqrt(sum / n);
}

TEST(Weave, RmsOverTheNormalisationWindowIsTheRequestedRms) {
  // Normalisation is one division: exact to rounding, relative.
  constexpr double kRelative = 1e-9;
  for (const std::uint64_t seed : {1u, 2u, 99u}) {
    for (const double rms_m : {0.02, 0.05, 0.10}) {
      const LateralProfile w = makeWeave(weave(rms_m, 4.0, 0.5), 0.0, 30.0, 5.025, 25.025, seed);
      EXPECT_NEAR(tableRms(w, 5.025, 25.025), rms_m, kRelative * rms_m) << "seed " << seed;
      // Tabulated over the whole range asked for.
      EXPECT_EQ(w.x0_m(), 0.0);
      EXPECT_GE(w.x0_m() + static_cast<double>(w.values().size() - 1) * w.spacing_m(), 30.0);
    }
  }
}

TEST(Weave, IsDeterministicPerSeedAndDiffersBetweenSeeds) {
  const WeaveParams p = weave(0.05, 4.0, 0.5);
  const LateralProfile a = makeWeave(p, 0.0, 30.0, 5.0, 25.0, 17);
  const LateralProfile b = makeWeave(p, 0.0, 30.0, 5.0, 25.0, 17);
  EXPECT_EQ(a.values(), b.values());
  const LateralProfile c = makeWeave(p, 0.0, 30.0, 5.0, 25.0, 18);
  ASSERT_EQ(a.values().size(), c.values().size());
  double difference_squares = 0;
  for (std::size_t i = 0; i < a.values().size(); ++i) {
    difference_squares += std::pow(a.values()[i] - c.values()[i], 2);
  }
  // Two independent weaves of RMS 50 mm differ by about sqrt(2) * 50 mm RMS;
  // require at least a fifth of that (30 m is only a few drift lengths).
  constexpr double kIndependentDifference_m = 0.2 * 1.41421356 * 0.05;
  EXPECT_GT(std::sqrt(difference_squares / a.values().size()), kIndependentDifference_m);
}

// Autocorrelation (about the mean) of the tabulated values at lag k points,
// averaged over seeds.
double autocorrelation(const std::vector<LateralProfile>& profiles, std::size_t lag) {
  double sum_products = 0;
  double sum_squares = 0;
  for (const LateralProfile& p : profiles) {
    const std::vector<double>& v = p.values();
    double mean = 0;
    for (const double y : v) mean += y;
    mean /= static_cast<double>(v.size());
    for (std::size_t i = 0; i + lag < v.size(); ++i)
      sum_products += (v[i] - mean) * (v[i + lag] - mean);
    for (const double y : v) sum_squares += (y - mean) * (y - mean);
  }
  return sum_products / sum_squares;
}

// A Gauss-Markov process filtered twice with correlation length L (a
// critically damped second-order filter of white noise) has the
// autocorrelation (1 + |tau| / L) exp(-|tau| / L).
double twiceFilteredCorrelation(double tau_m, double correlation_m) {
  const double u = std::abs(tau_m) / correlation_m;
  return (1.0 + u) * std::exp(-u);
}

TEST(Weave, AutocorrelationDecaysOverTheCorrelationLength) {
  // Long records (2 km, 5 seeds) so that the estimate is good: Bartlett's
  // formula gives a std-dev of the estimated autocorrelation of about
  // sqrt(2.5 L / length) = 0.016 for L = 1 m; 0.08 is five of those.
  constexpr double kStatistical = 0.08;
  constexpr double kL_m = 1.0;
  std::vector<LateralProfile> wander_only;
  std::vector<LateralProfile> with_drift;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    wander_only.push_back(makeWeave(weave(0.05, kL_m, 0.0), 0.0, 2000.0, 0.0, 2000.0, seed));
    with_drift.push_back(makeWeave(weave(0.05, kL_m, 0.5), 0.0, 2000.0, 0.0, 2000.0, seed));
  }
  const double spacing_m = wander_only.front().spacing_m();
  for (const double tau_m : {0.5, 1.0, 2.0, 4.0, 8.0}) {
    const auto lag = static_cast<std::size_t>(std::lround(tau_m / spacing_m));
    // Wander alone: correlation length L.
    EXPECT_NEAR(autocorrelation(wander_only, lag), twiceFilteredCorrelation(tau_m, kL_m),
                kStatistical)
        << "lag " << tau_m << " m, wander only";
    // Half the variance in a drift of correlation length 4 L: four times
    // fewer independent stretches, twice the statistical error.
    constexpr double kStatisticalWithDrift = 2.0 * kStatistical;
    const double mixed = 0.5 * twiceFilteredCorrelation(tau_m, kL_m) +
                         0.5 * twiceFilteredCorrelation(tau_m, 4.0 * kL_m);
    EXPECT_NEAR(autocorrelation(with_drift, lag), mixed, kStatisticalWithDrift)
        << "lag " << tau_m << " m, with drift";
  }
  // "Decays over roughly the correlation length": 2 / e = 74 % left after
  // L, 6 / e^5 = 4 % after 5 L; the bounds add the statistical error.
  constexpr double kAfterOneLength = 0.74 + kStatistical;
  constexpr double kAfterFiveLengths = 0.04 + kStatistical;
  EXPECT_LT(autocorrelation(wander_only, static_cast<std::size_t>(std::lround(kL_m / spacing_m))),
            kAfterOneLength);
  EXPECT_LT(
      autocorrelation(wander_only, static_cast<std::size_t>(std::lround(5 * kL_m / spacing_m))),
      kAfterFiveLengths);
}

TEST(Weave, IsStationaryFromItsFirstMetre) {
  // weave.cpp promises to start the process "in steady state rather than at
  // zero, so the run does not begin with a transient the driver never had".
  // A stationary Gaussian process is time-reversible, so over many seeds the
  // weave must be as large at the start of the profile as at its end (the
  // RMS is normalised over the whole profile, so both ends are treated
  // alike). 400 seeds estimate a mean square to about 7 %, a RMS to 4 %;
  // the bound allows for the normalisation's heavier tails.
  constexpr double kRatioLow = 0.75;
  constexpr double kRatioHigh = 1.0 / kRatioLow;
  constexpr int kSeeds = 400;
  const WeaveParams p = weave(0.05, 4.0, 0.5);
  double start_squares = 0;
  double end_squares = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const LateralProfile w = makeWeave(p, 0.0, 40.0, 0.0, 40.0, static_cast<std::uint64_t>(seed));
    for (const double d_m : {0.0, 1.0}) {
      start_squares += std::pow(w.y_m(d_m), 2);
      end_squares += std::pow(w.y_m(40.0 - d_m), 2);
    }
  }
  const double ratio = std::sqrt(start_squares / end_squares);
  EXPECT_GT(ratio, kRatioLow) << "RMS over seeds in the first metre / in the last metre";
  EXPECT_LT(ratio, kRatioHigh);
}

}  // namespace
}  // namespace rowsim::driver
