#pragma once
// The indoor rig's props as triangle meshes (top surfaces only: the laser
// looks down on them): the cardboard V-model board and the sliding plate
// with its two windows. Mesh frame M: x along travel, y left, z up, the
// board's top surface at z = 0.

#include <vector>

#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::world {

struct Rect {
  double x_min_m, x_max_m, y_min_m, y_max_m;  // in the mesh frame [m]
};

// A flat board with V-grooves along x at the given lateral centres [m],
// each v_width_m wide at the top and v_depth_m deep.
geometry::TriangleMesh vModelBoard(const std::vector<double>& v_centres_y_m, double v_width_m,
                                   double v_depth_m, const Rect& outline);

// A flat plate at height z_m covering `outline` except for the windows.
geometry::TriangleMesh plateWithWindows(const Rect& outline, const std::vector<Rect>& windows,
                                        double z_m);

}  // namespace rowsim::world
