#include "sim/field/height_grid.hpp"

#include <gtest/gtest.h>

namespace rowsim::field {
namespace {

// Interpolation of float samples in double arithmetic [m].
constexpr double kRoundingTolerance_m = 1e-12;

// 3 x 2 samples, 0.5 m apart, from (1, -1):
//   y = -0.5: 0.3 0.4 0.8
//   y = -1.0: 0.0 0.1 0.2
HeightGrid smallGrid() {
  HeightGrid grid;
  grid.x0_m = 1.0;
  grid.y0_m = -1.0;
  grid.spacing_m = 0.5;
  grid.nx = 3;
  grid.ny = 2;
  grid.z_m = {0.0f, 0.1f, 0.2f, 0.3f, 0.4f, 0.8f};
  return grid;
}

TEST(HeightGrid, MatchesTheSamplesAtGridPoints) {
  const HeightGrid grid = smallGrid();
  for (int iy = 0; iy < grid.ny; ++iy) {
    for (int ix = 0; ix < grid.nx; ++ix) {
      EXPECT_EQ(grid.heightAt(grid.x0_m + ix * grid.spacing_m, grid.y0_m + iy * grid.spacing_m),
                static_cast<double>(grid.z_m[iy * grid.nx + ix]))
          << ix << ", " << iy;
    }
  }
}

TEST(HeightGrid, InterpolatesBilinearly) {
  const HeightGrid grid = smallGrid();
  const double z00 = grid.z_m[1], z10 = grid.z_m[2], z01 = grid.z_m[4], z11 = grid.z_m[5];
  // Cell centre: the mean of its four corners.
  EXPECT_NEAR(grid.heightAt(1.75, -0.75), 0.25 * (z00 + z10 + z01 + z11), kRoundingTolerance_m);
  // A quarter of the way in x, three quarters in y.
  const double expected = 0.25 * (0.75 * z00 + 0.25 * z10) + 0.75 * (0.75 * z01 + 0.25 * z11);
  EXPECT_NEAR(grid.heightAt(1.625, -0.625), expected, kRoundingTolerance_m);
}

TEST(HeightGrid, ClampsOutsideTheGrid) {
  const HeightGrid grid = smallGrid();
  EXPECT_NEAR(grid.heightAt(-5.0, -9.0), grid.z_m[0],
              kRoundingTolerance_m);  // beyond the first corner
  EXPECT_NEAR(grid.heightAt(9.0, 9.0), grid.z_m[5],
              kRoundingTolerance_m);  // beyond the last corner
  EXPECT_NEAR(grid.heightAt(1.25, 3.0), grid.heightAt(1.25, -0.5),
              kRoundingTolerance_m);  // above the top edge
}

TEST(HeightGrid, MinAndMaxAreTheExtremeSamples) {
  const HeightGrid grid = smallGrid();
  EXPECT_EQ(grid.minZ(), 0.0f);
  EXPECT_EQ(grid.maxZ(), 0.8f);
}

}  // namespace
}  // namespace rowsim::field
