#pragma once
// A measured ground surface: the heights of a digital elevation model (a
// raster from drone photogrammetry, a GNSS or a terrestrial survey) placed
// in the world frame. The field's terrain is this surface with the
// generated soil roughness and groove on top (TerrainSpec::measured).

#include <vector>

namespace rowsim::field {

// Where the raster's pixels lie in the world: world (x, y) [m] maps to the
// pixel-centre indices (column, row) [-] of the raster window the model
// holds, column = column_0 + column_per_x * x + column_per_y * y, likewise
// row. Any raster placement is such an affine map (a north-up raster, a
// rotated one, a row at any heading).
struct PixelPlacement {
  double column_0 = 0.0;      // [-]
  double column_per_x = 0.0;  // [1/m]
  double column_per_y = 0.0;  // [1/m]
  double row_0 = 0.0;         // [-]
  double row_per_x = 0.0;     // [1/m]
  double row_per_y = 0.0;     // [1/m]
};

class ElevationModel {
 public:
  // `heights_m` holds columns x rows samples, row after row [m, world z:
  // height above the reference the reader chose]; at least 2 x 2.
  ElevationModel(int columns, int rows, std::vector<float> heights_m,
                 PixelPlacement world_to_pixel);

  // Height of the surface at (x, y) [m, world; m, world z]: bilinear
  // between the four pixel centres around the point, the point first
  // clamped onto the window's outermost pixel centres. Exact on a plane.
  double height_m(double x_m, double y_m) const;

  // The lowest height held [m, world z]: the surface over the field, and
  // the pixels around it, lies at or above it.
  double lowest_m() const;

  int columns() const { return columns_; }
  int rows() const { return rows_; }

 private:
  int columns_;
  int rows_;
  std::vector<float> heights_m_;
  PixelPlacement world_to_pixel_;
};

}  // namespace rowsim::field
