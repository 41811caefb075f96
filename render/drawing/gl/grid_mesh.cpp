#include "render/drawing/gl/grid_mesh.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace rowsim::render {
namespace {

template <typename Height>
void validateGrid(const HeightGridView<Height>& grid, int decimation) {
  if (grid.heights_m == nullptr) {
    throw std::invalid_argument("gridMesh: heights_m is null; expected the grid's height array");
  }
  if (grid.nx < 2 || grid.ny < 2) {
    throw std::invalid_argument("gridMesh: grid is " + std::to_string(grid.nx) + "x" +
                                std::to_string(grid.ny) + " samples; expected at least 2x2");
  }
  if (grid.row_stride < grid.nx) {
    throw std::invalid_argument("gridMesh: row_stride is " + std::to_string(grid.row_stride) +
                                "; expected at least nx = " + std::to_string(grid.nx));
  }
  if (!(grid.spacing_x_m > 0.0 && grid.spacing_y_m > 0.0 && std::isfinite(grid.spacing_x_m) &&
        std::isfinite(grid.spacing_y_m))) {
    throw std::invalid_argument("gridMesh: spacing is " + std::to_string(grid.spacing_x_m) + " x " +
                                std::to_string(grid.spacing_y_m) +
                                " m; expected finite values > 0");
  }
  if (!grid.origin_m.allFinite()) {
    throw std::invalid_argument("gridMesh: origin_m must be finite");
  }
  if (decimation < 1) {
    throw std::invalid_argument("gridMesh: decimation is " + std::to_string(decimation) +
                                "; expected 1 (every sample) or more");
  }
}

// 0, d, 2d, ... below count - 1, then count - 1.
std::vector<int> keptSamples(int count, int decimation) {
  std::vector<int> kept;
  for (int i = 0; i < count - 1; i += decimation) {
    kept.push_back(i);
  }
  kept.push_back(count - 1);
  return kept;
}

}  // namespace

template <typename Height>
MeshData gridMesh(const HeightGridView<Height>& grid, int decimation) {
  validateGrid(grid, decimation);
  const std::vector<int> kept_x = keptSamples(grid.nx, decimation);
  const std::vector<int> kept_y = keptSamples(grid.ny, decimation);
  const int columns = static_cast<int>(kept_x.size());
  const int rows = static_cast<int>(kept_y.size());

  const auto height_m = [&](int column, int row) {
    const std::size_t index =
        static_cast<std::size_t>(kept_y[row]) * static_cast<std::size_t>(grid.row_stride) +
        static_cast<std::size_t>(kept_x[column]);
    return static_cast<double>(grid.heights_m[index]);
  };
  const auto x_m = [&](int column) {
    return grid.origin_m.x() + kept_x[column] * grid.spacing_x_m;
  };
  const auto y_m = [&](int row) { return grid.origin_m.y() + kept_y[row] * grid.spacing_y_m; };

  MeshData mesh;
  mesh.positions_m.reserve(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows));
  mesh.normals.reserve(mesh.positions_m.capacity());
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      const double h_m = height_m(column, row);
      if (!std::isfinite(h_m)) {
        throw std::invalid_argument("gridMesh: height at sample (" +
                                    std::to_string(kept_x[column]) + ", " +
                                    std::to_string(kept_y[row]) + ") is not finite");
      }
      const int left = column > 0 ? column - 1 : column;
      const int right = column + 1 < columns ? column + 1 : column;
      const int below = row > 0 ? row - 1 : row;
      const int above = row + 1 < rows ? row + 1 : row;
      const double dh_dx = (height_m(right, row) - height_m(left, row)) / (x_m(right) - x_m(left));
      const double dh_dy =
          (height_m(column, above) - height_m(column, below)) / (y_m(above) - y_m(below));
      mesh.positions_m.emplace_back(static_cast<float>(x_m(column)), static_cast<float>(y_m(row)),
                                    static_cast<float>(h_m));
      mesh.normals.push_back(Eigen::Vector3d(-dh_dx, -dh_dy, 1.0).normalized().cast<float>());
    }
  }

  const auto vertex = [&](int column, int row) {
    return static_cast<std::uint32_t>(row * columns + column);
  };
  mesh.indices.reserve(static_cast<std::size_t>(columns - 1) * static_cast<std::size_t>(rows - 1) *
                       6);
  for (int row = 0; row + 1 < rows; ++row) {
    for (int column = 0; column + 1 < columns; ++column) {
      const std::uint32_t v00 = vertex(column, row);
      const std::uint32_t v10 = vertex(column + 1, row);
      const std::uint32_t v11 = vertex(column + 1, row + 1);
      const std::uint32_t v01 = vertex(column, row + 1);
      mesh.indices.insert(mesh.indices.end(), {v00, v10, v11, v00, v11, v01});
    }
  }
  return mesh;
}

template MeshData gridMesh<float>(const HeightGridView<float>&, int);
template MeshData gridMesh<double>(const HeightGridView<double>&, int);

}  // namespace rowsim::render
