#pragma once
// What a renderer needs to draw a run's scenery, as the stage built it.

#include <Eigen/Geometry>
#include <vector>

#include "sim/field/plant_field.hpp"
#include "sim/field/target_line.hpp"
#include "sim/field/terrain.hpp"
#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::run {

struct FieldScene {
  field::TargetLine line;            // the target line
  field::HeightGrid terrain;         // soil heights [m, world]
  std::vector<field::Plant> plants;  // soybean plants and weeds [world]
};

struct RigScene {
  struct Prop {
    geometry::TriangleMesh mesh_M;  // in the prop's frame M [m]
    Eigen::Isometry3d X_WM;         // the prop's pose in the world, as the stage last set it [m]
    bool plate = false;             // the sliding plate (drawn lighter)
  };
  std::vector<Prop> props;
};

}  // namespace rowsim::run
