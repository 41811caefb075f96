#include "sim/field/terrain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "sim/field/unevenness.hpp"
#include "tests/field/field_statistics.hpp"

namespace rowsim::field {
namespace {

// Heights are floats: about 1e-8 m of rounding at groove depths.
constexpr double kFloatTolerance_m = 1e-7;

TerrainSpec smallPlot() {
  TerrainSpec spec;
  spec.x_min_m = 0.0;
  spec.x_max_m = 4.0;
  spec.y_min_m = -0.5;
  spec.y_max_m = 0.5;
  return spec;
}

// A smooth groove along y = 0 (on a grid row): the V alone.
TerrainSpec smoothStraightGroove() {
  TerrainSpec spec = smallPlot();
  spec.roughness_rms_m = 0.0;
  spec.groove = true;
  return spec;
}

double sampleAt(const HeightGrid& grid, int ix, int iy) {
  return grid.z_m[static_cast<std::size_t>(iy) * grid.nx + ix];
}

// Where the column ix crosses `level` going down into the groove and back up,
// by linear interpolation between samples: {lower y, upper y} [m, world].
std::pair<double, double> crossings(const HeightGrid& grid, int ix, double level_m) {
  double low_y_m = NAN, high_y_m = NAN;
  for (int iy = 0; iy + 1 < grid.ny; ++iy) {
    const double a = sampleAt(grid, ix, iy), b = sampleAt(grid, ix, iy + 1);
    const double y_m = grid.y0_m + (iy + (level_m - a) / (b - a)) * grid.spacing_m;
    if (a > level_m && b <= level_m) low_y_m = y_m;
    if (a <= level_m && b > level_m) high_y_m = y_m;
  }
  return {low_y_m, high_y_m};
}

TEST(GenerateTerrain, GridCoversTheSpecAsBulletExpectsIt) {
  TerrainSpec spec = smallPlot();
  spec.x_min_m = -1.0;
  spec.x_max_m = 25.0;
  spec.y_min_m = -1.2;
  spec.y_max_m = 1.2;
  const HeightGrid grid = generateTerrain(spec, 1);
  EXPECT_EQ(grid.nx, 5201);  // 26 m / 5 mm + 1: an exact multiple gains no extra sample
  EXPECT_EQ(grid.ny, 481);
  EXPECT_EQ(grid.x0_m, -1.0);
  EXPECT_EQ(grid.y0_m, -1.2);
  EXPECT_EQ(grid.spacing_m, 0.005);
  EXPECT_EQ(grid.z_m.size(), 5201u * 481u);

  spec.x_max_m = 25.0012;  // not a multiple: the grid still reaches x_max
  EXPECT_EQ(generateTerrain(spec, 1).nx, 5202);
}

TEST(GenerateTerrain, RoughnessHasTheSpecifiedRmsAndCorrelation) {
  const TerrainSpec spec = smallPlot();
  const HeightGrid grid = generateTerrain(spec, 5);
  // The RMS holds in expectation: 4 m x 1 m at 30 mm are about 1,400
  // correlation areas (pi l^2), so the sample RMS scatters by about 1.9 %.
  constexpr double kRmsRelativeTolerance = 0.08;
  EXPECT_NEAR(stats::rms(grid.z_m), spec.roughness_rms_m,
              kRmsRelativeTolerance * spec.roughness_rms_m);
  // Correlation 1/e at one correlation length (6 samples); over 30 seeds
  // the sample value on this 4 m x 1 m grid scattered by 0.0094.
  constexpr double kAcfTolerance = 0.05;
  const int lag = static_cast<int>(std::lround(spec.roughness_correlation_m / spec.spacing_m));
  EXPECT_NEAR(stats::autocorrelation(grid.z_m, grid.nx, grid.ny, lag, 0), std::exp(-1.0),
              kAcfTolerance);
  EXPECT_NEAR(stats::autocorrelation(grid.z_m, grid.nx, grid.ny, 0, lag), std::exp(-1.0),
              kAcfTolerance);
}

TEST(GenerateTerrain, RoughnessBesideTheGrooveIsUntouched) {
  TerrainSpec spec = smallPlot();
  const HeightGrid plain = generateTerrain(spec, 9);
  spec.groove = true;
  const HeightGrid grooved = generateTerrain(spec, 9);
  const int groove_rows = static_cast<int>(std::ceil(0.5 * spec.groove_width_m / spec.spacing_m));
  const int centre_row = static_cast<int>(std::lround(-spec.y_min_m / spec.spacing_m));
  for (int iy = 0; iy < grooved.ny; ++iy) {
    if (std::abs(iy - centre_row) < groove_rows) continue;
    for (int ix = 0; ix < grooved.nx; ix += 97)
      ASSERT_EQ(sampleAt(grooved, ix, iy), sampleAt(plain, ix, iy));
  }
}

TEST(GenerateTerrain, SmoothGrooveHasTheSpecifiedDepthAndWidth) {
  const TerrainSpec spec = smoothStraightGroove();
  const HeightGrid grid = generateTerrain(spec, 1);
  const int centre_row = static_cast<int>(std::lround(-spec.y_min_m / spec.spacing_m));
  for (const double x_m : {0.0, 0.7, 2.35, 4.0}) {
    const int ix = static_cast<int>(std::lround(x_m / spec.spacing_m));
    EXPECT_NEAR(sampleAt(grid, ix, centre_row), -spec.groove_depth_m, kFloatTolerance_m)
        << "x = " << x_m;
    // The walls are straight, so the crossings of half depth interpolate
    // exactly: the V is half as wide there as at the surface.
    const auto [low_y_m, high_y_m] = crossings(grid, ix, -0.5 * spec.groove_depth_m);
    EXPECT_NEAR(high_y_m - low_y_m, 0.5 * spec.groove_width_m, kFloatTolerance_m) << "x = " << x_m;
    // Flat soil from the rim outwards (the rim sample itself may keep a
    // rounding residue of the V).
    const int rim_rows = static_cast<int>(std::lround(0.5 * spec.groove_width_m / spec.spacing_m));
    EXPECT_NEAR(sampleAt(grid, ix, centre_row + rim_rows), 0.0, kFloatTolerance_m);
    EXPECT_NEAR(sampleAt(grid, ix, centre_row - rim_rows), 0.0, kFloatTolerance_m);
    EXPECT_EQ(sampleAt(grid, ix, centre_row + rim_rows + 1), 0.0f);
    EXPECT_LT(sampleAt(grid, ix, centre_row + rim_rows - 1), 0.0f);
  }
}

TEST(GenerateTerrain, GrooveFollowsTheMeander) {
  TerrainSpec spec = smoothStraightGroove();
  spec.line.offset_y_m = 0.05;
  spec.line.meander_amplitude_m = 0.2;
  spec.line.meander_wavelength_m = 3.0;
  const HeightGrid grid = generateTerrain(spec, 1);
  // The V's walls slope by depth / half width; the deepest sample sits at
  // most half a spacing off the centre line, so at most this much higher.
  const double apex_tolerance_m =
      spec.groove_depth_m / (0.5 * spec.groove_width_m) * 0.5 * spec.spacing_m;
  // The column's cross-section of the V is straight-walled except within the
  // first order of the meander's curvature: 0.1 mm here.
  constexpr double kCentreTolerance_m = 1e-4;
  for (int ix = 0; ix < grid.nx; ix += 37) {
    const double x_m = grid.x0_m + ix * grid.spacing_m;
    const auto [low_y_m, high_y_m] = crossings(grid, ix, -0.5 * spec.groove_depth_m);
    EXPECT_NEAR(0.5 * (low_y_m + high_y_m), spec.line.y_m(x_m), kCentreTolerance_m)
        << "x = " << x_m;
    // Cut perpendicular to the line: wider in y where the line runs slanted.
    EXPECT_NEAR((high_y_m - low_y_m) * std::cos(spec.line.heading_rad(x_m)),
                0.5 * spec.groove_width_m, kCentreTolerance_m)
        << "x = " << x_m;
    double deepest_m = 0.0;
    for (int iy = 0; iy < grid.ny; ++iy) deepest_m = std::min(deepest_m, sampleAt(grid, ix, iy));
    EXPECT_GE(deepest_m, -spec.groove_depth_m - kFloatTolerance_m);
    EXPECT_LE(deepest_m, -spec.groove_depth_m + apex_tolerance_m);
  }
}

TEST(GenerateTerrain, GrooveBottomIsPressedSmootherThanTheSoil) {
  TerrainSpec spec = smallPlot();
  spec.x_max_m = 20.0;  // 4001 bottom samples, for a tight estimate
  spec.groove = true;
  const HeightGrid grid = generateTerrain(spec, 13);
  const int centre_row = static_cast<int>(std::lround(-spec.y_min_m / spec.spacing_m));
  std::vector<float> bottom_m;
  for (int ix = 0; ix < grid.nx; ++ix)
    bottom_m.push_back(static_cast<float>(sampleAt(grid, ix, centre_row)));
  // Over 30 seeds the bottom's mean scattered by 0.055 mm about -depth and
  // its RMS by 0.025 mm about the expected fraction of the soil's 4 mm
  // (1 mm); the tolerances are 4-5 of those.
  const double bottom_rms_m = spec.groove_roughness_fraction * spec.roughness_rms_m;
  EXPECT_NEAR(stats::mean(bottom_m), -spec.groove_depth_m, 0.00025);
  EXPECT_NEAR(stats::rms(bottom_m), bottom_rms_m, 0.00012);
}

TEST(GenerateTerrain, SameSeedSameTerrainOtherSeedOtherTerrain) {
  TerrainSpec spec = smallPlot();
  spec.groove = true;
  spec.line.meander_amplitude_m = 0.1;
  const HeightGrid a = generateTerrain(spec, 2024);
  EXPECT_EQ(a.z_m, generateTerrain(spec, 2024).z_m);
  EXPECT_NE(a.z_m, generateTerrain(spec, 2025).z_m);
}

// The ragged groove: the cross-section's shift alone moves the whole V
// (apex and rims) off the line, by the process's RMS over a long row; the
// V keeps its depth and width.
TEST(RaggedGroove, AShiftMovesTheWholeVOffTheLine) {
  TerrainSpec spec = smoothStraightGroove();
  spec.x_max_m = 60.0;
  spec.groove_shift_rms_m = 0.010;
  spec.groove_shift_correlation_m = 0.5;
  const HeightGrid grid = generateTerrain(spec, 5);
  double sum2 = 0.0;
  int columns = 0;
  for (int ix = 0; ix < grid.nx; ix += 10) {
    const auto [low_y_m, high_y_m] = crossings(grid, ix, -0.035);  // half depth
    const double centre_m = 0.5 * (low_y_m + high_y_m);
    // Half depth of a 60 mm V lies 15 mm either side of its apex; samples
    // 5 mm apart interpolate a V's straight walls exactly.
    EXPECT_NEAR(high_y_m - low_y_m, 0.030, 1e-6) << ix;
    sum2 += centre_m * centre_m;
    ++columns;
  }
  // 60 m hold ~120 correlation lengths: the RMS within 15 %.
  EXPECT_NEAR(std::sqrt(sum2 / columns), 0.010, 0.0015);
  EXPECT_NEAR(grid.minZ(), -0.070, 0.0025);  // the apex between samples: at most 5 mm x 70/30
}

// A rim that crumbles widens its side alone: the hand calculation of a
// V with half-widths a_L and a_R crossing depth h at a (1 - h / d) each side.
TEST(RaggedGroove, CrumbledRimsMakeTheVAsymmetricAndFillRaisesItsBottom) {
  TerrainSpec spec = smoothStraightGroove();
  spec.groove_crumble_rms_m = 0.006;
  spec.groove_crumble_correlation_m = 0.06;
  spec.groove_fill_rms_m = 0.010;
  const HeightGrid grid = generateTerrain(spec, 2);
  double widest_m = 0.0, narrowest_m = 1.0, highest_bottom_m = -1.0;
  for (int ix = 0; ix < grid.nx; ++ix) {
    const auto [low_y_m, high_y_m] = crossings(grid, ix, -0.010);
    widest_m = std::max(widest_m, high_y_m - low_y_m);
    narrowest_m = std::min(narrowest_m, high_y_m - low_y_m);
    double bottom_m = 0.0;
    for (int iy = 0; iy < grid.ny; ++iy) bottom_m = std::min(bottom_m, sampleAt(grid, ix, iy));
    highest_bottom_m = std::max(highest_bottom_m, bottom_m);
    EXPECT_GE(bottom_m, -0.070 - kFloatTolerance_m);
    EXPECT_LE(bottom_m, -0.2 * 0.070 + kFloatTolerance_m);  // fill stops at 80 % of the depth
  }
  // Nominal width at 10 mm depth: 60 x 6/7 = 51 mm; crumbling of 6 mm RMS
  // a side spreads it by several millimetres both ways over 800 columns.
  EXPECT_GT(widest_m, 0.051 + 0.010);
  EXPECT_LT(narrowest_m, 0.051 - 0.010);
  EXPECT_GT(highest_bottom_m, -0.070 + 0.015);  // somewhere the fill stands over 15 mm
}

TEST(RaggedGroove, TilesAgreeWithTheWholeField) {
  TerrainSpec spec = smallPlot();
  spec.groove = true;
  spec.groove_crumble_rms_m = 0.008;
  spec.groove_shift_rms_m = 0.010;
  spec.groove_shift_correlation_m = 3.0;
  spec.groove_fill_rms_m = 0.005;
  const HeightGrid whole = generateTerrain(spec, 9);
  const HeightGrid tile = generateTerrainColumns(spec, 9, 300, 200);
  for (int iy = 0; iy < whole.ny; ++iy) {
    for (int ix = 0; ix < tile.nx; ++ix) {
      ASSERT_EQ(sampleAt(tile, ix, iy), sampleAt(whole, ix + 300, iy)) << ix << " " << iy;
    }
  }
}

// A plant's foot beyond its tile: the four samples around a point, made on
// their own, give the height the whole field gives there, to the last bit,
// on rough soil, on a measured surface and beside a ragged groove, at
// points all over the field and beyond its edges (clamped onto them).
TEST(GenerateTerrain, TheHeightNearAPointIsTheWholeFieldsThere) {
  TerrainSpec rough = smallPlot();
  TerrainSpec measured = smallPlot();
  UnevennessSpec swells;
  swells.psd_m3 = 256e-6;
  swells.x_min_m = measured.x_min_m;
  swells.x_max_m = measured.x_max_m;
  swells.y_min_m = measured.y_min_m;
  swells.y_max_m = measured.y_max_m;
  measured.measured = std::make_shared<const ElevationModel>(generateUnevenness(swells, 3));
  TerrainSpec grooved = smallPlot();
  grooved.groove = true;
  grooved.groove_crumble_rms_m = 0.008;
  grooved.groove_shift_rms_m = 0.010;
  grooved.groove_shift_correlation_m = 3.0;
  for (const TerrainSpec& spec : {rough, measured, grooved}) {
    const HeightGrid whole = generateTerrain(spec, 11);
    for (int i = 0; i <= 60; ++i) {
      // x from 0.2 m before the field to 0.2 m beyond it, y likewise.
      const double x_m = -0.2 + 4.4 * i / 60.0 + 0.0013 * (i % 7);
      const double y_m = -0.7 + 1.4 * ((i * 37) % 61) / 60.0;
      ASSERT_EQ(terrainHeightNear(spec, 11, x_m, y_m), terrainHeightAt(spec, whole, 0, x_m, y_m))
          << "x " << x_m << " y " << y_m << (spec.groove ? ", grooved" : "")
          << (spec.measured ? ", measured" : "");
    }
  }
}

TEST(GenerateTerrain, MinAndMaxSpanTheGroove) {
  const HeightGrid grid = generateTerrain(smoothStraightGroove(), 1);
  EXPECT_NEAR(grid.minZ(), -0.070, kFloatTolerance_m);
  EXPECT_EQ(grid.maxZ(), 0.0f);
}

// Expects generateTerrain(spec) to throw std::invalid_argument naming `field`.
void expectRejected(const TerrainSpec& spec, const std::string& field) {
  try {
    generateTerrain(spec, 1);
    FAIL() << "accepted a bad " << field;
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(field), std::string::npos) << error.what();
  }
}

TEST(GenerateTerrain, RejectsABadSpecNamingTheField) {
  TerrainSpec spec = smallPlot();
  spec.spacing_m = 0.0;
  expectRejected(spec, "TerrainSpec.spacing_m");
  spec = smallPlot();
  spec.spacing_m = 1e-5;  // 400 k x 100 k samples
  expectRejected(spec, "TerrainSpec.spacing_m");
  spec = smallPlot();
  spec.x_max_m = spec.x_min_m;
  expectRejected(spec, "TerrainSpec.x_max_m");
  spec = smallPlot();
  spec.y_max_m = NAN;
  expectRejected(spec, "TerrainSpec.y_max_m");
  spec = smallPlot();
  spec.roughness_rms_m = -0.001;
  expectRejected(spec, "TerrainSpec.roughness_rms_m");
  spec = smallPlot();
  spec.roughness_correlation_m = 0.5 * spec.spacing_m;
  expectRejected(spec, "TerrainSpec.roughness_correlation_m");
  spec = smallPlot();
  spec.groove_width_m = 0.0;
  expectRejected(spec, "TerrainSpec.groove_width_m");
  spec = smallPlot();
  spec.groove_roughness_fraction = 1.5;
  expectRejected(spec, "TerrainSpec.groove_roughness_fraction");
  spec = smallPlot();
  spec.groove_shift_rms_m = -0.001;
  expectRejected(spec, "TerrainSpec.groove_shift_rms_m");
  spec = smallPlot();
  spec.groove_crumble_rms_m = 0.005;
  spec.groove_crumble_correlation_m = 0.001;
  expectRejected(spec, "TerrainSpec.groove_crumble_correlation_m");
  spec = smallPlot();
  spec.line.meander_wavelength_m = -1.0;
  expectRejected(spec, "TerrainSpec.line.meander_wavelength_m");
}

}  // namespace
}  // namespace rowsim::field
