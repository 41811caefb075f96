#include "sim/field/plant_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/core/units.hpp"
#include "sim/geometry/point_set.hpp"

namespace rowsim::field {
namespace {

constexpr double kStemFootDepth_m =
    0.005;  // stem reaches below the foot to meet sloping, rough soil
constexpr double kPetioleWidth_m = 0.0015;    // a soybean petiole is 1-2 mm thick
constexpr double kPetioluleWidth_m = 0.0010;  // a petiolule, thinner than its petiole
constexpr double kMinNodeFraction = 0.25;     // lowest top node, as a fraction of the plant height

// Appends a prism of `sides` faces around the segment from -> to, with
// circumscribed radius width / 2 and a cap at `to` (the foot end is buried
// or hidden inside the stem or petiole, so it gets none).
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

// Turns frame L (midrib +x, upper side +z) to a direction: pitch about -y
// lifts the +x midrib towards +z, then the azimuth turns it about z.
Eigen::Matrix3d rotation(double azimuth_rad, double pitch_rad, double roll_rad) {
  return (Eigen::AngleAxisd(azimuth_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(-pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Where a leaf's parts lie relative to its node [m, frame P moved to the node].
struct PlacedLeaf {
  Eigen::Vector3d petiole_end_N;
  std::vector<Eigen::Vector3d> leaflet_bases_N;  // one per leaflet
  std::vector<Eigen::Matrix3d> R_NL;             // one per leaflet
  std::vector<double> scales;                    // one per leaflet: template to blade length
};

PlacedLeaf placeLeaf(const LeafShape& leaf, double leaflet_length_m) {
  PlacedLeaf placed;
  placed.petiole_end_N = rotation(leaf.azimuth_rad, leaf.pitch_rad, 0.0) *
                         Eigen::Vector3d(leaf.petiole_length_m, 0.0, 0.0);
  for (const LeafletShape& leaflet : leaf.leaflets) {
    const Eigen::Matrix3d R = rotation(leaflet.azimuth_rad, leaflet.pitch_rad, leaflet.roll_rad);
    placed.R_NL.push_back(R);
    placed.leaflet_bases_N.push_back(placed.petiole_end_N +
                                     R * Eigen::Vector3d(leaflet.petiolule_length_m, 0.0, 0.0));
    placed.scales.push_back(leaflet.length_m / leaflet_length_m);
  }
  return placed;
}

// Every blade vertex of `leaf` relative to its node [m].
std::vector<Eigen::Vector3d> bladePoints_N(const LeafShape& leaf,
                                           const geometry::TriangleMesh& leaflet_L,
                                           double leaflet_length_m) {
  const PlacedLeaf placed = placeLeaf(leaf, leaflet_length_m);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t k = 0; k < leaf.leaflets.size(); ++k) {
    for (const Eigen::Vector3d& p_L : leaflet_L.vertices_m)
      points.push_back(placed.leaflet_bases_N[k] + placed.R_NL[k] * (placed.scales[k] * p_L));
  }
  return points;
}

}  // namespace

geometry::TriangleMesh buildPlantMesh(const PlantShape& shape,
                                      const geometry::TriangleMesh& leaflet_L,
                                      double leaflet_length_m) {
  // The top node: the lowest at which some leaf reaches height_m.
  double top_node_z_m = std::numeric_limits<double>::infinity();
  std::vector<std::vector<Eigen::Vector3d>> blades_N;
  for (const LeafShape& leaf : shape.leaves) {
    blades_N.push_back(bladePoints_N(leaf, leaflet_L, leaflet_length_m));
    double rise_m = 0.0;
    for (const Eigen::Vector3d& p_N : blades_N.back()) rise_m = std::max(rise_m, p_N.z());
    top_node_z_m = std::min(top_node_z_m, (shape.height_m - rise_m) / leaf.node_fraction);
  }
  top_node_z_m = std::max(top_node_z_m, kMinNodeFraction * shape.height_m);

  geometry::TriangleMesh mesh;
  double stem_top_z_m = 0.0;
  for (std::size_t i = 0; i < shape.leaves.size(); ++i) {
    const Eigen::Vector3d node_P(0.0, 0.0, shape.leaves[i].node_fraction * top_node_z_m);
    stem_top_z_m = std::max(stem_top_z_m, node_P.z());
    const std::size_t per_leaflet = leaflet_L.vertices_m.size();
    for (std::size_t k = 0; k < shape.leaves[i].leaflets.size(); ++k) {
      const auto first = static_cast<std::uint32_t>(mesh.vertices_m.size());
      for (std::size_t j = 0; j < per_leaflet; ++j)
        mesh.vertices_m.push_back(node_P + blades_N[i][k * per_leaflet + j]);
      for (const auto& t : leaflet_L.triangles)
        mesh.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
    }
  }
  appendPrism(mesh, Eigen::Vector3d(0.0, 0.0, -kStemFootDepth_m),
              Eigen::Vector3d(0.0, 0.0, stem_top_z_m), shape.stem_width_m, 4);
  for (const LeafShape& leaf : shape.leaves) {
    const Eigen::Vector3d node_P(0.0, 0.0, leaf.node_fraction * top_node_z_m);
    const PlacedLeaf placed = placeLeaf(leaf, leaflet_length_m);
    if (leaf.petiole_length_m > 0.0)
      appendPrism(mesh, node_P, node_P + placed.petiole_end_N, kPetioleWidth_m, 3);
    for (std::size_t k = 0; k < leaf.leaflets.size(); ++k) {
      if (leaf.leaflets[k].petiolule_length_m > 0.0) {
        appendPrism(mesh, node_P + placed.petiole_end_N, node_P + placed.leaflet_bases_N[k],
                    kPetioluleWidth_m, 3);
      }
    }
  }
  return mesh;
}

double canopySpan_m(const PlantShape& shape, const geometry::TriangleMesh& leaflet_L,
                    double leaflet_length_m) {
  std::vector<Eigen::Vector2d> points_xy;
  for (const LeafShape& leaf : shape.leaves) {
    for (const Eigen::Vector3d& p_N : bladePoints_N(leaf, leaflet_L, leaflet_length_m))
      points_xy.push_back(p_N.head<2>());
  }
  return std::sqrt(geometry::largestSquaredDistance_m2(points_xy));
}

void scaleLeaves(PlantShape& shape, double factor) {
  for (LeafShape& leaf : shape.leaves) {
    leaf.petiole_length_m *= factor;
    for (LeafletShape& leaflet : leaf.leaflets) {
      leaflet.petiolule_length_m *= factor;
      leaflet.length_m *= factor;
    }
  }
}

}  // namespace rowsim::field
