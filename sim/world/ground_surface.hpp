#pragma once
// The ground the tractor's tyres stand on, as a height over the world's x-y
// plane. The field stage gives its terrain tiles through it; the tyres
// sample it over their contact patches (sim/world/tyre_footprint).

namespace rowsim::world {

class GroundSurface {
 public:
  virtual ~GroundSurface() = default;
  // Height of the ground at (x_m, y_m) [m, world z; x, y world].
  virtual double height_m(double x_m, double y_m) const = 0;
};

}  // namespace rowsim::world
