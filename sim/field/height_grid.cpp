#include "sim/field/height_grid.hpp"

#include <algorithm>
#include <cmath>

namespace rowsim::field {
namespace {

// Splits a coordinate into the index of the sample at or below it and the
// fraction of the way to the next one, clamped to the grid's n samples.
void locate(double coordinate_m, double origin_m, double spacing_m, int n, int& index,
            double& fraction) {
  const double cells =
      std::clamp((coordinate_m - origin_m) / spacing_m, 0.0, static_cast<double>(n - 1));
  index = std::min(static_cast<int>(cells), std::max(n - 2, 0));
  fraction = cells - index;
}

}  // namespace

double HeightGrid::heightAt(double x_m, double y_m) const {
  int ix = 0, iy = 0;
  double fx = 0.0, fy = 0.0;
  locate(x_m, x0_m, spacing_m, nx, ix, fx);
  locate(y_m, y0_m, spacing_m, ny, iy, fy);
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
