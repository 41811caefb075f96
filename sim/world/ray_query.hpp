#pragma once
// One laser ray as it is asked of the world.

#include <Eigen/Core>

namespace rowsim::world {

struct RayQuery {
  Eigen::Vector3d origin_W;     // [m, world]
  Eigen::Vector3d direction_W;  // unit, world frame
  double max_m;                 // how far it is cast [m]
  int mask;                     // the collision groups it sees (collision_groups.hpp)
};

}  // namespace rowsim::world
