#include "sim/field/gaussian_random_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "sim/core/seeds.hpp"

namespace rowsim::field {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// Samples of a Gaussian of standard deviation sigma_cells at -radius..radius,
// scaled to unit sum of squares so that filtering unit white noise along one
// axis keeps unit variance (float sums stay of order 1).
std::vector<float> gaussianKernel(double sigma_cells, int radius) {
  std::vector<double> weights(static_cast<std::size_t>(2 * radius + 1));
  double sum_of_squares = 0.0;
  for (int k = -radius; k <= radius; ++k) {
    const double w = std::exp(-0.5 * k * k / (sigma_cells * sigma_cells));
    weights[static_cast<std::size_t>(k + radius)] = w;
    sum_of_squares += w * w;
  }
  std::vector<float> kernel;
  kernel.reserve(weights.size());
  for (const double w : weights)
    kernel.push_back(static_cast<float>(w / std::sqrt(sum_of_squares)));
  return kernel;
}

// Unit white noise of row iy at columns ix0 .. ix0 + out.size() - 1. Columns
// 2p and 2p + 1 share one Box-Muller pair, drawn from the hash of (seed, iy,
// p) alone (two's complement keeps the pairs aligned below zero too).
void noiseRow(std::uint64_t seed, std::int64_t iy, std::int64_t ix0, std::vector<float>& out) {
  const std::uint64_t row_key = mixSeed(seed, static_cast<std::uint64_t>(iy));
  std::uint64_t cached_pair = ~std::uint64_t{0};
  float even = 0.0f, odd = 0.0f;  // the cached pair's two normals
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto ix = static_cast<std::uint64_t>(ix0 + static_cast<std::int64_t>(i));
    if ((ix >> 1) != cached_pair) {
      cached_pair = ix >> 1;
      const std::uint64_t h = mixSeed(row_key, cached_pair);
      const double u1 = static_cast<double>((h >> 11) + 1) * 0x1.0p-53;  // in (0, 1]: log is finite
      const double u2 = static_cast<double>(mixSeed(h, 0) >> 11) * 0x1.0p-53;
      const double r = std::sqrt(-2.0 * std::log(u1));
      even = static_cast<float>(r * std::cos(kTwoPi * u2));
      odd = static_cast<float>(r * std::sin(kTwoPi * u2));
    }
    out[i] = (ix & 1) ? odd : even;
  }
}

}  // namespace

std::vector<float> gaussianRandomField(const SampleWindow& window, double spacing_m, double rms_m,
                                       double correlation_length_m, std::uint64_t seed) {
  const std::size_t n_x = static_cast<std::size_t>(window.nx);
  const std::size_t n_y = static_cast<std::size_t>(window.ny);
  std::vector<float> field(n_x * n_y, 0.0f);
  if (rms_m == 0.0) return field;

  const double sigma_cells = 0.5 * correlation_length_m / spacing_m;
  const int radius = static_cast<int>(std::ceil(3.0 * sigma_cells));
  const std::vector<float> kernel = gaussianKernel(sigma_cells, radius);
  const std::size_t taps = kernel.size();
  const std::size_t padded_ny = n_y + taps - 1;

  // Streamed row by row: a padded row of noise is drawn and filtered along
  // x into a ring of the last `taps` such rows, from which each output row
  // is filtered along y. Only the output grid is ever held whole, which
  // matters: first-touching large buffers costs more than the arithmetic.
  // The loops run over the kernel outside and along the row inside, so the
  // inner loops vectorise; each sample's sum still runs over k in order.
  std::vector<float> noise_row(n_x + taps - 1);
  std::vector<float> ring(taps * n_x);  // x-filtered padded row r lives at (r % taps) * n_x
  const float scale = static_cast<float>(rms_m);
  for (std::size_t padded_row = 0; padded_row < padded_ny; ++padded_row) {
    noiseRow(seed, window.iy0 - radius + static_cast<std::int64_t>(padded_row), window.ix0 - radius,
             noise_row);
    float* filtered = &ring[(padded_row % taps) * n_x];
    std::fill(filtered, filtered + n_x, 0.0f);
    for (std::size_t k = 0; k < taps; ++k) {
      const float w = kernel[k];
      const float* in = &noise_row[k];
      for (std::size_t i = 0; i < n_x; ++i) filtered[i] += w * in[i];
    }
    if (padded_row + 1 < taps) continue;  // the ring is not full yet
    const std::size_t row = padded_row + 1 - taps;
    float* out = &field[row * n_x];
    for (std::size_t k = 0; k < taps; ++k) {
      const float w = kernel[k];
      const float* in = &ring[((row + k) % taps) * n_x];
      for (std::size_t i = 0; i < n_x; ++i) out[i] += w * in[i];
    }
    for (std::size_t i = 0; i < n_x; ++i) out[i] *= scale;
  }
  return field;
}

std::vector<float> gaussianRandomProcess(std::int64_t ix0, int n, double spacing_m, double rms_m,
                                         double correlation_length_m, std::uint64_t seed) {
  const std::size_t count = static_cast<std::size_t>(n);
  std::vector<float> process(count, 0.0f);
  if (rms_m == 0.0) return process;
  const double sigma_cells = 0.5 * correlation_length_m / spacing_m;
  const int radius = static_cast<int>(std::ceil(3.0 * sigma_cells));
  const std::vector<float> kernel = gaussianKernel(sigma_cells, radius);
  std::vector<float> noise(count + kernel.size() - 1);
  noiseRow(seed, 0, ix0 - radius, noise);
  for (std::size_t k = 0; k < kernel.size(); ++k) {
    const float w = kernel[k];
    const float* in = &noise[k];
    for (std::size_t i = 0; i < count; ++i) process[i] += w * in[i];
  }
  const float scale = static_cast<float>(rms_m);
  for (float& v : process) v *= scale;
  return process;
}

}  // namespace rowsim::field
