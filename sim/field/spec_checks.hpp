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

// The size limit of a terrain grid generated at once (a tile, or a whole
// field): 2^28 float samples are 1 GiB; anything larger is a unit mistake.
inline constexpr double kMaxTerrainSamples = 268435456.0;

// Samples needed from `min_m` to reach `max_m`; the tolerance keeps an exact
// multiple of the spacing (26 m / 5 mm) from gaining a sample to rounding.
inline double samplesToCover(double min_m, double max_m, double spacing_m) {
  return std::ceil((max_m - min_m) / spacing_m - 1e-9) + 1.0;
}

}  // namespace rowsim::field
