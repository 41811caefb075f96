#include "sim/field/gaussian_random_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>

#include "sim/field/random_draws.hpp"

namespace rowsim::field {
namespace {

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

}  // namespace

std::vector<float> gaussianRandomField(int nx, int ny, double spacing_m, double rms_m,
                                       double correlation_length_m, std::uint64_t seed) {
  const std::size_t n_x = static_cast<std::size_t>(nx);
  const std::size_t n_y = static_cast<std::size_t>(ny);
  std::vector<float> field(n_x * n_y, 0.0f);
  if (rms_m == 0.0) return field;

  const double sigma_cells = 0.5 * correlation_length_m / spacing_m;
  const int radius = static_cast<int>(std::ceil(3.0 * sigma_cells));
  const std::vector<float> kernel = gaussianKernel(sigma_cells, radius);
  const std::size_t taps = kernel.size();
  const std::size_t padded_nx = n_x + taps - 1;
  const std::size_t padded_ny = n_y + taps - 1;

  // Streamed row by row: a padded row of noise is drawn and filtered along
  // x into a ring of the last `taps` such rows, from which each output row
  // is filtered along y. Only the output grid is ever held whole, which
  // matters: first-touching large buffers costs more than the arithmetic.
  // The loops run over the kernel outside and along the row inside, so the
  // inner loops vectorise.
  std::mt19937_64 rng(seed);
  StandardNormal normal;
  std::vector<float> noise_row(padded_nx);
  std::vector<float> ring(taps * n_x);  // x-filtered padded row r lives at (r % taps) * n_x
  for (std::size_t padded_row = 0; padded_row < padded_ny; ++padded_row) {
    for (float& value : noise_row) value = static_cast<float>(normal(rng));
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
  }

  double sum = 0.0, sum_of_squares = 0.0;
  for (const float value : field) {
    sum += value;
    sum_of_squares += static_cast<double>(value) * value;
  }
  const double count = static_cast<double>(field.size());
  const double mean = sum / count;
  const double variance = std::max(sum_of_squares / count - mean * mean, 0.0);
  const double scale = variance > 0.0 ? rms_m / std::sqrt(variance) : 0.0;
  for (float& value : field) value = static_cast<float>((value - mean) * scale);
  return field;
}

}  // namespace rowsim::field
