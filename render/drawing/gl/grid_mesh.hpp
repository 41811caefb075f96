// A render mesh of a heightfield: a regular grid of heights, optionally
// decimated, with smooth normals. Used for a window of the terrain (a 5 mm
// grid is millions of triangles; every 2nd-4th sample is enough to see it).
#pragma once

#include <Eigen/Core>

#include "render/drawing/gl/mesh_data.hpp"

namespace rowsim::render {

// A regular grid of heights, read in place from the caller's array. Sample
// (ix, iy) is at x = origin_m.x + ix * spacing_x_m, y = origin_m.y + iy *
// spacing_y_m, z = heights_m[iy * row_stride + ix] (row-major, x fastest).
template <typename Height>
struct HeightGridView {
  const Height* heights_m = nullptr;  // heights, mesh frame z [m]
  int nx = 0;                         // samples along x, >= 2
  int ny = 0;                         // samples along y, >= 2
  int row_stride = 0;                 // array elements from one row (iy) to the next, >= nx;
                                      // a window into a wider grid passes that grid's width
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  // x, y of sample (0, 0), mesh frame [m]
  double spacing_x_m = 0.0;                            // between samples along x [m], > 0
  double spacing_y_m = 0.0;                            // between samples along y [m], > 0
};

// Triangulates every decimation-th sample along x and y (always including
// the last row and column, so the mesh covers the whole grid), two triangles
// a cell, winding counter-clockwise seen from +z. Normals come from central
// differences between the kept samples (one-sided at the edges), so they
// are smooth and match the drawn surface. To keep a moving window's
// samples from shimmering, start it at a multiple of the decimation in the
// full grid. Throws std::invalid_argument for a bad grid, decimation < 1 or
// a non-finite height.
template <typename Height>
MeshData gridMesh(const HeightGridView<Height>& grid, int decimation = 1);

extern template MeshData gridMesh<float>(const HeightGridView<float>&, int);
extern template MeshData gridMesh<double>(const HeightGridView<double>&, int);

}  // namespace rowsim::render
