// Tests of sim/world/rig_models: the indoor rig's V-model board and sliding
// plate as triangle meshes, seen through rays cast into a PhysicsWorld and
// compared with the V's depth worked out by hand.

#include "sim/world/rig_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/world/collision_groups.hpp"
#include "sim/world/physics_world.hpp"

namespace rowsim::world {
namespace {

constexpr int kSolverIterations = 10;  // sim.solver_iterations's scenario default [-]

// Bullet is built in single precision (btScalar = float): a hit 0.5 m down a
// 1 m ray carries a few 1e-7 m; 10 um allows a couple of dozen such
// roundings.
constexpr double kSinglePrecision_m = 1e-5;
constexpr double kRayHeight_m = 0.5;  // rays start this high and point straight down
constexpr double kRayLength_m = 1.0;
constexpr double kVWidth_m = 0.060;  // the thesis's cardboard V-model: 60 mm wide ...
constexpr double kVDepth_m = 0.070;  // ... and 70 mm deep

// Depth of the V below the board at lateral distance d from its centre,
// by hand: 70 mm at the centre, rising linearly to 0 at +-30 mm.
double vSurface_m(double d_m) {
  return -kVDepth_m * std::max(0.0, 1.0 - std::abs(d_m) / (0.5 * kVWidth_m));
}

RayAnswer down(PhysicsWorld& world, double x_m, double y_m) {
  return world.castRay(Eigen::Vector3d(x_m, y_m, kRayHeight_m), Eigen::Vector3d(0, 0, -1),
                       kRayLength_m, kLaserSees);
}

TEST(RigModels, VModelBoardIsHitAtTheVsDepth) {
  // The rig's cardboard board, V-models at y = 0 and 0.1 m, 60 x 70 mm.
  PhysicsWorld world(kSolverIterations);
  const Rect outline{-0.2, 0.2, -0.4, 0.4};
  world.addStaticMesh(vModelBoard({0.0, 0.1}, kVWidth_m, kVDepth_m, outline), kRigTargetGroup);
  for (const double centre_m : {0.0, 0.1}) {
    for (const double d_m : {0.0, 0.01, -0.015, 0.029, 0.03, 0.045}) {
      const RayAnswer hit = down(world, 0.05, centre_m + d_m);
      ASSERT_TRUE(hit.hit) << "y " << centre_m + d_m;
      // The two Vs are 100 mm apart, more than a width: no overlap.
      EXPECT_NEAR(hit.distance_m, kRayHeight_m - vSurface_m(d_m), kSinglePrecision_m)
          << "y " << centre_m + d_m;
    }
  }
  EXPECT_NEAR(down(world, 0.0, 0.3).distance_m, kRayHeight_m, kSinglePrecision_m);  // flat board
  EXPECT_NEAR(down(world, 0.0, -0.3).distance_m, kRayHeight_m, kSinglePrecision_m);
  EXPECT_FALSE(down(world, 0.0, 0.5).hit);  // beside the board
  EXPECT_FALSE(down(world, 0.3, 0.0).hit);  // beyond its end
}

TEST(RigModels, PlateWindowsLetRaysThroughToTheBoard) {
  // A plate 3 mm above the board with one window over the V at y = 0.
  PhysicsWorld world(kSolverIterations);
  const Rect outline{-0.2, 0.2, -0.4, 0.4};
  world.addStaticMesh(vModelBoard({0.0}, kVWidth_m, kVDepth_m, outline), kRigTargetGroup);
  const Rect window{-0.02, 0.02, -0.04, 0.04};
  world.addStaticMesh(plateWithWindows(outline, {window}, 0.003), kRigTargetGroup);
  EXPECT_NEAR(down(world, 0.0, 0.0).distance_m, kRayHeight_m + kVDepth_m, kSinglePrecision_m);
  EXPECT_NEAR(down(world, 0.0, 0.035).distance_m, kRayHeight_m,
              kSinglePrecision_m);  // board, in the window
  EXPECT_NEAR(down(world, 0.03, 0.0).distance_m, kRayHeight_m - 0.003,
              kSinglePrecision_m);  // plate
  EXPECT_NEAR(down(world, 0.0, 0.05).distance_m, kRayHeight_m - 0.003, kSinglePrecision_m);
}

TEST(RigModels, OverlappingVModelsAreRejected) {
  const Rect outline{-0.2, 0.2, -0.4, 0.4};
  EXPECT_THROW(vModelBoard({0.0, 0.05}, kVWidth_m, kVDepth_m, outline), std::invalid_argument);
  EXPECT_THROW(vModelBoard({0.39}, kVWidth_m, kVDepth_m, outline), std::invalid_argument);
  EXPECT_NO_THROW(vModelBoard({0.0, 0.06}, kVWidth_m, kVDepth_m, outline));  // touching
}

}  // namespace
}  // namespace rowsim::world
