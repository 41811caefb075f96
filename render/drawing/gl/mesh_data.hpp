// A triangle mesh as the renderer takes it: plain arrays in the mesh's own
// frame M, metres. Triangles wind counter-clockwise seen from the side their
// normals point to (the renderer lights back faces with the flipped normal).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace rowsim::render {

struct MeshData {
  std::vector<Eigen::Vector3f> positions_m;  // vertex positions, mesh frame M [m]
  std::vector<Eigen::Vector3f> normals;      // unit vertex normals, mesh frame M; one per position
  std::vector<std::uint32_t> indices;        // triangle list into positions_m, 3 per triangle
};

// Throws std::invalid_argument, naming the first problem, unless the mesh has
// at least one triangle, one normal per position, finite values, and every
// index inside positions_m.
void validateMeshData(const MeshData& mesh);

}  // namespace rowsim::render
