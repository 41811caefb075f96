#include "sim/sensor/laser_reach.hpp"

#include <algorithm>
#include <cmath>

namespace rowsim::sensor {

LaserFan::LaserFan(const LaserParams& params) {
  const double pi = std::acos(-1.0);
  const double inradius_m = params.mirror.inradius_m;
  const double origin_m = inradius_m + inradius_m / std::cos(pi / params.mirror.faces);
  const double reach_m = castReach_m(params);
  const double side_m = origin_m + reach_m * std::sin(params.half_angle_rad);
  const double slant_z_m = -reach_m * std::cos(params.half_angle_rad);
  hull_S_ = {Eigen::Vector3d(0, origin_m, 0),        Eigen::Vector3d(0, side_m, slant_z_m),
             Eigen::Vector3d(0, side_m, -reach_m),   Eigen::Vector3d(0, -side_m, -reach_m),
             Eigen::Vector3d(0, -side_m, slant_z_m), Eigen::Vector3d(0, -origin_m, 0)};
  for (const Eigen::Vector3d& p_S : hull_S_) radius_m_ = std::max(radius_m_, p_S.norm());
}

Eigen::AlignedBox3d LaserFan::reach_W(const Eigen::Isometry3d& X_WS, double z_floor_m) const {
  std::array<Eigen::Vector3d, 6> hull_W;
  for (std::size_t i = 0; i < hull_S_.size(); ++i) hull_W[i] = X_WS * hull_S_[i];
  // Clipped to z >= z_floor_m (Sutherland-Hodgman against one plane).
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i < hull_W.size(); ++i) {
    const Eigen::Vector3d& a = hull_W[i];
    const Eigen::Vector3d& b = hull_W[(i + 1) % hull_W.size()];
    const bool a_in = a.z() >= z_floor_m;
    const bool b_in = b.z() >= z_floor_m;
    if (a_in) box.extend(a);
    if (a_in != b_in) box.extend(a + (b - a) * ((z_floor_m - a.z()) / (b.z() - a.z())));
  }
  return box;
}

}  // namespace rowsim::sensor
