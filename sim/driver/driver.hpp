#pragma once
// A person steering the tractor: looks at a point on the path they mean to
// drive, some metres ahead, and turns the front wheels toward it (pure
// pursuit from the rear axle), with a reaction delay and a limited steering
// speed. Parameters apart from state; one explicit step.

#include <deque>
#include <functional>

namespace rowsim::driver {

struct DriverParams {
  double lookahead_m = 2.5;        // distance ahead of the rear axle of the aim point [m]
  double reaction_time_s = 0.3;    // delay from seeing to steering [s]
  double wheelbase_m = 1.75;       // tractor wheelbase [m]
  double max_steer_rad = 0.61;     // front wheel steering limit [rad]
  double steer_rate_rad_s = 0.70;  // front wheel steering rate limit [rad/s]
};

struct DriverState {
  struct Intent {
    double t_s;
    double steer_rad;
  };
  std::deque<Intent> intents;  // steering decided but not yet acted on, oldest first
  double wanted_rad = 0.0;     // steering angle the driver is turning toward [rad, +left]
  double steer_rad = 0.0;      // front wheel angle now [rad, +left]
};

// What the driver sees: the rear axle centre (world x, y [m]) and heading
// (yaw from +x, +left [rad]); path_y_m(x) is the lateral position [m] they
// mean to drive at distance x.
struct DriverView {
  double x_m;
  double y_m;
  double heading_rad;
};

// Advances the driver by dt_s from t_s; returns the front wheel angle [rad, +left].
double stepDriver(const DriverParams& params, DriverState& state, double t_s, double dt_s,
                  const DriverView& view, const std::function<double(double)>& path_y_m);

}  // namespace rowsim::driver
