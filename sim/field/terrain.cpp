#include "sim/field/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "sim/field/gaussian_random_field.hpp"
#include "sim/field/spec_checks.hpp"

namespace rowsim::field {
namespace {

void checkSpec(const TerrainSpec& spec) {
  requireFinite("TerrainSpec.x_min_m", spec.x_min_m);
  requireFinite("TerrainSpec.y_min_m", spec.y_min_m);
  requireThat(std::isfinite(spec.x_max_m) && spec.x_max_m > spec.x_min_m, "TerrainSpec.x_max_m",
              "finite and > x_min_m", spec.x_max_m);
  requireThat(std::isfinite(spec.y_max_m) && spec.y_max_m > spec.y_min_m, "TerrainSpec.y_max_m",
              "finite and > y_min_m", spec.y_max_m);
  requirePositive("TerrainSpec.spacing_m", spec.spacing_m);
  const double samples = samplesToCover(spec.x_min_m, spec.x_max_m, spec.spacing_m) *
                         samplesToCover(spec.y_min_m, spec.y_max_m, spec.spacing_m);
  requireThat(samples <= kMaxTerrainSamples, "TerrainSpec.spacing_m",
              "coarse enough for at most 2^28 grid samples", spec.spacing_m);
  requireNonNegative("TerrainSpec.roughness_rms_m", spec.roughness_rms_m);
  if (spec.roughness_rms_m > 0.0) {
    requireThat(std::isfinite(spec.roughness_correlation_m) &&
                    spec.roughness_correlation_m >= spec.spacing_m,
                "TerrainSpec.roughness_correlation_m",
                "finite and >= spacing_m (finer cannot be resolved)", spec.roughness_correlation_m);
  }
  requirePositive("TerrainSpec.groove_width_m", spec.groove_width_m);
  requireNonNegative("TerrainSpec.groove_depth_m", spec.groove_depth_m);
  requireFraction("TerrainSpec.groove_roughness_fraction", spec.groove_roughness_fraction);
  checkTargetLine(spec.line, "TerrainSpec");
}

// Cuts the V-groove into `grid`, column by column. Within a column the line
// is treated as straight with the local heading, so the perpendicular
// distance from the centre is |y - y_line| cos(heading) (the error is of
// second order in the meander's curvature).
void cutGroove(const TerrainSpec& spec, HeightGrid& grid) {
  const double half_width_m = 0.5 * spec.groove_width_m;
  const double smoothing = 1.0 - spec.groove_roughness_fraction;
  for (int ix = 0; ix < grid.nx; ++ix) {
    const double x_m = grid.x0_m + ix * grid.spacing_m;
    const double centre_y_m = spec.line.y_m(x_m);
    const double cos_heading = std::cos(spec.line.heading_rad(x_m));
    const double half_width_y_m = half_width_m / cos_heading;
    const int iy_first = std::max(
        0, static_cast<int>(std::ceil((centre_y_m - half_width_y_m - grid.y0_m) / grid.spacing_m)));
    const int iy_last = std::min(
        grid.ny - 1,
        static_cast<int>(std::floor((centre_y_m + half_width_y_m - grid.y0_m) / grid.spacing_m)));
    for (int iy = iy_first; iy <= iy_last; ++iy) {
      const double y_m = grid.y0_m + iy * grid.spacing_m;
      // 1 on the centre line, 0 at the rim.
      const double v = 1.0 - std::abs(y_m - centre_y_m) * cos_heading / half_width_m;
      if (v <= 0.0) continue;
      float& z_m = grid.z_m[static_cast<std::size_t>(iy) * grid.nx + ix];
      z_m = static_cast<float>(z_m * (1.0 - smoothing * v) - spec.groove_depth_m * v);
    }
  }
}

}  // namespace

HeightGrid generateTerrain(const TerrainSpec& spec, std::uint64_t seed) {
  checkSpec(spec);
  HeightGrid grid;
  grid.x0_m = spec.x_min_m;
  grid.y0_m = spec.y_min_m;
  grid.spacing_m = spec.spacing_m;
  grid.nx = static_cast<int>(samplesToCover(spec.x_min_m, spec.x_max_m, spec.spacing_m));
  grid.ny = static_cast<int>(samplesToCover(spec.y_min_m, spec.y_max_m, spec.spacing_m));
  grid.z_m = gaussianRandomField(grid.nx, grid.ny, spec.spacing_m, spec.roughness_rms_m,
                                 spec.roughness_correlation_m, seed);
  if (spec.groove) cutGroove(spec, grid);
  return grid;
}

}  // namespace rowsim::field
