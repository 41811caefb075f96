#pragma once
// ISO 8608's classes of a surface's unevenness, as a scenario names them
// (field.unevenness); the surface itself: unevenness.hpp.

#include <string>
#include <vector>

namespace rowsim::field {

// ISO 8608's classes of a surface's displacement PSD, A the smoothest; none:
// a field flat at metre wavelengths (the soil's roughness only).
enum class UnevennessClass { kNone, kA, kB, kC, kD, kE };
// The names a scenario writes, indexed by the enum's value.
inline const std::vector<std::string> kUnevennessClassNames{"none", "A", "B", "C", "D", "E"};

}  // namespace rowsim::field
