#pragma once
// Sample statistics of gridded fields (HeightGrid layout: x fastest) used by
// the field tests.

#include <cmath>
#include <cstddef>
#include <vector>

namespace rowsim::field::stats {

inline double mean(const std::vector<float>& z) {
  double sum = 0.0;
  for (const float v : z) sum += v;
  return sum / static_cast<double>(z.size());
}

// Root mean square about the mean.
inline double rms(const std::vector<float>& z) {
  const double m = mean(z);
  double sum = 0.0;
  for (const float v : z) sum += (v - m) * (v - m);
  return std::sqrt(sum / static_cast<double>(z.size()));
}

// Normalised autocorrelation at a lag of (lag_x, lag_y) samples, over all
// pairs inside the grid: mean of (z(i) - m)(z(i + lag) - m) / variance.
inline double autocorrelation(const std::vector<float>& z, int nx, int ny, int lag_x, int lag_y) {
  const double m = mean(z);
  const double variance = rms(z) * rms(z);
  double sum = 0.0;
  std::size_t pairs = 0;
  for (int iy = 0; iy + lag_y < ny; ++iy) {
    for (int ix = 0; ix + lag_x < nx; ++ix) {
      const std::size_t a = static_cast<std::size_t>(iy) * nx + ix;
      const std::size_t b = static_cast<std::size_t>(iy + lag_y) * nx + ix + lag_x;
      sum += (z[a] - m) * (z[b] - m);
      ++pairs;
    }
  }
  return sum / static_cast<double>(pairs) / variance;
}

}  // namespace rowsim::field::stats
