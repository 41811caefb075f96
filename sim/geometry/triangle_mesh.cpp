#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::geometry {

void transformMesh(TriangleMesh& mesh, const Eigen::Isometry3d& X) {
  for (Eigen::Vector3d& v : mesh.vertices_m) v = X * v;
}

void appendMesh(TriangleMesh& dst, const TriangleMesh& src) {
  if (&dst == &src) {
    // Reading src while growing the same vectors would read moved storage.
    const TriangleMesh copy = src;
    appendMesh(dst, copy);
    return;
  }
  const auto offset = static_cast<std::uint32_t>(dst.vertices_m.size());
  dst.vertices_m.insert(dst.vertices_m.end(), src.vertices_m.begin(), src.vertices_m.end());
  // No exact reserve here: growing to exactly the new size on every append
  // copies the whole mesh each time (quadratic for a tile of many plants);
  // push_back's geometric growth keeps merging linear.
  for (const auto& t : src.triangles)
    dst.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

Eigen::AlignedBox3d bounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;  // default-constructed box is empty
  for (const Eigen::Vector3d& v : mesh.vertices_m) box.extend(v);
  return box;
}

}  // namespace rowsim::geometry
