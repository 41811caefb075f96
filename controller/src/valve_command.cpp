#include "valve_command.h"

#include <algorithm>
#include <cmath>

namespace rowguide {

double valve_voltage_v(double error_m, const Config& config) {
  constexpr double kMmPerMetre = 1e3;
  const double error_mm = error_m * kMmPerMetre;
  if (std::abs(error_mm) <= config.deadband_mm) return 0.0;
  const double magnitude_v =
      std::clamp(config.gain_v_per_mm * std::abs(error_mm), config.v_min_v, config.v_max_v);
  return std::copysign(magnitude_v, error_mm);
}

}  // namespace rowguide
