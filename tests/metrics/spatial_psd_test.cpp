// Welch's PSD per unit distance (sim/metrics/spatial_psd) on series with
// known spectra: a sine's power lands at its frequency and sums to its
// variance; white noise is flat and sums to its variance.

#include "sim/metrics/spatial_psd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace rowsim::metrics {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(SpatialPsd, ASinesPowerIsAtItsFrequencyAndSumsToItsVariance) {
  // 20 m sampled every 5 mm (as a trace at 1 m/s and 200 Hz); 30 mm
  // amplitude at 0.8 cycles/m: variance 0.03^2 / 2.
  std::vector<double> x, y;
  for (int i = 0; i <= 4000; ++i) {
    x.push_back(0.005 * i);
    y.push_back(0.03 * std::sin(2.0 * kPi * 0.8 * x.back()));
  }
  const SpatialPsd psd = welchPsd(x, y);
  EXPECT_EQ(psd.segments, 2u);  // 20 m in 10.24 m segments, half-overlapping
  EXPECT_NEAR(psd.resolution_cpm, 1.0 / 10.24, 1e-12);
  std::size_t peak = 0;
  for (std::size_t k = 1; k < psd.density_m2_cpm.size(); ++k) {
    if (psd.density_m2_cpm[k] > psd.density_m2_cpm[peak]) peak = k;
  }
  EXPECT_NEAR(psd.frequency_cpm[peak], 0.8, psd.resolution_cpm / 2 + 1e-12);
  // The Hann window leaks a sine between bins into its neighbours (and
  // about 1 % beyond): the band around it holds its variance to 3 %.
  const double variance = 0.03 * 0.03 / 2.0;
  EXPECT_NEAR(bandVariance(psd, 0.3, 1.3), variance, 0.03 * variance);
  EXPECT_LT(bandVariance(psd, 2.0, 25.0), 1e-3 * variance);
}

TEST(SpatialPsd, WhiteNoiseIsFlatAndSumsToItsVariance) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> x, y;
  for (int i = 0; i <= 50000; ++i) {
    x.push_back(0.02 * i);
    y.push_back(noise(rng));
  }
  const SpatialPsd psd = welchPsd(x, y);
  // 1 km in 10.24 m segments: 194 averaged, each bin to about 7 %.
  const double total = bandVariance(psd, 0.0, 26.0);
  EXPECT_NEAR(total, 1e-4, 0.02e-4);
  const double flat = 1e-4 / 25.0;  // variance over the 0-25 cycles/m band
  for (std::size_t k = 1; k + 1 < psd.density_m2_cpm.size(); ++k) {
    EXPECT_NEAR(psd.density_m2_cpm[k], flat, 0.35 * flat) << psd.frequency_cpm[k];
  }
}

TEST(SpatialPsd, AnOffsetIsKeptInTheLowestBins) {
  // A 40 mm offset with a 10 mm sine at 2 cycles/m: mean square 40^2 +
  // 10^2 / 2 mm^2, the offset's in the two lowest bins (the Hann window's
  // main lobe) and the sine's at 2 cycles/m.
  std::vector<double> x, y;
  for (int i = 0; i <= 4000; ++i) {
    x.push_back(0.005 * i);
    y.push_back(0.04 + 0.01 * std::sin(2.0 * kPi * 2.0 * x.back()));
  }
  const SpatialPsd psd = welchPsd(x, y);
  EXPECT_NEAR(bandVariance(psd, 0.0, 0.15), 0.04 * 0.04, 1e-3 * 0.04 * 0.04);
  EXPECT_NEAR(bandVariance(psd, 1.5, 2.5), 0.01 * 0.01 / 2.0, 0.03 * 0.01 * 0.01 / 2.0);
}

TEST(SpatialPsd, ASeriesShorterThanASegmentIsRefused) {
  EXPECT_THROW(welchPsd({0.0, 1.0, 2.0}, {0.0, 0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::metrics
