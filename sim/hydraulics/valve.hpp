#pragma once
// The side-shift's solenoid valve and cylinder: control voltage in, cylinder
// speed out. Parameters apart from state; one explicit step.
//
// Signs: positive voltage and positive speed move the implement left (+y of
// the tractor frame). The side-shift cylinder is double-rod (through-rod),
// as side shifts usually are, so both directions have the same area, speed
// and force.

#include <deque>

namespace rowsim::hydraulics {

// No defaults here: the scenario holds them (run::valveParams builds these).
struct ValveParams {
  double dead_time_s;            // command -> flow dead time (hose compliance, spool travel) [s]
  double spool_time_constant_s;  // first-order spool lag after the dead time [s]; 0: none
  double speed_per_volt_m_s;     // cylinder speed per volt in the linear region [m/s/V]
  double v_min_v;                // below this |voltage| the spool passes no flow [V]
  double v_max_v;                // above this |voltage| the speed saturates [V]
  double max_speed_m_s;          // the valve's rated flow over the piston area [m/s]
  double force_limit_n;          // relief pressure x annulus area [N]
};

struct ValveState {
  struct Command {
    double t_s;
    double voltage_v;
  };
  std::deque<Command> pending;  // commands not yet through the dead time, oldest first
  double delayed_v = 0.0;       // command that has passed the dead time [V]
  double spool_v = 0.0;         // spool position as an equivalent voltage [V]
};

// Records a new control voltage issued at t_s (the computer's output changes
// then; it holds until the next command).
void commandVoltage(ValveState& state, double t_s, double voltage_v);

// Advances the valve to t_s + dt_s and returns the cylinder's mean speed over
// that step [m/s, +left]: a command acts from its own time plus the dead
// time, wherever that falls in the step.
double stepValve(const ValveParams& params, ValveState& state, double t_s, double dt_s);

// Steady-state cylinder speed for a spool voltage: zero inside +-v_min_v,
// proportional up to +-v_max_v, saturated beyond, and never faster than the
// valve's rated flow allows [m/s, +left].
double cylinderSpeed(const ValveParams& params, double spool_v);

}  // namespace rowsim::hydraulics
