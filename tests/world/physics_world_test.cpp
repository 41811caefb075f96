// Tests of sim/world/physics_world: rays cast into a Bullet heightfield built
// from rowsim::field::generateTerrain (and into a kinematic mesh), against
// the line-marker groove's depth worked out by hand.

#include "sim/world/physics_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/field/terrain.hpp"
#include "sim/world/collision_groups.hpp"
#include "sim/world/rig_models.hpp"

namespace rowsim::world {
namespace {

constexpr int kSolverIterations = 10;  // sim.solver_iterations's scenario default [-]

// Bullet is built in single precision (btScalar = float) and the grid's
// heights are floats: a hit 0.5 m down a 1 m ray carries about 1e-7 of the
// ray's length and of the grid's coordinates, a few 1e-7 m; 10 um allows a
// couple of dozen such roundings and is still 500 times finer than the
// 5 mm grid.
constexpr double kSinglePrecision_m = 1e-5;
constexpr double kRayHeight_m = 0.5;  // rays start this high and point straight down
constexpr double kRayLength_m = 1.0;

constexpr double kGrooveWidth_m = 0.060;  // line-marker groove (thesis): 60 mm wide ...
constexpr double kGrooveDepth_m = 0.070;  // ... and 70 mm deep
constexpr double kSpacing_m = 0.005;      // terrain grid

// Depth of the V below the soil at lateral distance d from its centre,
// by hand: 70 mm at the centre, rising linearly to 0 at +-30 mm.
double vSurface_m(double d_m) {
  return -kGrooveDepth_m * std::max(0.0, 1.0 - std::abs(d_m) / (0.5 * kGrooveWidth_m));
}

// A small smooth field: 2 m x 1 m, deliberately not centred on the origin
// (x 3..5 m, y -0.3..0.7 m) so that the heightfield's placement matters.
field::HeightGrid grooveField(double line_y_m) {
  field::TerrainSpec spec;
  spec.x_min_m = 3.0;
  spec.x_max_m = 5.0;
  spec.y_min_m = -0.3;
  spec.y_max_m = 0.7;
  spec.spacing_m = kSpacing_m;
  spec.roughness_rms_m = 0.0;
  spec.groove = true;
  spec.groove_width_m = kGrooveWidth_m;
  spec.groove_depth_m = kGrooveDepth_m;
  spec.line.offset_y_m = line_y_m;
  spec.line.meander_amplitude_m = 0.0;
  return field::generateTerrain(spec, 1);
}

RayAnswer down(PhysicsWorld& world, double x_m, double y_m, int mask = kLaserSees) {
  return world.castRay(Eigen::Vector3d(x_m, y_m, kRayHeight_m), Eigen::Vector3d(0, 0, -1),
                       kRayLength_m, mask);
}

TEST(PhysicsWorld, VerticalRaysFindTheGroovesDepth) {
  // The V's three kinks (y = -30, 0, +30 mm) lie on grid samples, so the
  // grid's piecewise-linear surface is the V itself and only single
  // precision separates the hit from the hand calculation, between the
  // samples as well as on them.
  const field::HeightGrid grid = grooveField(0.0);
  PhysicsWorld world(kSolverIterations);
  world.addTerrain(grid);
  for (const double x_m : {3.1, 4.0, 4.0025, 4.9}) {
    for (const double y_m :
         {0.0, 0.005, -0.005, 0.0125, -0.02, 0.0275, 0.03, -0.03, 0.05, 0.4, -0.25}) {
      const RayAnswer hit = down(world, x_m, y_m);
      ASSERT_TRUE(hit.hit) << "x " << x_m << " y " << y_m;
      EXPECT_NEAR(hit.distance_m, kRayHeight_m - vSurface_m(y_m), kSinglePrecision_m)
          << "x " << x_m << " y " << y_m;
    }
  }
}

TEST(PhysicsWorld, GrooveBetweenGridSamplesIsResolvedToTheGrid) {
  // Moved by half a sample (2.5 mm), the V's bottom falls between two
  // samples and the grid cuts it off. Linear interpolation of a function
  // of slope s misses it by at most s h / 2: (70 / 30) * 5 mm / 2 = 5.8 mm,
  // the grid's resolution of this groove.
  const double slope = kGrooveDepth_m / (0.5 * kGrooveWidth_m);
  const double kGridResolution_m = slope * kSpacing_m / 2.0;
  const double line_y_m = 0.5 * kSpacing_m;
  const field::HeightGrid grid = grooveField(line_y_m);
  PhysicsWorld world(kSolverIterations);
  world.addTerrain(grid);
  double worst_m = 0;
  for (double y_m = -0.05; y_m <= 0.05; y_m += 0.0005) {
    const RayAnswer hit = down(world, 4.0, y_m);
    ASSERT_TRUE(hit.hit) << "y " << y_m;
    const double error_m = std::abs(hit.distance_m - (kRayHeight_m - vSurface_m(y_m - line_y_m)));
    EXPECT_LE(error_m, kGridResolution_m + kSinglePrecision_m) << "y " << y_m;
    worst_m = std::max(worst_m, error_m);
  }
  // The bound is reached at the cut-off bottom: the grid's deepest point is
  // the samples' 2.5 mm from the centre, 5.8 mm above the true bottom.
  // The hand bound and Bullet's answer, each in single precision.
  constexpr double kTwoRoundings_m = 2 * kSinglePrecision_m;
  EXPECT_NEAR(worst_m, kGridResolution_m, kTwoRoundings_m);
}

TEST(PhysicsWorld, RaysThatMissTheTerrainReportNoHit) {
  const field::HeightGrid grid = grooveField(0.0);
  PhysicsWorld world(kSolverIterations);
  world.addTerrain(grid);
  EXPECT_FALSE(down(world, 5.5, 0.0).hit);  // beyond the field's end
  EXPECT_FALSE(down(world, 2.5, 0.0).hit);  // before its start
  EXPECT_FALSE(down(world, 4.0, 0.9).hit);  // beside it
  EXPECT_FALSE(down(world, 4.0, -0.5).hit);
  // Pointing up, or too short to reach the soil 0.5 m below.
  EXPECT_FALSE(world
                   .castRay(Eigen::Vector3d(4.0, 0.1, kRayHeight_m), Eigen::Vector3d(0, 0, 1), 1.0,
                            kLaserSees)
                   .hit);
  EXPECT_FALSE(world
                   .castRay(Eigen::Vector3d(4.0, 0.1, kRayHeight_m), Eigen::Vector3d(0, 0, -1),
                            0.45, kLaserSees)
                   .hit);
  // Inside the field it is hit, just inside its edges too.
  EXPECT_TRUE(down(world, 3.01, 0.69).hit);
  EXPECT_TRUE(down(world, 4.99, -0.29).hit);
}

TEST(PhysicsWorld, SlantedRayHitsTheFlatSoilAtTheRightDistance) {
  // 20 deg from vertical over flat soil 0.5 m below: 0.5 / cos(20 deg).
  const field::HeightGrid grid = grooveField(0.0);
  PhysicsWorld world(kSolverIterations);
  world.addTerrain(grid);
  const double a = 20.0 * 3.14159265358979323846 / 180.0;
  const RayAnswer hit =
      world.castRay(Eigen::Vector3d(4.0, 0.2, kRayHeight_m),
                    Eigen::Vector3d(0, std::sin(a), -std::cos(a)), 1.0, kLaserSees);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.distance_m, kRayHeight_m / std::cos(a), kSinglePrecision_m);
}

TEST(PhysicsWorld, KinematicBoardIsHitWhereItWasMoved) {
  // The rig's crank moves the board sideways: a ray sees the V where the
  // board now is, once the world has stepped (Bullet refreshes its bounding
  // boxes in the step, as the simulation steps before it casts).
  PhysicsWorld world(kSolverIterations);
  const Rect outline{-0.2, 0.2, -0.4, 0.4};
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  btRigidBody* board = world.addKinematicMesh(
      vModelBoard({0.0}, kGrooveWidth_m, kGrooveDepth_m, outline), kRigTargetGroup, X_WM);
  world.step(0.001);
  EXPECT_NEAR(down(world, 0.0, 0.0).distance_m, kRayHeight_m + kGrooveDepth_m, kSinglePrecision_m);
  X_WM.translation() = Eigen::Vector3d(0.0, 0.075, 0.0);
  world.setKinematicPose(board, X_WM);
  world.step(0.001);
  EXPECT_NEAR(down(world, 0.0, 0.075).distance_m, kRayHeight_m + kGrooveDepth_m,
              kSinglePrecision_m);
  EXPECT_NEAR(down(world, 0.0, 0.0).distance_m, kRayHeight_m, kSinglePrecision_m);
}

}  // namespace
}  // namespace rowsim::world
