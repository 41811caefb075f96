#pragma once
// Unit conversions from the scenario's engineering units (mm, deg, rpm,
// L/min, MPa) to the SI units the simulation computes in. Each helper keeps
// the very arithmetic the code used before it existed (x * 1e-3 and
// x / 1000.0 differ in the last bit), so results stay byte for byte.

namespace rowsim {

constexpr double kPi = 3.14159265358979323846;
// Radians in one degree, for code that scales by a factor [rad/deg]; the
// product x * kRadPerDeg can differ in the last bit from degToRad(x).
constexpr double kRadPerDeg = kPi / 180.0;
// pi for single-precision (OpenGL) code: the float nearest to pi.
constexpr float kPiF = static_cast<float>(kPi);

// Millimetres to metres [mm -> m].
constexpr double mmToM(double mm) { return mm * 1e-3; }
// Metres to millimetres, for reports in mm [m -> mm].
constexpr double mToMm(double m) { return m * 1e3; }
// Degrees to radians [deg -> rad].
constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
// Radians to degrees, for reports in degrees [rad -> deg].
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }
// Revolutions per minute to angular speed [rpm -> rad/s].
constexpr double rpmToRadPerS(double rpm) { return rpm * 2.0 * kPi / 60.0; }
// Litres per minute to volume flow [L/min -> m^3/s].
constexpr double litrePerMinToM3PerS(double l_min) { return l_min * 1e-3 / 60.0; }
// Megapascals to pascals [MPa -> Pa].
constexpr double mpaToPa(double mpa) { return mpa * 1e6; }

}  // namespace rowsim
