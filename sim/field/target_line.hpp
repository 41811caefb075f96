#pragma once
// The target line: the line the implement must follow (the line-marker
// groove, or the crop row the seeder left). A seeder never drives perfectly
// straight, so the line may meander sinusoidally about a constant offset, or
// follow points surveyed in a real field (field.line_csv).

#include <Eigen/Core>
#include <memory>
#include <string>

#include "sim/field/cubic_spline.hpp"

namespace rowsim::field {

struct TargetLine {
  double offset_y_m = 0.0;             // mean lateral position of the line [m, world y, +left]
  double meander_amplitude_m = 0.0;    // amplitude of the sinusoidal meander [m, >= 0]
  double meander_wavelength_m = 10.0;  // meander wavelength along the field [m, world x, > 0]
  double meander_phase_rad = 0.0;      // meander phase at x = 0 [rad]
  // Surveyed points (x_m, y_m) [m, world] and the spline through them;
  // when set, the line is this curve and the offset and meander are unused.
  std::shared_ptr<const CubicSpline> surveyed;

  // Lateral position of the line at x [m, world]: the surveyed spline, or
  // offset + amplitude * sin(2 pi x / wavelength + phase).
  double y_m(double x_m) const;
  // Direction of the line at x, measured from world +x towards +y [rad].
  double heading_rad(double x_m) const;
};

// The point offset_m to the left of the line, measured perpendicular to it at
// the line's point of abscissa x_m: how a seeder's parallel rows, or a point
// scattered across a row, lie beside a meandering line [m, world x-y].
Eigen::Vector2d pointBesideLine(const TargetLine& line, double x_m, double offset_m);

// Throws std::invalid_argument naming `owner` + ".line.<field>" if a field is
// out of range.
void checkTargetLine(const TargetLine& line, const std::string& owner);

}  // namespace rowsim::field
