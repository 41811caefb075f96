#pragma once
// Checks of generator parameters (TerrainSpec, PlantFieldSpec, TargetLine).
// A failed check throws std::invalid_argument whose message names the field
// ("TerrainSpec.spacing_m"), says what it must be and shows the value given.

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rowsim::field {

inline void requireThat(bool ok, const std::string& field, const char* must_be, double value) {
  if (ok) return;
  std::ostringstream message;
  message << field << " must be " << must_be << " (got " << value << ")";
  throw std::invalid_argument(message.str());
}

inline void requireFinite(const std::string& field, double value) {
  requireThat(std::isfinite(value), field, "finite", value);
}
inline void requirePositive(const std::string& field, double value) {
  requireThat(std::isfinite(value) && value > 0.0, field, "> 0", value);
}
inline void requireNonNegative(const std::string& field, double value) {
  requireThat(std::isfinite(value) && value >= 0.0, field, ">= 0", value);
}
inline void requireFraction(const std::string& field, double value) {
  requireThat(value >= 0.0 && value <= 1.0, field, "within [0, 1]", value);
}

}  // namespace rowsim::field
