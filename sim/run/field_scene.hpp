#pragma once
// What a renderer needs to draw a run's scenery, as the stage built it.

#include <vector>

#include <btBulletDynamicsCommon.h>

#include "sim/field/plant_field.hpp"
#include "sim/field/terrain.hpp"
#include "sim/field/target_line.hpp"
#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::run {

struct FieldScene {
  field::TargetLine line;            // the target line
  field::HeightGrid terrain;         // soil heights [m, world]
  std::vector<field::Plant> plants;  // soybean plants and weeds [world]
};

struct RigScene {
  struct Prop {
    geometry::TriangleMesh mesh_M;         // in the prop's frame [m]
    const btRigidBody* body = nullptr;     // its pose in the world (kinematic or static)
    bool plate = false;                    // the sliding plate (drawn lighter)
  };
  std::vector<Prop> props;
};

}  // namespace rowsim::run
