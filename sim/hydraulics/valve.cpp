#include "sim/hydraulics/valve.hpp"

#include <algorithm>
#include <cmath>

namespace rowsim::hydraulics {

void commandVoltage(ValveState& state, double t_s, double voltage_v) {
  state.pending.push_back({t_s, voltage_v});
}

double cylinderSpeed(const ValveParams& params, double spool_v) {
  const double magnitude_v = std::abs(spool_v);
  if (magnitude_v < params.v_min_v) return 0.0;
  const double speed = params.speed_per_volt_m_s * std::min(magnitude_v, params.v_max_v);
  return std::copysign(std::min(speed, params.max_speed_m_s), spool_v);
}

double stepValve(const ValveParams& params, ValveState& state, double t_s, double dt_s) {
  const double t_end_s = t_s + dt_s;
  // A command reaches the spool once the dead time has passed. The step's
  // end decides, so a command whose delay ends inside the step acts on it.
  while (!state.pending.empty() && state.pending.front().t_s + params.dead_time_s <= t_end_s) {
    state.delayed_v = state.pending.front().voltage_v;
    state.pending.pop_front();
  }
  if (params.spool_time_constant_s > 0.0) {
    const double blend = 1.0 - std::exp(-dt_s / params.spool_time_constant_s);
    state.spool_v += (state.delayed_v - state.spool_v) * blend;
  } else {
    state.spool_v = state.delayed_v;
  }
  return cylinderSpeed(params, state.spool_v);
}

}  // namespace rowsim::hydraulics
