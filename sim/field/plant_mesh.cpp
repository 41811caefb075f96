#include "sim/field/plant_mesh.hpp"

#include <algorithm>
#include <cmath>

#include "sim/core/units.hpp"

namespace rowsim::field {
namespace {

constexpr double kStemFootDepth_m =
    0.005;  // stem reaches below the foot to meet sloping, rough soil
constexpr double kPetioleWidth_m = 0.0015;  // a soybean petiole is 1-2 mm thick
constexpr double kMinNodeFraction = 0.25;   // lowest top node, as a fraction of the plant height

// Appends a prism of `sides` faces around the segment from -> to, with
// circumscribed radius width / 2 and a cap at `to` (the foot end is buried
// or hidden inside the stem, so it gets none).
void appendPrism(geometry::TriangleMesh& mesh, const Eigen::Vector3d& from_P,
                 const Eigen::Vector3d& to_P, double width_m, int sides) {
  const Eigen::Vector3d axis = (to_P - from_P).normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal();
  const Eigen::Vector3d v = axis.cross(u);  // (u, v, axis) right-handed: faces wind outwards
  const auto first = static_cast<std::uint32_t>(mesh.vertices_m.size());
  for (int i = 0; i < sides; ++i) {
    const double angle_rad = 2.0 * kPi * i / sides;
    const Eigen::Vector3d radial =
        0.5 * width_m * (std::cos(angle_rad) * u + std::sin(angle_rad) * v);
    mesh.vertices_m.push_back(from_P + radial);
    mesh.vertices_m.push_back(to_P + radial);
  }
  const auto foot = [first](int i) { return first + 2 * static_cast<std::uint32_t>(i); };
  const auto head = [first](int i) { return first + 2 * static_cast<std::uint32_t>(i) + 1; };
  for (int i = 0; i < sides; ++i) {
    const int j = (i + 1) % sides;
    mesh.triangles.push_back({foot(i), foot(j), head(j)});
    mesh.triangles.push_back({foot(i), head(j), head(i)});
  }
  for (int i = 1; i + 1 < sides; ++i) mesh.triangles.push_back({head(0), head(i), head(i + 1)});
}

Eigen::Matrix3d leafRotation(const LeafShape& leaf) {
  // Pitch about -y lifts the +x midrib towards +z.
  return (Eigen::AngleAxisd(leaf.azimuth_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(-leaf.pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(leaf.roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

geometry::TriangleMesh buildPlantMesh(const PlantShape& shape,
                                      const geometry::TriangleMesh& leaflet_L,
                                      double leaflet_length_m) {
  // Leaves first, relative to a top node at the origin, to learn how far they rise.
  geometry::TriangleMesh mesh;
  std::vector<Eigen::Vector3d> petiole_ends_N;
  double rise_m = 0.0;
  for (const LeafShape& leaf : shape.leaves) {
    const Eigen::Matrix3d R_NL = leafRotation(leaf);
    const Eigen::Vector3d base_N = R_NL * Eigen::Vector3d(leaf.petiole_length_m, 0.0, 0.0);
    const double scale = leaf.length_m / leaflet_length_m;
    const auto first = static_cast<std::uint32_t>(mesh.vertices_m.size());
    for (const Eigen::Vector3d& p_L : leaflet_L.vertices_m) {
      mesh.vertices_m.push_back(base_N + R_NL * (scale * p_L));
      rise_m = std::max(rise_m, mesh.vertices_m.back().z());
    }
    for (const auto& t : leaflet_L.triangles)
      mesh.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
    if (leaf.petiole_length_m > 0.0) petiole_ends_N.push_back(base_N);
  }
  const double node_z_m = std::max(shape.height_m - rise_m, kMinNodeFraction * shape.height_m);
  const Eigen::Vector3d node_P(0.0, 0.0, node_z_m);
  for (Eigen::Vector3d& p : mesh.vertices_m) p += node_P;

  appendPrism(mesh, Eigen::Vector3d(0.0, 0.0, -kStemFootDepth_m), node_P, shape.stem_width_m, 4);
  for (const Eigen::Vector3d& end_N : petiole_ends_N)
    appendPrism(mesh, node_P, node_P + end_N, kPetioleWidth_m, 3);
  return mesh;
}

}  // namespace rowsim::field
