#pragma once
// Where the laser's rays can go: what scenery must be in the world for the
// scanner's casts to answer as they would with the whole field there.

#include <Eigen/Geometry>
#include <array>

#include "sim/sensor/laser_scanner.hpp"

namespace rowsim::sensor {

// The fan of rays the scanner can cast, in the sensor frame: the rays start
// at a mirror face (within the inradius plus the circumradius of the sensor
// origin, on the incident beam's line) and run castReach_m in the mirror's
// plane, within half_angle_rad of straight down. Held as that fan's
// hexagonal hull.
class LaserFan {
 public:
  explicit LaserFan(const LaserParams& params);

  // A box holding every point of every ray the scanner can cast from the
  // sensor pose X_WS [m, world], cut off below z_floor_m [m, world z]: rays
  // end at their first hit, so with no surface below z_floor_m nothing
  // lower can answer. Empty when the whole fan lies below z_floor_m.
  Eigen::AlignedBox3d reach_W(const Eigen::Isometry3d& X_WS, double z_floor_m) const;

  // The hull's farthest point from the sensor origin [m]: a pose change
  // that moves no point at this distance by more than d moves the reach
  // box's faces by at most d.
  double radius_m() const { return radius_m_; }

 private:
  std::array<Eigen::Vector3d, 6> hull_S_;  // around the edge [m, sensor frame]
  double radius_m_ = 0;                    // the farthest vertex's distance [m]
};

}  // namespace rowsim::sensor
