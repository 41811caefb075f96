#include "sim/geometry/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rowsim::geometry {
namespace {

// Rotations and translations of unit-sized coordinates lose a few ulp.
constexpr double kRoundingTolerance_m = 1e-12;

TriangleMesh unitTriangle() {
  TriangleMesh mesh;
  mesh.vertices_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  return mesh;
}

TEST(TransformMesh, MovesEveryVertexAndKeepsTriangles) {
  TriangleMesh mesh = unitTriangle();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.rotate(
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));  // quarter turn about z, then ...
  X.pretranslate(Eigen::Vector3d(1, 2, 3));                    // ... a shift
  transformMesh(mesh, X);
  EXPECT_TRUE(mesh.vertices_m[0].isApprox(Eigen::Vector3d(1, 2, 3), kRoundingTolerance_m));
  EXPECT_NEAR((mesh.vertices_m[1] - Eigen::Vector3d(1, 3, 3)).norm(), 0.0,
              kRoundingTolerance_m);  // +x turned to +y
  EXPECT_NEAR((mesh.vertices_m[2] - Eigen::Vector3d(0, 2, 3)).norm(), 0.0,
              kRoundingTolerance_m);  // +y turned to -x
  EXPECT_EQ(mesh.triangles, unitTriangle().triangles);
}

TEST(AppendMesh, OffsetsTheAppendedIndices) {
  TriangleMesh dst = unitTriangle();
  TriangleMesh src = unitTriangle();
  src.vertices_m.push_back({5, 5, 5});
  src.triangles.push_back({1, 3, 2});
  appendMesh(dst, src);
  ASSERT_EQ(dst.vertices_m.size(), 7u);
  ASSERT_EQ(dst.triangles.size(), 3u);
  EXPECT_EQ(dst.triangles[1], (std::array<std::uint32_t, 3>{3, 4, 5}));
  EXPECT_EQ(dst.triangles[2], (std::array<std::uint32_t, 3>{4, 6, 5}));
  EXPECT_EQ(dst.vertices_m[6], Eigen::Vector3d(5, 5, 5));
}

TEST(AppendMesh, AppendingAMeshToItselfDoublesIt) {
  TriangleMesh mesh = unitTriangle();
  appendMesh(mesh, mesh);
  ASSERT_EQ(mesh.vertices_m.size(), 6u);
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.triangles[1], (std::array<std::uint32_t, 3>{3, 4, 5}));
  EXPECT_EQ(mesh.vertices_m[4], Eigen::Vector3d(1, 0, 0));
}

TEST(Bounds, EnclosesAllVertices) {
  TriangleMesh mesh = unitTriangle();
  mesh.vertices_m.push_back({-2, 0.5, 4});
  const Eigen::AlignedBox3d box = bounds(mesh);
  EXPECT_EQ(box.min(), Eigen::Vector3d(-2, 0, 0));
  EXPECT_EQ(box.max(), Eigen::Vector3d(1, 1, 4));
}

TEST(Bounds, IsEmptyForAMeshWithoutVertices) { EXPECT_TRUE(bounds(TriangleMesh{}).isEmpty()); }

}  // namespace
}  // namespace rowsim::geometry
