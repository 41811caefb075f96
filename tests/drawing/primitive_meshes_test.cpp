#include "render/drawing/gl/primitive_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "mesh_checks.hpp"

namespace rowsim::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Relative error of a volume summed over float vertices.
constexpr double kVolumeRelativeTolerance = 1e-5;

TEST(BoxMesh, IsAClosedOutwardBoxOfTheGivenSize) {
  const Eigen::Vector3f size_m(0.4f, 1.2f, 0.3f);
  const MeshData box = boxMesh(size_m);
  EXPECT_EQ(box.positions_m.size(), 24u);  // 4 corners a face, each with the face's normal
  EXPECT_EQ(box.indices.size(), 36u);
  expectConvexOutwardMesh(box);
  EXPECT_NEAR(signedVolume_m3(box), 0.4 * 1.2 * 0.3, 0.144 * kVolumeRelativeTolerance);
  for (const Eigen::Vector3f& p : box.positions_m) {
    EXPECT_TRUE(p.cwiseAbs().isApprox(0.5f * size_m, kMeshTolerance));
  }
}

TEST(CylinderMesh, IsAClosedOutwardPrismAlongZ) {
  const float radius_m = 0.25f;
  const float length_m = 0.8f;
  const int segments = 16;
  const MeshData cylinder = cylinderMesh(radius_m, length_m, segments);
  EXPECT_EQ(cylinder.indices.size(), 3u * 4u * segments);  // 2 side + 2 cap triangles a segment
  expectConvexOutwardMesh(cylinder);
  // The inscribed 16-gon's area times the length.
  const double expected_m3 =
      0.5 * segments * radius_m * radius_m * std::sin(2.0 * kPi / segments) * length_m;
  EXPECT_NEAR(signedVolume_m3(cylinder), expected_m3, expected_m3 * kVolumeRelativeTolerance);
  for (const Eigen::Vector3f& p : cylinder.positions_m) {
    EXPECT_LE(std::abs(p.z()), 0.5f * length_m + kMeshTolerance);
    EXPECT_LE(p.head<2>().norm(), radius_m + kMeshTolerance);
  }
}

TEST(SphereMesh, HasAllVerticesOnTheSphereWithRadialNormals) {
  const float radius_m = 0.3f;
  const MeshData sphere = sphereMesh(radius_m, 32, 16);
  expectConvexOutwardMesh(sphere);
  for (std::size_t i = 0; i < sphere.positions_m.size(); ++i) {
    EXPECT_NEAR(sphere.positions_m[i].norm(), radius_m, kMeshTolerance);
    EXPECT_TRUE(sphere.normals[i].isApprox(sphere.positions_m[i] / radius_m, kMeshTolerance));
  }
  // An inscribed polyhedron: a little less than the sphere's volume (about
  // 1.6 % less at 32 x 16).
  const double sphere_m3 = 4.0 / 3.0 * kPi * std::pow(radius_m, 3);
  EXPECT_LT(signedVolume_m3(sphere), sphere_m3);
  EXPECT_GT(signedVolume_m3(sphere), 0.98 * sphere_m3);
}

TEST(PrimitiveMeshes, RejectBadSizesAndSegmentCounts) {
  EXPECT_THROW(boxMesh({0.0f, 1.0f, 1.0f}), std::invalid_argument);
  EXPECT_THROW(boxMesh({1.0f, -1.0f, 1.0f}), std::invalid_argument);
  EXPECT_THROW(cylinderMesh(0.0f, 1.0f), std::invalid_argument);
  EXPECT_THROW(cylinderMesh(1.0f, std::nanf("")), std::invalid_argument);
  EXPECT_THROW(cylinderMesh(1.0f, 1.0f, 2), std::invalid_argument);
  EXPECT_THROW(sphereMesh(-1.0f), std::invalid_argument);
  EXPECT_THROW(sphereMesh(1.0f, 2, 8), std::invalid_argument);
  EXPECT_THROW(sphereMesh(1.0f, 8, 1), std::invalid_argument);
}

TEST(ComputeVertexNormals, GivesTheWindingNormalOfAFlatTriangle) {
  MeshData mesh;
  mesh.positions_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.indices = {0, 1, 2};
  computeVertexNormals(mesh);
  ASSERT_EQ(mesh.normals.size(), 3u);
  for (const Eigen::Vector3f& n : mesh.normals) {
    EXPECT_TRUE(n.isApprox(Eigen::Vector3f::UnitZ(), kMeshTolerance));
  }
}

TEST(ComputeVertexNormals, WeightsSharedVerticesByTriangleArea) {
  // A fold along the y axis: a 1 x 1 triangle facing +z and a 2 x 1 one
  // (twice the area) facing +x share the edge from (0,0,0) to (0,1,0).
  MeshData mesh;
  mesh.positions_m = {{0, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, 0, 2}};
  mesh.indices = {0, 1, 2, 0, 1, 3};
  computeVertexNormals(mesh);
  const Eigen::Vector3f expected_shared = Eigen::Vector3f(2.0f, 0.0f, 1.0f).normalized();
  EXPECT_TRUE(mesh.normals[0].isApprox(expected_shared, kMeshTolerance));
  EXPECT_TRUE(mesh.normals[1].isApprox(expected_shared, kMeshTolerance));
  EXPECT_TRUE(mesh.normals[2].isApprox(Eigen::Vector3f::UnitZ(), kMeshTolerance));
  EXPECT_TRUE(mesh.normals[3].isApprox(Eigen::Vector3f::UnitX(), kMeshTolerance));
}

TEST(ComputeVertexNormals, MakesAFlatShadedSoupOfABoxValid) {
  // A box without shared vertices (as from an STL file), normals thrown away.
  MeshData soup = boxMesh({1.0f, 2.0f, 3.0f});
  soup.normals.clear();
  computeVertexNormals(soup);
  expectConvexOutwardMesh(soup);
}

TEST(ComputeVertexNormals, RejectsIndicesOutsideThePositions) {
  MeshData mesh;
  mesh.positions_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.indices = {0, 1, 3};
  EXPECT_THROW(computeVertexNormals(mesh), std::invalid_argument);
  mesh.indices = {0, 1};
  EXPECT_THROW(computeVertexNormals(mesh), std::invalid_argument);
}

TEST(ValidateMeshData, NamesEachMalformation) {
  const MeshData good = boxMesh({1.0f, 1.0f, 1.0f});
  EXPECT_NO_THROW(validateMeshData(good));
  MeshData no_triangles;
  EXPECT_THROW(validateMeshData(no_triangles), std::invalid_argument);
  MeshData bad_index = good;
  bad_index.indices.back() = 24;
  EXPECT_THROW(validateMeshData(bad_index), std::invalid_argument);
  MeshData partial_triangle = good;
  partial_triangle.indices.pop_back();
  EXPECT_THROW(validateMeshData(partial_triangle), std::invalid_argument);
  MeshData missing_normal = good;
  missing_normal.normals.pop_back();
  EXPECT_THROW(validateMeshData(missing_normal), std::invalid_argument);
  MeshData not_finite = good;
  not_finite.positions_m[3].y() = std::nanf("");
  EXPECT_THROW(validateMeshData(not_finite), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::render
