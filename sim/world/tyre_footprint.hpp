#pragma once
// A tyre's contact patch and the ground plane that supports it. A tyre does
// not stand on a point: a 12.4-24 rear tyre presses about 0.3 m of soil
// along its heading and its whole width across, and soil clods much smaller
// than that are averaged by the rubber and by the soil under it. The patch's
// plane (the least-squares plane through the ground heights sampled over
// it) is what the tyre rolls on.

#include <Eigen/Core>

#include "sim/world/ground_surface.hpp"

namespace rowsim::world {

struct TyreFootprint {
  double length_m = 0;  // along the wheel's heading [m]
  double width_m = 0;   // along its axle [m]
};

// The patch of a tyre of radius radius_m and width width_m pressed
// deflection_m into flat ground: the chord 2 sqrt(2 R d - d^2) long and the
// tyre's width wide [m].
TyreFootprint footprintOf(double radius_m, double width_m, double deflection_m);

// Ground samples over a patch, in each direction: 5 x 5 points, 0.3 m / 4 =
// 75 mm apart on a rear tyre, about the soil's 60 mm roughness correlation,
// so the samples are nearly independent and their plane averages the
// roughness about as the whole patch would (RMS / 5), for 25 height lookups.
inline constexpr int kFootprintSamples = 5;

struct SupportPlane {
  Eigen::Vector3d point_W;   // the plane's point above the patch centre [m, world]
  Eigen::Vector3d normal_W;  // unit normal, upwards [-, world]
};

// The least-squares plane through the ground heights at kFootprintSamples^2
// points of the patch centred at centre_W (x, y) [m, world], its length
// along axle_W's perpendicular in the x-y plane and its width along axle_W
// (any non-vertical vector; its z is ignored) [-, world].
SupportPlane supportPlane(const GroundSurface& ground, const TyreFootprint& patch,
                          const Eigen::Vector2d& centre_W, const Eigen::Vector3d& axle_W);

}  // namespace rowsim::world
