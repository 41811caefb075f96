#pragma once
// The geometry of one plant, built from a template leaflet mesh: a stem
// standing on the ground, leaves on petioles at the stem's top node.
//
// Frame P of a plant: origin at the stem's foot on the ground, axes parallel
// to the world's (z up), so a plant is placed by translation alone.

#include <vector>

#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::field {

struct LeafShape {
  double azimuth_rad = 0.0;  // direction the leaf points, from P's +x towards +y [rad]
  double pitch_rad = 0.0;    // rise of petiole and midrib above the horizontal [rad, tip up > 0]
  double roll_rad =
      0.0;  // twist of the blade about its midrib [rad, right-handed about the midrib]
  double petiole_length_m = 0.0;  // from the stem's top node to the blade's base [m, >= 0]
  double length_m = 0.0;          // blade length, base to tip [m, > 0]
};

struct PlantShape {
  double height_m = 0.0;          // top of the highest leaf above the foot [m, P z]
  double stem_width_m = 0.0;      // stem diameter (circumscribed, square prism) [m]
  std::vector<LeafShape> leaves;  // all attached at the stem's top node
};

// The mesh of `shape` [m, frame P]. Each leaf is leaflet_L (frame L: petiole
// at the origin, midrib along +x, upper side +z; see
// models/plants/README.md) scaled by length_m / leaflet_length_m, rolled,
// pitched, turned to its azimuth and moved to its petiole's end. The top
// node is placed so the highest leaf point lands at height_m; when the
// leaves alone rise more than 3/4 of the height, the node stays at 1/4 of
// it and the top ends higher. The stem reaches 5 mm below the foot, so a
// plant on sloping soil shows no gap. Petioles are triangular prisms 1.5 mm
// across. Triangles: 28 per leaf with the shipped leaflet, 10 for the stem,
// 7 per petiole.
geometry::TriangleMesh buildPlantMesh(const PlantShape& shape,
                                      const geometry::TriangleMesh& leaflet_L,
                                      double leaflet_length_m);

}  // namespace rowsim::field
