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

namespace {

// Advances the spool by dt_s towards the delayed command and returns the
// cylinder's travel over that time [m, +left]: the speed of the spool's mean
// position over the interval (exact while the spool stays in one region of
// cylinderSpeed; the spool's first-order lag is solved in closed form).
double advanceSpool(const ValveParams& params, ValveState& state, double dt_s) {
  if (dt_s <= 0.0) return 0.0;
  double mean_spool_v = state.delayed_v;
  if (params.spool_time_constant_s > 0.0) {
    const double ratio = dt_s / params.spool_time_constant_s;
    const double decay = std::exp(-ratio);
    const double gap_v = state.spool_v - state.delayed_v;
    mean_spool_v = state.delayed_v + gap_v * (1.0 - decay) / ratio;
    state.spool_v = state.delayed_v + gap_v * decay;
  } else {
    state.spool_v = state.delayed_v;
  }
  return cylinderSpeed(params, mean_spool_v) * dt_s;
}

}  // namespace

double stepValve(const ValveParams& params, ValveState& state, double t_s, double dt_s) {
  const double t_end_s = t_s + dt_s;
  // A command reaches the spool when its dead time has passed, at its own
  // time inside the step: the step is split there, so the travel (and the
  // dead time a step response shows) does not depend on the step size.
  double t = t_s;
  double travel_m = 0.0;
  while (!state.pending.empty() && state.pending.front().t_s + params.dead_time_s <= t_end_s) {
    const double arrival_s = std::max(t, state.pending.front().t_s + params.dead_time_s);
    travel_m += advanceSpool(params, state, arrival_s - t);
    t = arrival_s;
    state.delayed_v = state.pending.front().voltage_v;
    state.pending.pop_front();
  }
  travel_m += advanceSpool(params, state, t_end_s - t);
  return travel_m / dt_s;
}

}  // namespace rowsim::hydraulics
