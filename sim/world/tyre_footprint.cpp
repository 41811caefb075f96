#include "sim/world/tyre_footprint.hpp"

#include <algorithm>
#include <cmath>

namespace rowsim::world {

TyreFootprint footprintOf(double radius_m, double width_m, double deflection_m) {
  const double half_chord_sq_m2 = 2.0 * radius_m * deflection_m - deflection_m * deflection_m;
  return {2.0 * std::sqrt(std::max(half_chord_sq_m2, 0.0)), width_m};
}

SupportPlane supportPlane(const GroundSurface& ground, const TyreFootprint& patch,
                          const Eigen::Vector2d& centre_W, const Eigen::Vector3d& axle_W) {
  Eigen::Vector2d across = axle_W.head<2>();
  const double norm = across.norm();
  across = norm > 0.0 ? Eigen::Vector2d(across / norm) : Eigen::Vector2d(0.0, 1.0);
  const Eigen::Vector2d along(across.y(), -across.x());
  // On a symmetric grid of offsets (u along, v across) the least-squares
  // plane z = h + a u + b v has h = mean z, a = sum(u z) / sum(u^2), b likewise.
  double sum_z = 0, sum_uz = 0, sum_vz = 0, sum_uu = 0, sum_vv = 0;
  constexpr int n = kFootprintSamples;
  for (int i = 0; i < n; ++i) {
    const double u = patch.length_m * (static_cast<double>(i) / (n - 1) - 0.5);
    for (int j = 0; j < n; ++j) {
      const double v = patch.width_m * (static_cast<double>(j) / (n - 1) - 0.5);
      const Eigen::Vector2d p = centre_W + u * along + v * across;
      const double z = ground.height_m(p.x(), p.y());
      sum_z += z;
      sum_uz += u * z;
      sum_vz += v * z;
      sum_uu += u * u;
      sum_vv += v * v;
    }
  }
  const double slope_along = sum_uu > 0.0 ? sum_uz / sum_uu : 0.0;
  const double slope_across = sum_vv > 0.0 ? sum_vz / sum_vv : 0.0;
  const Eigen::Vector2d gradient = slope_along * along + slope_across * across;
  SupportPlane plane;
  plane.point_W = Eigen::Vector3d(centre_W.x(), centre_W.y(), sum_z / (n * n));
  plane.normal_W = Eigen::Vector3d(-gradient.x(), -gradient.y(), 1.0).normalized();
  return plane;
}

}  // namespace rowsim::world
