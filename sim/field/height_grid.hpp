#pragma once
// A regular grid of terrain heights, laid out exactly as Bullet's
// btHeightfieldTerrainShape reads it with up axis z (width = nx along x,
// length = ny along y, row-major with x fastest), so the simulation can hand
// z_m.data() to Bullet without copying.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rowsim::field {

struct HeightGrid {
  double x0_m = 0.0;         // x of the grid's first column [m, world]
  double y0_m = 0.0;         // y of the grid's first row [m, world]
  double spacing_m = 0.005;  // distance between neighbouring samples, the same in x and y [m]
  int nx = 0;                // samples along x
  int ny = 0;                // samples along y
  std::vector<float>
      z_m;  // z_m[iy * nx + ix]: height at (x0 + ix*spacing, y0 + iy*spacing) [m, world z]

  // Height at (x, y) [m, world] by bilinear interpolation of the four
  // surrounding samples; outside the grid the point is first clamped onto its
  // edge. Requires nx, ny >= 1 and z_m.size() == nx * ny.
  double heightAt(double x_m, double y_m) const;
  // The bilinear interpolation itself: fraction fx of the way from column ix
  // to the next, fy from row iy to the next (the next clamped to the grid).
  // Inline: the tyres' footprints ask for a hundred heights a step.
  double interpolate(int ix, double fx, int iy, double fy) const {
    const int ix1 = std::min(ix + 1, nx - 1);
    const int iy1 = std::min(iy + 1, ny - 1);
    const auto at = [this](int i, int j) {
      return static_cast<double>(z_m[static_cast<std::size_t>(j) * nx + i]);
    };
    const double z_low_y = (1.0 - fx) * at(ix, iy) + fx * at(ix1, iy);
    const double z_high_y = (1.0 - fx) * at(ix, iy1) + fx * at(ix1, iy1);
    return (1.0 - fy) * z_low_y + fy * z_high_y;
  }

  // Lowest and highest sample [m, world z]; 0 for an empty grid.
  float minZ() const;
  float maxZ() const;
};

// Where a coordinate falls on n samples spacing_m apart from origin_m, after
// clamping onto them: the sample at or below it (at most n - 2) and the
// fraction of the way to the next one.
struct SamplePosition {
  std::int64_t index = 0;
  double fraction = 0.0;
};
inline SamplePosition locateSample(double coordinate_m, double origin_m, double spacing_m,
                                   std::int64_t n) {
  const double cells =
      std::clamp((coordinate_m - origin_m) / spacing_m, 0.0, static_cast<double>(n - 1));
  SamplePosition at;
  at.index = std::min(static_cast<std::int64_t>(cells), std::max<std::int64_t>(n - 2, 0));
  at.fraction = cells - static_cast<double>(at.index);
  return at;
}

}  // namespace rowsim::field
