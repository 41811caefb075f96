#pragma once
// Stationary Gaussian random fields on a regular grid: the roughness of a
// harrowed soil surface.

#include <cstdint>
#include <vector>

namespace rowsim::field {

// A zero-mean Gaussian random field on nx x ny samples `spacing_m` apart,
// row-major with x fastest (the HeightGrid layout) [m]. Its autocorrelation
// is the Gaussian model of surface roughness,
//   C(r) = rms^2 exp(-r^2 / correlation_length^2),
// so the correlation falls to 1/e at a lag of one correlation length.
//
// Method: white Gaussian noise convolved with a separable Gaussian kernel of
// standard deviation correlation_length / 2 (the convolution of two such
// kernels gives exactly the C(r) above), truncated at 3 standard deviations
// (0.3 % of its weight lost). The noise is drawn on a grid padded by the
// kernel radius, so the field is as stationary at its edges as inside. The
// result is shifted and scaled so that the sample mean is 0 and the sample
// RMS is exactly `rms_m` (to float rounding).
//
// Cost: one normal draw per padded sample plus 2 * (2 * radius + 1)
// multiply-adds per sample, radius = ceil(1.5 * correlation_length /
// spacing): 19 taps per axis for 30 mm at 5 mm. Correlation lengths below
// about one spacing cannot be resolved; callers check that.
// Requires nx, ny >= 1, spacing_m > 0, rms_m >= 0, correlation_length_m > 0.
std::vector<float> gaussianRandomField(int nx, int ny, double spacing_m, double rms_m,
                                       double correlation_length_m, std::uint64_t seed);

}  // namespace rowsim::field
