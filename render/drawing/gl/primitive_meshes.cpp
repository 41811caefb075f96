#include "render/drawing/gl/primitive_meshes.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sim/core/units.hpp"

namespace rowsim::render {
namespace {

void requirePositiveLength(float value_m, const char* what) {
  if (!(value_m > 0.0f) || !std::isfinite(value_m)) {
    throw std::invalid_argument(std::string(what) + " is " + std::to_string(value_m) +
                                " m; expected a finite length > 0");
  }
}

void requireAtLeast(int value, int minimum, const char* what) {
  if (value < minimum) {
    throw std::invalid_argument(std::string(what) + " is " + std::to_string(value) +
                                "; expected at least " + std::to_string(minimum));
  }
}

std::uint32_t addVertex(MeshData& mesh, const Eigen::Vector3f& p_m, const Eigen::Vector3f& n) {
  mesh.positions_m.push_back(p_m);
  mesh.normals.push_back(n);
  return static_cast<std::uint32_t>(mesh.positions_m.size() - 1);
}

void addTriangle(MeshData& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

}  // namespace

MeshData boxMesh(const Eigen::Vector3f& size_m) {
  requirePositiveLength(size_m.x(), "boxMesh size_m.x");
  requirePositiveLength(size_m.y(), "boxMesh size_m.y");
  requirePositiveLength(size_m.z(), "boxMesh size_m.z");
  const Eigen::Vector3f half_m = 0.5f * size_m;
  MeshData mesh;
  for (int axis = 0; axis < 3; ++axis) {
    for (const float sign : {1.0f, -1.0f}) {
      const Eigen::Vector3f n = sign * Eigen::Vector3f::Unit(axis);
      // Tangents with u x v = n, so corners in the order below wind
      // counter-clockwise seen from outside.
      Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3);
      Eigen::Vector3f v = Eigen::Vector3f::Unit((axis + 2) % 3);
      if (sign < 0.0f) {
        std::swap(u, v);
      }
      const Eigen::Vector3f centre_m = n.cwiseProduct(half_m);
      const Eigen::Vector3f du_m = u.cwiseProduct(half_m);
      const Eigen::Vector3f dv_m = v.cwiseProduct(half_m);
      const std::uint32_t first = addVertex(mesh, centre_m - du_m - dv_m, n);
      addVertex(mesh, centre_m + du_m - dv_m, n);
      addVertex(mesh, centre_m + du_m + dv_m, n);
      addVertex(mesh, centre_m - du_m + dv_m, n);
      addTriangle(mesh, first, first + 1, first + 2);
      addTriangle(mesh, first, first + 2, first + 3);
    }
  }
  return mesh;
}

MeshData cylinderMesh(float radius_m, float length_m, int segments) {
  requirePositiveLength(radius_m, "cylinderMesh radius_m");
  requirePositiveLength(length_m, "cylinderMesh length_m");
  requireAtLeast(segments, 3, "cylinderMesh segments");
  const float half_length_m = 0.5f * length_m;
  const auto radial = [&](int k) {
    const float angle_rad =
        2.0f * kPiF * static_cast<float>(k % segments) / static_cast<float>(segments);
    return Eigen::Vector3f(std::cos(angle_rad), std::sin(angle_rad), 0.0f);
  };
  const auto segmentCount = static_cast<std::uint32_t>(segments);
  MeshData mesh;

  // Side: a bottom and a top ring with radial normals.
  for (int k = 0; k < segments; ++k) {
    const Eigen::Vector3f n = radial(k);
    addVertex(mesh, radius_m * n - half_length_m * Eigen::Vector3f::UnitZ(), n);
    addVertex(mesh, radius_m * n + half_length_m * Eigen::Vector3f::UnitZ(), n);
  }
  for (std::uint32_t k = 0; k < segmentCount; ++k) {
    const std::uint32_t bottom = 2 * k;
    const std::uint32_t next_bottom = 2 * ((k + 1) % segmentCount);
    addTriangle(mesh, bottom, next_bottom, next_bottom + 1);
    addTriangle(mesh, bottom, next_bottom + 1, bottom + 1);
  }

  // Caps: a fan around a centre vertex, with the cap's flat normal.
  for (const float sign : {1.0f, -1.0f}) {
    const Eigen::Vector3f n = sign * Eigen::Vector3f::UnitZ();
    const std::uint32_t centre = addVertex(mesh, half_length_m * n, n);
    for (int k = 0; k < segments; ++k) {
      addVertex(mesh, radius_m * radial(k) + half_length_m * n, n);
    }
    for (std::uint32_t k = 0; k < segmentCount; ++k) {
      const std::uint32_t here = centre + 1 + k;
      const std::uint32_t next = centre + 1 + (k + 1) % segmentCount;
      if (sign > 0.0f) {
        addTriangle(mesh, centre, here, next);
      } else {
        addTriangle(mesh, centre, next, here);
      }
    }
  }
  return mesh;
}

MeshData sphereMesh(float radius_m, int segments, int rings) {
  requirePositiveLength(radius_m, "sphereMesh radius_m");
  requireAtLeast(segments, 3, "sphereMesh segments");
  requireAtLeast(rings, 2, "sphereMesh rings");
  const auto segmentCount = static_cast<std::uint32_t>(segments);
  MeshData mesh;
  const std::uint32_t north =
      addVertex(mesh, radius_m * Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitZ());
  // Latitude rings 1..rings-1 from the north pole down; ring r's vertex k is
  // at 1 + (r - 1) * segments + k.
  for (int ring = 1; ring < rings; ++ring) {
    const float polar_rad = kPiF * static_cast<float>(ring) / static_cast<float>(rings);
    for (int k = 0; k < segments; ++k) {
      const float azimuth_rad = 2.0f * kPiF * static_cast<float>(k) / static_cast<float>(segments);
      const Eigen::Vector3f n(std::sin(polar_rad) * std::cos(azimuth_rad),
                              std::sin(polar_rad) * std::sin(azimuth_rad), std::cos(polar_rad));
      addVertex(mesh, radius_m * n, n);
    }
  }
  const std::uint32_t south =
      addVertex(mesh, -radius_m * Eigen::Vector3f::UnitZ(), -Eigen::Vector3f::UnitZ());

  const auto vertex = [&](std::uint32_t ring, std::uint32_t k) {
    return 1 + (ring - 1) * segmentCount + k % segmentCount;
  };
  const auto last_ring = static_cast<std::uint32_t>(rings - 1);
  for (std::uint32_t k = 0; k < segmentCount; ++k) {
    addTriangle(mesh, north, vertex(1, k), vertex(1, k + 1));
    for (std::uint32_t ring = 1; ring < last_ring; ++ring) {
      addTriangle(mesh, vertex(ring, k), vertex(ring + 1, k), vertex(ring + 1, k + 1));
      addTriangle(mesh, vertex(ring, k), vertex(ring + 1, k + 1), vertex(ring, k + 1));
    }
    addTriangle(mesh, south, vertex(last_ring, k + 1), vertex(last_ring, k));
  }
  return mesh;
}

void computeVertexNormals(MeshData& mesh) {
  if (mesh.indices.size() % 3 != 0) {
    throw std::invalid_argument("computeVertexNormals: " + std::to_string(mesh.indices.size()) +
                                " indices; expected a multiple of 3 (a triangle list)");
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.positions_m.size()) {
      throw std::invalid_argument("computeVertexNormals: index " + std::to_string(i) + " is " +
                                  std::to_string(mesh.indices[i]) + "; expected less than " +
                                  std::to_string(mesh.positions_m.size()) +
                                  " (the number of positions)");
    }
  }
  mesh.normals.assign(mesh.positions_m.size(), Eigen::Vector3f::Zero());
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t];
    const std::uint32_t b = mesh.indices[t + 1];
    const std::uint32_t c = mesh.indices[t + 2];
    // The cross product's length is twice the triangle's area: the weight.
    const Eigen::Vector3f weighted_normal = (mesh.positions_m[b] - mesh.positions_m[a])
                                                .cross(mesh.positions_m[c] - mesh.positions_m[a]);
    mesh.normals[a] += weighted_normal;
    mesh.normals[b] += weighted_normal;
    mesh.normals[c] += weighted_normal;
  }
  for (Eigen::Vector3f& n : mesh.normals) {
    const float length = n.norm();
    n = length > 0.0f ? Eigen::Vector3f(n / length) : Eigen::Vector3f::UnitZ();
  }
}

}  // namespace rowsim::render
