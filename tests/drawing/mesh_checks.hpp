// Checks shared by the mesh tests: properties every closed, outward-wound
// solid mesh has, whatever its shape.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "render/drawing/gl/mesh_data.hpp"

namespace rowsim::render {

// Single-precision geometry of metre-scale meshes.
constexpr float kMeshTolerance = 1e-5f;

// Enclosed volume by the divergence theorem [m^3]: positive when every
// triangle winds counter-clockwise seen from outside.
inline double signedVolume_m3(const MeshData& mesh) {
  double volume = 0.0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3d a = mesh.positions_m[mesh.indices[t]].cast<double>();
    const Eigen::Vector3d b = mesh.positions_m[mesh.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions_m[mesh.indices[t + 2]].cast<double>();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

// For a convex mesh around the origin: valid, unit normals, and each
// triangle's winding normal points away from the origin and agrees with its
// vertex normals (they lie in the same half space).
inline void expectConvexOutwardMesh(const MeshData& mesh) {
  ASSERT_NO_THROW(validateMeshData(mesh));
  for (const Eigen::Vector3f& n : mesh.normals) {
    EXPECT_NEAR(n.norm(), 1.0f, kMeshTolerance);
  }
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3f& a = mesh.positions_m[mesh.indices[t]];
    const Eigen::Vector3f& b = mesh.positions_m[mesh.indices[t + 1]];
    const Eigen::Vector3f& c = mesh.positions_m[mesh.indices[t + 2]];
    const Eigen::Vector3f winding_normal = (b - a).cross(c - a);
    const Eigen::Vector3f centroid = (a + b + c) / 3.0f;
    EXPECT_GT(winding_normal.dot(centroid), 0.0f) << "triangle " << t / 3 << " faces inwards";
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_GT(winding_normal.dot(mesh.normals[mesh.indices[t + k]]), 0.0f)
          << "triangle " << t / 3 << " winds against its vertex normal " << k;
    }
  }
}

}  // namespace rowsim::render
