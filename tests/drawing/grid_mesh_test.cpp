#include "render/drawing/gl/grid_mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <stdexcept>
#include <vector>

#include "mesh_checks.hpp"

namespace rowsim::render {
namespace {

// A plane z = z0 + a x + b y sampled on a grid (double heights, as a
// terrain model may hold them).
struct PlaneGrid {
  static constexpr double kSlopeX = 0.2;   // dz/dx [m/m]
  static constexpr double kSlopeY = -0.1;  // dz/dy [m/m]
  static constexpr double kOffset_m = 0.5;

  PlaneGrid(int nx, int ny) : heights_m(static_cast<std::size_t>(nx * ny)) {
    view.heights_m = heights_m.data();
    view.nx = nx;
    view.ny = ny;
    view.row_stride = nx;
    view.origin_m = {10.0, -1.0};
    view.spacing_x_m = 0.005;
    view.spacing_y_m = 0.01;
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        heights_m[static_cast<std::size_t>(iy * nx + ix)] =
            kOffset_m + kSlopeX * (view.origin_m.x() + ix * view.spacing_x_m) +
            kSlopeY * (view.origin_m.y() + iy * view.spacing_y_m);
      }
    }
  }

  std::vector<double> heights_m;
  HeightGridView<double> view;
};

// Triangles wind counter-clockwise seen from above: their normals point up
// and agree with the vertex normals.
void expectUpwardWinding(const MeshData& mesh) {
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3f& a = mesh.positions_m[mesh.indices[t]];
    const Eigen::Vector3f& b = mesh.positions_m[mesh.indices[t + 1]];
    const Eigen::Vector3f& c = mesh.positions_m[mesh.indices[t + 2]];
    const Eigen::Vector3f winding_normal = (b - a).cross(c - a);
    ASSERT_GT(winding_normal.z(), 0.0f) << "triangle " << t / 3;
    ASSERT_GT(winding_normal.dot(mesh.normals[mesh.indices[t]]), 0.0f) << "triangle " << t / 3;
  }
}

TEST(GridMesh, TriangulatesEverySampleOfAPlaneWithItsExactNormal) {
  const PlaneGrid plane(7, 5);
  const MeshData mesh = gridMesh(plane.view);
  ASSERT_NO_THROW(validateMeshData(mesh));
  EXPECT_EQ(mesh.positions_m.size(), 35u);
  EXPECT_EQ(mesh.indices.size(), 6u * 6u * 4u);  // two triangles in each of 6 x 4 cells
  expectUpwardWinding(mesh);
  // Central differences are exact on a plane, also at the edges.
  const Eigen::Vector3f plane_normal =
      Eigen::Vector3f(-PlaneGrid::kSlopeX, -PlaneGrid::kSlopeY, 1.0f).normalized();
  for (const Eigen::Vector3f& n : mesh.normals) {
    EXPECT_TRUE(n.isApprox(plane_normal, kMeshTolerance));
  }
  // Sample (ix, iy) = (6, 4) is the last vertex.
  const Eigen::Vector3f last = mesh.positions_m.back();
  EXPECT_NEAR(last.x(), 10.0 + 6 * 0.005, kMeshTolerance);
  EXPECT_NEAR(last.y(), -1.0 + 4 * 0.01, kMeshTolerance);
  EXPECT_NEAR(last.z(), plane.heights_m.back(), kMeshTolerance);
}

TEST(GridMesh, DecimationKeepsEveryNthSampleAndTheLastOne) {
  // 11 samples with decimation 5 keep 0, 5, 10; 12 keep 0, 5, 10, 11.
  EXPECT_EQ(gridMesh(PlaneGrid(11, 11).view, 5).positions_m.size(), 3u * 3u);
  const PlaneGrid uneven(12, 3);
  const MeshData mesh = gridMesh(uneven.view, 5);
  ASSERT_EQ(mesh.positions_m.size(), 4u * 2u);
  const float spacing_m = static_cast<float>(uneven.view.spacing_x_m);
  EXPECT_NEAR(mesh.positions_m[1].x() - mesh.positions_m[0].x(), 5 * spacing_m, kMeshTolerance);
  EXPECT_NEAR(mesh.positions_m[3].x() - mesh.positions_m[2].x(), 1 * spacing_m, kMeshTolerance);
  // The second kept row is the grid's last row (iy = 2).
  EXPECT_NEAR(mesh.positions_m[4].y(), -1.0 + 2 * 0.01, kMeshTolerance);
  expectUpwardWinding(mesh);
}

TEST(GridMesh, AWindowReadThroughTheRowStrideEqualsACopiedWindow) {
  const PlaneGrid field(20, 10);
  const int first_x = 4;
  const int first_y = 3;
  const int window_nx = 9;
  const int window_ny = 5;

  HeightGridView<double> in_place = field.view;
  in_place.heights_m = field.heights_m.data() + first_y * field.view.nx + first_x;
  in_place.nx = window_nx;
  in_place.ny = window_ny;
  in_place.origin_m +=
      Eigen::Vector2d(first_x * field.view.spacing_x_m, first_y * field.view.spacing_y_m);

  std::vector<double> copied;
  for (int iy = 0; iy < window_ny; ++iy) {
    for (int ix = 0; ix < window_nx; ++ix) {
      copied.push_back(
          field.heights_m[static_cast<std::size_t>((first_y + iy) * field.view.nx + first_x + ix)]);
    }
  }
  HeightGridView<double> copy_view = in_place;
  copy_view.heights_m = copied.data();
  copy_view.row_stride = window_nx;

  const MeshData a = gridMesh(in_place, 2);
  const MeshData b = gridMesh(copy_view, 2);
  // The same samples through the same arithmetic: the same bits.
  EXPECT_EQ(a.positions_m, b.positions_m);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.indices, b.indices);
}

TEST(GridMesh, GivesAVGrooveWallsFacingEachOther) {
  // A 60 mm wide, 70 mm deep V-groove along x at y = 0, 5 mm samples.
  const int nx = 3;
  const int ny = 41;
  const double spacing_m = 0.005;
  std::vector<float> heights_m;
  for (int iy = 0; iy < ny; ++iy) {
    const double y_m = -0.1 + iy * spacing_m;
    const double depth_m = std::max(0.0, 0.07 * (1.0 - std::abs(y_m) / 0.03));
    for (int ix = 0; ix < nx; ++ix) {
      heights_m.push_back(static_cast<float>(-depth_m));
    }
  }
  HeightGridView<float> view{heights_m.data(), nx, ny, nx, {0.0, -0.1}, spacing_m, spacing_m};
  const MeshData mesh = gridMesh(view);
  // Row 16 is at y = -0.02 (left wall), row 24 at y = +0.02 (right wall).
  const Eigen::Vector3f left_wall = mesh.normals[16 * nx];
  const Eigen::Vector3f right_wall = mesh.normals[24 * nx];
  const Eigen::Vector3f expected_left = Eigen::Vector3f(0.0f, 0.07f / 0.03f, 1.0f).normalized();
  EXPECT_TRUE(left_wall.isApprox(expected_left, kMeshTolerance));
  EXPECT_TRUE(right_wall.isApprox(Eigen::Vector3f(0.0f, -expected_left.y(), expected_left.z()),
                                  kMeshTolerance));
  EXPECT_TRUE(mesh.normals[0].isApprox(Eigen::Vector3f::UnitZ(), kMeshTolerance));
}

TEST(GridMesh, RejectsBadGrids) {
  const PlaneGrid plane(4, 4);
  const auto expectRejected = [&](auto change, int decimation = 1) {
    HeightGridView<double> view = plane.view;
    change(view);
    EXPECT_THROW(gridMesh(view, decimation), std::invalid_argument);
  };
  expectRejected([](HeightGridView<double>& v) { v.heights_m = nullptr; });
  expectRejected([](HeightGridView<double>& v) { v.nx = 1; });
  expectRejected([](HeightGridView<double>& v) { v.ny = 0; });
  expectRejected([](HeightGridView<double>& v) { v.row_stride = v.nx - 1; });
  expectRejected([](HeightGridView<double>& v) { v.spacing_x_m = 0.0; });
  expectRejected([](HeightGridView<double>& v) { v.spacing_y_m = -0.01; });
  expectRejected([](HeightGridView<double>&) {}, 0);

  std::vector<double> with_nan = plane.heights_m;
  with_nan[5] = std::nan("");
  HeightGridView<double> view = plane.view;
  view.heights_m = with_nan.data();
  EXPECT_THROW(gridMesh(view), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::render
