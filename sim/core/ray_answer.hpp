#pragma once
// What a ray query answers: shared by sim/world, which casts the rays, and
// sim/sensor, which asks for them through a callback, so that neither room
// includes the other.

namespace rowsim {

// The first hit along a ray, or nothing within the ray's reach.
struct RayAnswer {
  bool hit = false;
  double distance_m = 0;  // from the ray's origin along its direction [m]; 0 when no hit
};

}  // namespace rowsim
