#include "sim/field/height_grid.hpp"

#include <algorithm>

namespace rowsim::field {

double HeightGrid::heightAt(double x_m, double y_m) const {
  const SamplePosition x = locateSample(x_m, x0_m, spacing_m, nx);
  const SamplePosition y = locateSample(y_m, y0_m, spacing_m, ny);
  return interpolate(static_cast<int>(x.index), x.fraction, static_cast<int>(y.index), y.fraction);
}

float HeightGrid::minZ() const {
  return z_m.empty() ? 0.0f : *std::min_element(z_m.begin(), z_m.end());
}

float HeightGrid::maxZ() const {
  return z_m.empty() ? 0.0f : *std::max_element(z_m.begin(), z_m.end());
}

}  // namespace rowsim::field
