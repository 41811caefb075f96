// Tests of sim/sensor/laser_reach: the box holds every point of every ray
// the scanner casts, in any attitude, down to the floor; and it is tight
// enough to leave the neighbouring rows out.

#include "sim/sensor/laser_reach.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/run/part_params.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/sensor/polygon_mirror.hpp"

namespace rowsim::sensor {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Points and box corners from a handful of double operations on values of
// order 1 m: rounding only [m].
constexpr double kRounding_m = 1e-12;

Eigen::Isometry3d pose(double roll_rad, double pitch_rad, double yaw_rad, double z_m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(3.0, 0.3, z_m);
  return X;
}

bool holds(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p) {
  return (p.array() >= box.min().array() - kRounding_m).all() &&
         (p.array() <= box.max().array() + kRounding_m).all();
}

TEST(LaserReach, HoldsEveryRayPointAboveTheFloorInAnyAttitude) {
  const LaserParams laser = run::laserParams(scenario::Scenario{}.sensor);
  const double face_s = faceDuration_s(laser.mirror);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> tilt(-0.3, 0.3);
  std::uniform_real_distribution<double> floor(-0.2, 0.3);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Isometry3d X_WS = pose(tilt(rng), tilt(rng), 3.0 * tilt(rng), 0.4);
    const double z_floor_m = floor(rng);
    const Eigen::AlignedBox3d box = LaserFan(laser).reach_W(X_WS, z_floor_m);
    for (int i = 0; i <= 400; ++i) {
      const Beam beam = beamAt(laser.mirror, face_s * i / 400.0);
      if (std::abs(beam.alpha_rad) > laser.half_angle_rad) continue;
      for (int k = 0; k <= 50; ++k) {
        const Eigen::Vector3d p_W =
            X_WS * (beam.origin_S + castReach_m(laser) * k / 50.0 * beam.direction_S);
        if (p_W.z() < z_floor_m) continue;
        ASSERT_TRUE(holds(box, p_W)) << "trial " << trial << " beam " << i << " point " << k;
      }
    }
  }
}

TEST(LaserReach, ALevelSensorReachesNoFartherAcrossThanItsFanAboveTheSoil) {
  const LaserParams laser = run::laserParams(scenario::Scenario{}.sensor);
  const double height_m = 0.4;  // the default mount height over soil at z = 0
  const Eigen::AlignedBox3d box = LaserFan(laser).reach_W(pose(0, 0, 0, height_m), 0.0);
  // The fan's edge at the soil, plus the reflection point's offset on the
  // mirror (under two inradii): 0.21 m + 0.05 m. A neighbouring row's
  // canopy, 0.6 m off less its half-width, stays out.
  const double across_m = height_m * std::tan(laser.half_angle_rad) + 2.0 * laser.mirror.inradius_m;
  EXPECT_LE(box.max().y() - 0.3, across_m + 0.01);
  EXPECT_GE(0.3 - box.min().y(), 0.0);
  EXPECT_LE(0.3 - box.min().y(), across_m + 0.01);
  EXPECT_NEAR(box.min().z(), 0.0, kRounding_m);
}

TEST(LaserReach, EveryRayPointLiesWithinTheFansRadius) {
  const LaserParams laser = run::laserParams(scenario::Scenario{}.sensor);
  const LaserFan fan(laser);
  const double face_s = faceDuration_s(laser.mirror);
  for (int i = 0; i <= 400; ++i) {
    const Beam beam = beamAt(laser.mirror, face_s * i / 400.0);
    if (std::abs(beam.alpha_rad) > laser.half_angle_rad) continue;
    const Eigen::Vector3d end_S = beam.origin_S + castReach_m(laser) * beam.direction_S;
    EXPECT_LE(beam.origin_S.norm(), fan.radius_m());
    EXPECT_LE(end_S.norm(), fan.radius_m() + kRounding_m) << "beam " << i;
  }
}

TEST(LaserReach, NothingWhenTheFloorIsAboveTheFan) {
  const LaserParams laser = run::laserParams(scenario::Scenario{}.sensor);
  EXPECT_TRUE(LaserFan(laser).reach_W(pose(0, 0, 0, 0.4), 0.5).isEmpty());
}

}  // namespace
}  // namespace rowsim::sensor
