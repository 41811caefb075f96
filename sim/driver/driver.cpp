#include "sim/driver/driver.hpp"

#include <algorithm>
#include <cmath>

namespace rowsim::driver {

double stepDriver(const DriverParams& params, DriverState& state, double t_s, double dt_s,
                  const DriverView& view, const std::function<double(double)>& path_y_m) {
  // Pure pursuit: the arc from the rear axle through the aim point.
  const double x_aim = view.x_m + params.lookahead_m;
  const double dx = x_aim - view.x_m;
  const double dy = path_y_m(x_aim) - view.y_m;
  const double c = std::cos(view.heading_rad);
  const double s = std::sin(view.heading_rad);
  const double ahead_m = c * dx + s * dy;
  const double left_m = -s * dx + c * dy;
  const double curvature_1_m = 2.0 * left_m / (ahead_m * ahead_m + left_m * left_m);
  const double decided_rad = std::clamp(std::atan(params.wheelbase_m * curvature_1_m),
                                        -params.max_steer_rad, params.max_steer_rad);
  state.intents.push_back({t_s, decided_rad});
  while (!state.intents.empty() && state.intents.front().t_s + params.reaction_time_s <= t_s) {
    state.wanted_rad = state.intents.front().steer_rad;
    state.intents.pop_front();
  }
  const double max_change_rad = params.steer_rate_rad_s * dt_s;
  state.steer_rad +=
      std::clamp(state.wanted_rad - state.steer_rad, -max_change_rad, max_change_rad);
  return state.steer_rad;
}

}  // namespace rowsim::driver
