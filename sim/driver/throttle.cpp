#include "sim/driver/throttle.hpp"

#include <algorithm>

namespace rowsim::driver {
namespace {

// Gains per kilogram of machine, so the loop behaves alike whatever the
// tractor and implement weigh: m dv/dt = m (kP e + kI integral of e) has the
// characteristic s^2 + kP s + kI, here (s + 1)^2: critically damped, no
// overshoot past the set speed, settling with a 1 s time constant.
constexpr double kProportional_per_s = 2.0;  // force per kg per m/s of speed error [1/s]
constexpr double kIntegral_per_s2 = 1.0;     // integral growth per kg per m/s of error [1/s^2]

}  // namespace

double stepThrottle(const ThrottleParams& params, ThrottleState& state, double t_s, double dt_s,
                    double forward_speed_m_s, double mass_kg) {
  const double wanted_m_s = std::min(params.set_speed_m_s, params.acceleration_m_s2 * t_s);
  const double error_m_s = wanted_m_s - forward_speed_m_s;
  state.integral_n += mass_kg * kIntegral_per_s2 * error_m_s * dt_s;
  return mass_kg * kProportional_per_s * error_m_s + state.integral_n;
}

}  // namespace rowsim::driver
