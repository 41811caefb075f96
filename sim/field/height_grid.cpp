#include "sim/field/height_grid.hpp"

#include <algorithm>
#include <cmath>

namespace rowsim::field {
SamplePosition locateSample(double coordinate_m, double origin_m, double spacing_m,
                            std::int64_t n) {
  const double cells =
      std::clamp((coordinate_m - origin_m) / spacing_m, 0.0, static_cast<double>(n - 1));
  SamplePosition at;
  at.index = std::min(static_cast<std::int64_t>(cells), std::max<std::int64_t>(n - 2, 0));
  at.fraction = cells - static_cast<double>(at.index);
  return at;
}

double HeightGrid::heightAt(double x_m, double y_m) const {
  const SamplePosition x = locateSample(x_m, x0_m, spacing_m, nx);
  const SamplePosition y = locateSample(y_m, y0_m, spacing_m, ny);
  return interpolate(static_cast<int>(x.index), x.fraction, static_cast<int>(y.index), y.fraction);
}

double HeightGrid::interpolate(int ix, double fx, int iy, double fy) const {
  const int ix1 = std::min(ix + 1, nx - 1);
  const int iy1 = std::min(iy + 1, ny - 1);
  const auto at = [this](int i, int j) {
    return static_cast<double>(z_m[static_cast<std::size_t>(j) * nx + i]);
  };
  const double z_low_y = (1.0 - fx) * at(ix, iy) + fx * at(ix1, iy);
  const double z_high_y = (1.0 - fx) * at(ix, iy1) + fx * at(ix1, iy1);
  return (1.0 - fy) * z_low_y + fy * z_high_y;
}

float HeightGrid::minZ() const {
  return z_m.empty() ? 0.0f : *std::min_element(z_m.begin(), z_m.end());
}

float HeightGrid::maxZ() const {
  return z_m.empty() ? 0.0f : *std::max_element(z_m.begin(), z_m.end());
}

}  // namespace rowsim::field
