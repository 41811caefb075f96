#pragma once
// The driver's foot on the throttle: pulls away gently up to the set speed
// and holds it, a PI loop on forward speed standing in for the engine
// governor. The force it asks for goes to the tractor's drive.

namespace rowsim::driver {

struct ThrottleParams {
  double set_speed_m_s;      // speed the driver holds once pulled away [m/s]
  double acceleration_m_s2;  // how fast the wanted speed rises from rest [m/s^2]
};

struct ThrottleState {
  double integral_n = 0.0;  // the loop's integral term [N]
};

// Drive force for the step (t_s, t_s + dt_s] [N, +forward]: the machine of
// mass_kg moving at forward_speed_m_s.
double stepThrottle(const ThrottleParams& params, ThrottleState& state, double t_s, double dt_s,
                    double forward_speed_m_s, double mass_kg);

}  // namespace rowsim::driver
