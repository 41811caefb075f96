#pragma once
// The field's soil surface: a harrowed, randomly rough surface around the
// mean soil level z = 0, or around a measured surface, optionally with the
// V-groove a line marker presses into it along the target line.

#include <cstdint>
#include <memory>

#include "sim/field/elevation_model.hpp"
#include "sim/field/height_grid.hpp"
#include "sim/field/target_line.hpp"

namespace rowsim::field {

struct TerrainSpec {
  double x_min_m =
      0.0;  // extent of the grid along the field [m, world x]; the grid starts at x_min_m
  double x_max_m = 0.0;  //   and reaches at least x_max_m
  double y_min_m = 0.0;  // extent across the field [m, world y, +left], likewise
  double y_max_m = 0.0;
  double spacing_m = 0.005;  // grid spacing, the same in x and y [m, > 0]

  // Harrowed soil: a Gaussian random field (see gaussian_random_field.hpp).
  double roughness_rms_m = 0.004;  // RMS height about the mean soil level [m, >= 0]
  double roughness_correlation_m =
      0.03;  // lag at which the correlation falls to 1/e [m, >= spacing_m if rough]

  // Line-marker groove: a V cross-section, measured perpendicular to the
  // target line and centred on it; its depth is the bottom's depth below the
  // mean soil level.
  bool groove = false;
  double groove_width_m = 0.060;  // opening width at the soil surface [m, > 0]
  double groove_depth_m = 0.070;  // depth of the V's bottom below z = 0 [m, >= 0]
  // The marker presses the groove walls smooth: the soil roughness is scaled
  // down linearly from full at the rim to this fraction at the bottom, so the
  // surface stays continuous at the rim [1, within [0, 1]].
  double groove_roughness_fraction = 0.25;
  // The groove as the disc leaves it in rotary-harrowed soil (a ragged
  // groove; docs/models.md, "The groove in the field"). Each is a Gaussian
  // random process along x, drawn per column from the terrain's seed so that
  // tiles agree with the whole field; all zero: one clean V.
  //  - crumble: each rim breaks off (or a clod stands in it) independently,
  //    widening or narrowing that side's half-width [m, RMS >= 0], with the
  //    clods' correlation length along the row [m, >= spacing_m if used];
  double groove_crumble_rms_m = 0.0;
  double groove_crumble_correlation_m = 0.06;
  //  - shift: loose soil slumped from one wall and the walls' lean move the
  //    whole cross-section (apex and rims) off the disc's path, the target
  //    line [m, RMS >= 0], over a correlation length along the row [m];
  double groove_shift_rms_m = 0.0;
  double groove_shift_correlation_m = 1.0;
  //  - fill: loose soil fallen to the bottom raises it flat by the process's
  //    magnitude (at most 80 % of the depth) [m, RMS >= 0], correlated over
  //    the crumble's length.
  double groove_fill_rms_m = 0.0;

  TargetLine line;  // the groove's centre line

  // A measured surface (field.terrain) the roughness and the groove lie on;
  // none: the flat mean soil level z = 0.
  std::shared_ptr<const ElevationModel> measured;
};

// The surface the roughness and the groove lie on, at (x, y) [m, world;
// m, world z]: the measured one, or 0.
double baseHeight_m(const TerrainSpec& spec, double x_m, double y_m);

// Throws std::invalid_argument naming the offending field
// ("TerrainSpec.spacing_m") when the spec is out of range.
void checkTerrainSpec(const TerrainSpec& spec);

// The spec's grid: nx = the least number of samples from x_min_m that
// reaches x_max_m (to 1e-9 of a spacing), likewise ny. Sample (ix, iy) lies
// at (x_min_m + ix * spacing_m, y_min_m + iy * spacing_m) [m, world].
std::int64_t terrainColumns(const TerrainSpec& spec);
int terrainRows(const TerrainSpec& spec);

// Heights of the spec's surface on columns first_column .. first_column +
// column_count - 1 of its grid, all rows [m, world z]: the grid's x0_m is
// that first column's x. Any two such windows agree bit for bit where they
// overlap, and equal the same columns of generateTerrain: a field made in
// tiles is the field made whole. Throws std::invalid_argument naming the
// offending field ("TerrainSpec.spacing_m") when the spec is out of range,
// the columns leave the grid, or the window would exceed 2^28 samples.
HeightGrid generateTerrainColumns(const TerrainSpec& spec, std::uint64_t seed,
                                  std::int64_t first_column, int column_count);

// The whole grid: generateTerrainColumns(spec, seed, 0, terrainColumns(spec)).
HeightGrid generateTerrain(const TerrainSpec& spec, std::uint64_t seed);

// Height at (x, y) [m, world] from a window of the spec's grid whose column
// 0 is grid column first_column, by bilinear interpolation of the four
// samples around the point; the point is first clamped onto the whole
// grid's edge. Located by the point's global grid index, so every window
// that holds those four samples gives the same height, bit for bit
// (HeightGrid::heightAt, located from its own x0_m, can differ in the last
// bit). Requires the four samples to lie in the window.
double terrainHeightAt(const TerrainSpec& spec, const HeightGrid& window, std::int64_t first_column,
                       double x_m, double y_m);

// The height terrainHeightAt gives at (x, y) [m, world] from any window
// that holds the four samples around the point, made from those samples
// alone, each as every window makes it [m, world z]: a plant's foot beyond
// its tile costs a few thousand draws instead of whole columns of the
// field. (A grooved spec makes the two columns around the point whole: its
// groove is cut column by column.)
double terrainHeightNear(const TerrainSpec& spec, std::uint64_t seed, double x_m, double y_m);

}  // namespace rowsim::field
