#include "sim/field/target_line.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/core/units.hpp"
#include "sim/field/spec_checks.hpp"

namespace rowsim::field {

double TargetLine::y_m(double x_m) const {
  if (surveyed) return surveyed->valueAt(x_m);
  return offset_y_m +
         meander_amplitude_m * std::sin(2.0 * kPi * x_m / meander_wavelength_m + meander_phase_rad);
}

double TargetLine::heading_rad(double x_m) const {
  if (surveyed) return std::atan(surveyed->slopeAt(x_m));
  const double wavenumber_per_m = 2.0 * kPi / meander_wavelength_m;
  const double slope =
      meander_amplitude_m * wavenumber_per_m * std::cos(wavenumber_per_m * x_m + meander_phase_rad);
  return std::atan(slope);
}

Eigen::Vector2d pointBesideLine(const TargetLine& line, double x_m, double offset_m) {
  const double heading_rad = line.heading_rad(x_m);
  // The left normal of a line heading psi is (-sin psi, cos psi).
  return {x_m - offset_m * std::sin(heading_rad), line.y_m(x_m) + offset_m * std::cos(heading_rad)};
}

void checkTargetLine(const TargetLine& line, const std::string& owner) {
  const std::string prefix = owner + ".line.";
  requireFinite(prefix + "offset_y_m", line.offset_y_m);
  requireNonNegative(prefix + "meander_amplitude_m", line.meander_amplitude_m);
  requirePositive(prefix + "meander_wavelength_m", line.meander_wavelength_m);
  requireFinite(prefix + "meander_phase_rad", line.meander_phase_rad);
  if (line.surveyed && line.meander_amplitude_m != 0.0) {
    throw std::invalid_argument(prefix + "meander_amplitude_m must be 0 on a surveyed line");
  }
}

}  // namespace rowsim::field
