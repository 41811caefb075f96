#include "sim/field/gaussian_random_field.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/field/field_statistics.hpp"

namespace rowsim::field {
namespace {

using stats::autocorrelation;
using stats::mean;
using stats::rms;

// 4 m x 2 m at 5 mm, the terrain's default spacing and roughness.
constexpr int kNx = 801;
constexpr int kNy = 401;
constexpr double kSpacing_m = 0.005;
constexpr double kRms_m = 0.004;
constexpr double kCorrelation_m = 0.03;
constexpr int kCorrelationCells = 6;  // kCorrelation_m / kSpacing_m

// The field has the RMS in expectation: 4 m x 2 m at a 30 mm correlation
// length hold about 2,800 correlation areas (pi l^2), so the sample mean
// scatters by about 1.9 % of the RMS and the sample RMS by about 1 %; the
// tolerances are 4-5 of those.
constexpr double kRmsRelativeTolerance = 0.05;
constexpr double kMeanRelativeTolerance = 0.08;
// Sample autocorrelations on this grid scattered by a standard deviation of
// 0.003 at half a correlation length, 0.008 at one and 0.012 at two (over
// 20 seeds); the tolerances are 4-5 of those.
constexpr double kAcfToleranceHalf = 0.015;
constexpr double kAcfToleranceOne = 0.04;
constexpr double kAcfToleranceTwo = 0.055;
// A Gaussian puts 68.27 % of its values within one standard deviation; the
// sample fraction of 320 k correlated values scatters by well under 1 %.
constexpr double kWithinOneSigma = 0.6827;
constexpr double kWithinOneSigmaTolerance = 0.015;

double gaussianAcf(double lag_m) {
  return std::exp(-(lag_m * lag_m) / (kCorrelation_m * kCorrelation_m));
}

TEST(GaussianRandomField, HasZeroMeanAndTheRms) {
  const std::vector<float> z =
      gaussianRandomField(SampleWindow{0, 0, kNx, kNy}, kSpacing_m, kRms_m, kCorrelation_m, 7);
  ASSERT_EQ(z.size(), static_cast<std::size_t>(kNx) * kNy);
  EXPECT_NEAR(rms(z), kRms_m, kRmsRelativeTolerance * kRms_m);
  EXPECT_NEAR(mean(z), 0.0, kMeanRelativeTolerance * kRms_m);
}

TEST(GaussianRandomField, AutocorrelationFollowsTheGaussianModelAlongBothAxes) {
  const std::vector<float> z =
      gaussianRandomField(SampleWindow{0, 0, kNx, kNy}, kSpacing_m, kRms_m, kCorrelation_m, 11);
  struct Lag {
    int cells;
    double tolerance;
  };
  for (const Lag lag :
       {Lag{kCorrelationCells / 2, kAcfToleranceHalf}, Lag{kCorrelationCells, kAcfToleranceOne},
        Lag{2 * kCorrelationCells, kAcfToleranceTwo}}) {
    const double expected = gaussianAcf(lag.cells * kSpacing_m);
    EXPECT_NEAR(autocorrelation(z, kNx, kNy, lag.cells, 0), expected, lag.tolerance)
        << "x lag " << lag.cells;
    EXPECT_NEAR(autocorrelation(z, kNx, kNy, 0, lag.cells), expected, lag.tolerance)
        << "y lag " << lag.cells;
  }
}

TEST(GaussianRandomField, HeightsAreNormallyDistributed) {
  const std::vector<float> z =
      gaussianRandomField(SampleWindow{0, 0, kNx, kNy}, kSpacing_m, kRms_m, kCorrelation_m, 3);
  std::size_t within = 0;
  for (const float v : z) within += std::abs(v) < kRms_m ? 1 : 0;
  EXPECT_NEAR(static_cast<double>(within) / z.size(), kWithinOneSigma, kWithinOneSigmaTolerance);
}

TEST(GaussianRandomField, SameSeedSameFieldOtherSeedOtherField) {
  const auto a =
      gaussianRandomField(SampleWindow{0, 0, 200, 100}, kSpacing_m, kRms_m, kCorrelation_m, 42);
  EXPECT_EQ(
      a, gaussianRandomField(SampleWindow{0, 0, 200, 100}, kSpacing_m, kRms_m, kCorrelation_m, 42));
  EXPECT_NE(
      a, gaussianRandomField(SampleWindow{0, 0, 200, 100}, kSpacing_m, kRms_m, kCorrelation_m, 43));
}

TEST(GaussianRandomField, ZeroRmsIsFlat) {
  for (const float v :
       gaussianRandomField(SampleWindow{0, 0, 50, 20}, kSpacing_m, 0.0, kCorrelation_m, 1))
    EXPECT_EQ(v, 0.0f);
}

TEST(GaussianRandomField, AnyTwoWindowsAgreeBitForBitWhereTheyOverlap) {
  const SampleWindow whole{-40, -10, 300, 120};
  const auto all = gaussianRandomField(whole, kSpacing_m, kRms_m, kCorrelation_m, 5);
  // Windows of odd sizes and offsets (a Box-Muller pair split between two),
  // and one that starts below zero.
  for (const SampleWindow part : {SampleWindow{-40, -10, 300, 120}, SampleWindow{-39, -3, 7, 50},
                                  SampleWindow{101, 60, 150, 50}, SampleWindow{0, 0, 1, 1}}) {
    const auto some = gaussianRandomField(part, kSpacing_m, kRms_m, kCorrelation_m, 5);
    for (int iy = 0; iy < part.ny; ++iy) {
      for (int ix = 0; ix < part.nx; ++ix) {
        const auto in_whole = static_cast<std::size_t>((part.iy0 + iy - whole.iy0) * whole.nx +
                                                       (part.ix0 + ix - whole.ix0));
        ASSERT_EQ(some[static_cast<std::size_t>(iy) * part.nx + ix], all[in_whole])
            << "window at " << part.ix0 << ", " << part.iy0 << ": sample " << ix << ", " << iy;
      }
    }
  }
}

// The groove's processes along the row: the same Gaussian model along one
// line. 40 000 samples of a 0.1 m correlation at 5 mm hold about 2000
// correlation lengths, so the sample RMS is within 5 % and the sample
// correlation within 0.08 (about three standard errors each).
TEST(GaussianRandomProcess, HasTheRmsAndTheGaussianCorrelation) {
  const double spacing_m = 0.005, rms_m = 0.010, correlation_m = 0.1;
  const std::vector<float> v = gaussianRandomProcess(0, 40000, spacing_m, rms_m, correlation_m, 7);
  double sum = 0.0, sum2 = 0.0;
  for (const float x : v) sum += x, sum2 += static_cast<double>(x) * x;
  const double mean = sum / v.size();
  EXPECT_NEAR(std::sqrt(sum2 / v.size() - mean * mean), rms_m, 0.05 * rms_m);
  // At one correlation length the correlation falls to 1/e (0.37).
  const std::size_t lag = static_cast<std::size_t>(correlation_m / spacing_m);
  double c = 0.0;
  for (std::size_t i = 0; i + lag < v.size(); ++i) c += (v[i] - mean) * (v[i + lag] - mean);
  c /= static_cast<double>(v.size() - lag);
  EXPECT_NEAR(c / (sum2 / v.size() - mean * mean), std::exp(-1.0), 0.08);
}

TEST(GaussianRandomProcess, AnyTwoWindowsAgreeBitForBitWhereTheyOverlap) {
  const std::vector<float> whole = gaussianRandomProcess(-300, 2000, 0.005, 0.01, 0.5, 3);
  const std::vector<float> part = gaussianRandomProcess(450, 700, 0.005, 0.01, 0.5, 3);
  for (std::size_t i = 0; i < part.size(); ++i) ASSERT_EQ(part[i], whole[i + 750]) << i;
  EXPECT_NE(gaussianRandomProcess(0, 10, 0.005, 0.01, 0.5, 4)[5],
            gaussianRandomProcess(0, 10, 0.005, 0.01, 0.5, 3)[5]);
  for (const float x : gaussianRandomProcess(0, 10, 0.005, 0.0, 0.5, 3)) EXPECT_EQ(x, 0.0f);
}

}  // namespace
}  // namespace rowsim::field
