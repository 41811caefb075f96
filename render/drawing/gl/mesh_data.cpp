#include "render/drawing/gl/mesh_data.hpp"

#include <stdexcept>
#include <string>

namespace rowsim::render {

void validateMeshData(const MeshData& mesh) {
  if (mesh.indices.empty()) {
    throw std::invalid_argument("MeshData has no triangles; expected at least 3 indices");
  }
  if (mesh.indices.size() % 3 != 0) {
    throw std::invalid_argument("MeshData has " + std::to_string(mesh.indices.size()) +
                                " indices; expected a multiple of 3 (a triangle list)");
  }
  if (mesh.normals.size() != mesh.positions_m.size()) {
    throw std::invalid_argument("MeshData has " + std::to_string(mesh.positions_m.size()) +
                                " positions but " + std::to_string(mesh.normals.size()) +
                                " normals; expected one normal per position");
  }
  for (std::size_t i = 0; i < mesh.positions_m.size(); ++i) {
    if (!mesh.positions_m[i].allFinite() || !mesh.normals[i].allFinite()) {
      throw std::invalid_argument("MeshData vertex " + std::to_string(i) +
                                  " has a non-finite position or normal");
    }
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.positions_m.size()) {
      throw std::invalid_argument("MeshData index " + std::to_string(i) + " is " +
                                  std::to_string(mesh.indices[i]) + "; expected less than " +
                                  std::to_string(mesh.positions_m.size()) +
                                  " (the number of positions)");
    }
  }
}

}  // namespace rowsim::render
