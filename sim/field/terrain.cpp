#include "sim/field/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "sim/core/seeds.hpp"
#include "sim/field/gaussian_random_field.hpp"
#include "sim/field/spec_checks.hpp"

namespace rowsim::field {

void checkTerrainSpec(const TerrainSpec& spec) {
  requireFinite("TerrainSpec.x_min_m", spec.x_min_m);
  requireFinite("TerrainSpec.y_min_m", spec.y_min_m);
  requireThat(std::isfinite(spec.x_max_m) && spec.x_max_m > spec.x_min_m, "TerrainSpec.x_max_m",
              "finite and > x_min_m", spec.x_max_m);
  requireThat(std::isfinite(spec.y_max_m) && spec.y_max_m > spec.y_min_m, "TerrainSpec.y_max_m",
              "finite and > y_min_m", spec.y_max_m);
  requirePositive("TerrainSpec.spacing_m", spec.spacing_m);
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
  requireNonNegative("TerrainSpec.groove_crumble_rms_m", spec.groove_crumble_rms_m);
  requireNonNegative("TerrainSpec.groove_shift_rms_m", spec.groove_shift_rms_m);
  requireNonNegative("TerrainSpec.groove_fill_rms_m", spec.groove_fill_rms_m);
  if (spec.groove_crumble_rms_m > 0.0 || spec.groove_fill_rms_m > 0.0) {
    requireThat(std::isfinite(spec.groove_crumble_correlation_m) &&
                    spec.groove_crumble_correlation_m >= spec.spacing_m,
                "TerrainSpec.groove_crumble_correlation_m", "finite and >= spacing_m",
                spec.groove_crumble_correlation_m);
  }
  if (spec.groove_shift_rms_m > 0.0) {
    requireThat(std::isfinite(spec.groove_shift_correlation_m) &&
                    spec.groove_shift_correlation_m >= spec.spacing_m,
                "TerrainSpec.groove_shift_correlation_m", "finite and >= spacing_m",
                spec.groove_shift_correlation_m);
  }
  checkTargetLine(spec.line, "TerrainSpec");
}

namespace {

// The random processes of the ragged groove, one per shape figure, each
// its own stream of the terrain's seed.
enum class GrooveStream : std::uint64_t { kCrumbleLeft = 101, kCrumbleRight, kShift, kFill };

std::vector<float> grooveProcess(const TerrainSpec& spec, std::uint64_t seed, GrooveStream stream,
                                 std::int64_t first_column, int columns, double rms_m,
                                 double correlation_m) {
  return gaussianRandomProcess(first_column, columns, spec.spacing_m, rms_m, correlation_m,
                               mixSeed(seed, static_cast<std::uint64_t>(stream)));
}

// Bounds that keep a drawn groove a groove: a rim never closes to less than
// 30 % of the nominal half-width nor opens past 3 times it; loose soil fills
// at most 80 % of the depth.
constexpr double kMinHalfWidthFraction = 0.3;
constexpr double kMaxHalfWidthFraction = 3.0;
constexpr double kMaxFillFraction = 0.8;

// Cuts the V-groove into `grid` (columns from first_column on), column by
// column; x comes from the global column index, as in every window. Within
// a column the line is treated as straight with the local heading, so the
// perpendicular distance from the centre is |y - y_line| cos(heading) (the
// error is of second order in the meander's curvature). The ragged
// groove's processes give each column its own apex shift, rim half-widths
// and fill.
void cutGroove(const TerrainSpec& spec, std::uint64_t seed, std::int64_t first_column,
               HeightGrid& grid) {
  const double half_width_m = 0.5 * spec.groove_width_m;
  const double smoothing = 1.0 - spec.groove_roughness_fraction;
  const std::vector<float> crumble_left =
      grooveProcess(spec, seed, GrooveStream::kCrumbleLeft, first_column, grid.nx,
                    spec.groove_crumble_rms_m, spec.groove_crumble_correlation_m);
  const std::vector<float> crumble_right =
      grooveProcess(spec, seed, GrooveStream::kCrumbleRight, first_column, grid.nx,
                    spec.groove_crumble_rms_m, spec.groove_crumble_correlation_m);
  const std::vector<float> shift =
      grooveProcess(spec, seed, GrooveStream::kShift, first_column, grid.nx,
                    spec.groove_shift_rms_m, spec.groove_shift_correlation_m);
  const std::vector<float> fill =
      grooveProcess(spec, seed, GrooveStream::kFill, first_column, grid.nx, spec.groove_fill_rms_m,
                    spec.groove_crumble_correlation_m);
  const bool filled = spec.groove_fill_rms_m > 0.0;
  const auto halfWidth = [half_width_m](float crumble_m) {
    return std::clamp(half_width_m + crumble_m, kMinHalfWidthFraction * half_width_m,
                      kMaxHalfWidthFraction * half_width_m);
  };
  for (int ix = 0; ix < grid.nx; ++ix) {
    const double x_m = spec.x_min_m + static_cast<double>(first_column + ix) * grid.spacing_m;
    const double cos_heading = std::cos(spec.line.heading_rad(x_m));
    const double centre_y_m = spec.line.y_m(x_m) + shift[ix] / cos_heading;
    const double left_m = halfWidth(crumble_left[ix]);
    const double right_m = halfWidth(crumble_right[ix]);
    const double floor_z_m =
        -spec.groove_depth_m +
        std::min(std::abs(static_cast<double>(fill[ix])), kMaxFillFraction * spec.groove_depth_m);
    const int iy_first =
        std::max(0, static_cast<int>(std::ceil((centre_y_m - right_m / cos_heading - grid.y0_m) /
                                               grid.spacing_m)));
    const int iy_last = std::min(
        grid.ny - 1, static_cast<int>(std::floor((centre_y_m + left_m / cos_heading - grid.y0_m) /
                                                 grid.spacing_m)));
    for (int iy = iy_first; iy <= iy_last; ++iy) {
      const double y_m = grid.y0_m + iy * grid.spacing_m;
      // 1 at the apex, 0 at either rim (+left).
      const double across_m = (y_m - centre_y_m) * cos_heading;
      const double v = 1.0 - std::abs(across_m) / (across_m >= 0.0 ? left_m : right_m);
      if (v <= 0.0) continue;
      float& z_m = grid.z_m[static_cast<std::size_t>(iy) * grid.nx + ix];
      const double cut_m = z_m * (1.0 - smoothing * v) - spec.groove_depth_m * v;
      z_m = static_cast<float>(filled ? std::max(cut_m, floor_z_m) : cut_m);
    }
  }
}

}  // namespace

double baseHeight_m(const TerrainSpec& spec, double x_m, double y_m) {
  return spec.measured ? spec.measured->height_m(x_m, y_m) : 0.0;
}

std::int64_t terrainColumns(const TerrainSpec& spec) {
  return static_cast<std::int64_t>(samplesToCover(spec.x_min_m, spec.x_max_m, spec.spacing_m));
}

int terrainRows(const TerrainSpec& spec) {
  return static_cast<int>(samplesToCover(spec.y_min_m, spec.y_max_m, spec.spacing_m));
}

HeightGrid generateTerrainColumns(const TerrainSpec& spec, std::uint64_t seed,
                                  std::int64_t first_column, int column_count) {
  checkTerrainSpec(spec);
  const std::int64_t columns = terrainColumns(spec);
  requireThat(first_column >= 0 && column_count >= 1 && first_column + column_count <= columns,
              "TerrainSpec columns", "within the grid's columns",
              static_cast<double>(first_column));
  HeightGrid grid;
  grid.x0_m = spec.x_min_m + static_cast<double>(first_column) * spec.spacing_m;
  grid.y0_m = spec.y_min_m;
  grid.spacing_m = spec.spacing_m;
  grid.nx = column_count;
  grid.ny = terrainRows(spec);
  requireThat(static_cast<double>(grid.nx) * grid.ny <= kMaxTerrainSamples, "TerrainSpec.spacing_m",
              "coarse enough for at most 2^28 grid samples at once", spec.spacing_m);
  grid.z_m = gaussianRandomField(SampleWindow{first_column, 0, grid.nx, grid.ny}, spec.spacing_m,
                                 spec.roughness_rms_m, spec.roughness_correlation_m, seed);
  if (spec.groove) cutGroove(spec, seed, first_column, grid);
  if (spec.measured) {
    for (int iy = 0; iy < grid.ny; ++iy) {
      const double y_m = grid.y0_m + iy * grid.spacing_m;
      for (int ix = 0; ix < grid.nx; ++ix) {
        const double x_m = spec.x_min_m + static_cast<double>(first_column + ix) * grid.spacing_m;
        float& z_m = grid.z_m[static_cast<std::size_t>(iy) * grid.nx + ix];
        z_m = static_cast<float>(z_m + spec.measured->height_m(x_m, y_m));
      }
    }
  }
  return grid;
}

HeightGrid generateTerrain(const TerrainSpec& spec, std::uint64_t seed) {
  checkTerrainSpec(spec);
  const std::int64_t columns = terrainColumns(spec);
  requireThat(static_cast<double>(columns) * terrainRows(spec) <= kMaxTerrainSamples,
              "TerrainSpec.spacing_m", "coarse enough for at most 2^28 grid samples",
              spec.spacing_m);
  return generateTerrainColumns(spec, seed, 0, static_cast<int>(columns));
}

double terrainHeightAt(const TerrainSpec& spec, const HeightGrid& window, std::int64_t first_column,
                       double x_m, double y_m) {
  const SamplePosition x = locateSample(x_m, spec.x_min_m, spec.spacing_m, terrainColumns(spec));
  const SamplePosition y = locateSample(y_m, spec.y_min_m, spec.spacing_m, window.ny);
  return window.interpolate(static_cast<int>(x.index - first_column), x.fraction,
                            static_cast<int>(y.index), y.fraction);
}

double terrainHeightNear(const TerrainSpec& spec, std::uint64_t seed, double x_m, double y_m) {
  checkTerrainSpec(spec);
  const std::int64_t columns = terrainColumns(spec);
  const int rows = terrainRows(spec);
  const SamplePosition x = locateSample(x_m, spec.x_min_m, spec.spacing_m, columns);
  const std::int64_t next_column = std::min(x.index + 1, columns - 1);
  if (spec.groove) {
    const HeightGrid around =
        generateTerrainColumns(spec, seed, x.index, static_cast<int>(next_column - x.index + 1));
    return terrainHeightAt(spec, around, x.index, x_m, y_m);
  }
  const SamplePosition y = locateSample(y_m, spec.y_min_m, spec.spacing_m, rows);
  const std::int64_t next_row = std::min<std::int64_t>(y.index + 1, rows - 1);
  HeightGrid corner;
  corner.spacing_m = spec.spacing_m;
  corner.nx = static_cast<int>(next_column - x.index + 1);
  corner.ny = static_cast<int>(next_row - y.index + 1);
  corner.z_m =
      gaussianRandomField(SampleWindow{x.index, y.index, corner.nx, corner.ny}, spec.spacing_m,
                          spec.roughness_rms_m, spec.roughness_correlation_m, seed);
  if (spec.measured) {
    // Each sample's position as generateTerrainColumns computes it.
    for (int iy = 0; iy < corner.ny; ++iy) {
      const double sample_y_m = spec.y_min_m + static_cast<double>(y.index + iy) * corner.spacing_m;
      for (int ix = 0; ix < corner.nx; ++ix) {
        const double sample_x_m =
            spec.x_min_m + static_cast<double>(x.index + ix) * corner.spacing_m;
        float& z_m = corner.z_m[static_cast<std::size_t>(iy) * corner.nx + ix];
        z_m = static_cast<float>(z_m + spec.measured->height_m(sample_x_m, sample_y_m));
      }
    }
  }
  return corner.interpolate(0, x.fraction, 0, y.fraction);
}

}  // namespace rowsim::field
