#pragma once
// Stationary Gaussian random fields on a regular grid: the roughness of a
// harrowed soil surface.

#include <cstdint>
#include <vector>

namespace rowsim::field {

// A rectangle of samples of an unbounded grid, by the global index of its
// first sample and its size: ix0 .. ix0 + nx - 1 along x, likewise y.
struct SampleWindow {
  std::int64_t ix0 = 0;  // global index of the first column [-]
  std::int64_t iy0 = 0;  // global index of the first row [-]
  int nx = 0;            // columns [-, >= 1]
  int ny = 0;            // rows [-, >= 1]
};

// The window's samples of one zero-mean Gaussian random field that covers
// the whole unbounded grid, samples `spacing_m` apart, row-major with x
// fastest (the HeightGrid layout) [m]. Its autocorrelation is the Gaussian
// model of surface roughness,
//   C(r) = rms^2 exp(-r^2 / correlation_length^2),
// so the correlation falls to 1/e at a lag of one correlation length.
//
// Method: white Gaussian noise convolved with a separable Gaussian kernel of
// standard deviation correlation_length / 2 (the convolution of two such
// kernels gives exactly the C(r) above), truncated at 3 standard deviations
// (0.3 % of its weight lost) and scaled so that the result has variance
// rms^2 exactly in expectation. The noise of each sample is a function of
// the seed and the sample's global index alone (a counter-based draw, not a
// sequence), and every output sample is summed in the same order, so any
// two windows agree bit for bit where they overlap: a field generated in
// tiles equals the field generated whole.
//
// Cost: one normal draw per sample of the window padded by the kernel
// radius plus 2 * (2 * radius + 1) multiply-adds per sample, radius =
// ceil(1.5 * correlation_length / spacing): 37 taps per axis for 60 mm at
// 5 mm. Correlation lengths below about one spacing cannot be resolved;
// callers check that. Requires nx, ny >= 1, spacing_m > 0, rms_m >= 0,
// correlation_length_m > 0.
std::vector<float> gaussianRandomField(const SampleWindow& window, double spacing_m, double rms_m,
                                       double correlation_length_m, std::uint64_t seed);

// Samples ix0 .. ix0 + n - 1 of one zero-mean stationary Gaussian random
// process along a line, samples `spacing_m` apart [m]: the same Gaussian
// autocorrelation C(r) = rms^2 exp(-r^2 / correlation_length^2), by the same
// counter-based white noise convolved with the same kernel along one axis,
// so that any two windows agree bit for bit where they overlap. Cost: n + 2
// radius normal draws and n (2 radius + 1) multiply-adds, radius =
// ceil(1.5 correlation_length / spacing): how a groove's shape varies along
// the row over metres without a field's cost per row. Requires n >= 1,
// spacing_m > 0, rms_m >= 0, correlation_length_m > 0.
std::vector<float> gaussianRandomProcess(std::int64_t ix0, int n, double spacing_m, double rms_m,
                                         double correlation_length_m, std::uint64_t seed);

}  // namespace rowsim::field
