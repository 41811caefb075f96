#include "sim/metrics/step_response.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "sim/core/units.hpp"
#include "sim/metrics/dwell.hpp"
#include "sim/metrics/input_checks.hpp"
#include "sim/metrics/line_fit.hpp"

namespace rowsim::metrics {
namespace {

const std::string kWhere = "rowsim::metrics::analyseStep";

void validate(const StepTrace& trace, const StepCriteria& criteria) {
  detail::requireSize(kWhere, "t_s", trace.t_s, 3);
  detail::requireSameSize(kWhere, "t_s", trace.t_s, "target_y_m", trace.target_y_m);
  detail::requireSameSize(kWhere, "t_s", trace.t_s, "implement_y_m", trace.implement_y_m);
  detail::requireSameSize(kWhere, "t_s", trace.t_s, "voltage_v", trace.voltage_v);
  detail::requireFinite(kWhere, "t_s", trace.t_s);
  detail::requireFinite(kWhere, "target_y_m", trace.target_y_m);
  detail::requireFinite(kWhere, "implement_y_m", trace.implement_y_m);
  detail::requireFinite(kWhere, "voltage_v", trace.voltage_v);
  detail::requireStrictlyAscending(kWhere, "t_s", trace.t_s);
  detail::requireFinite(kWhere, "step_time_s", trace.step_time_s);
  if (!std::isnan(trace.first_voltage_s) &&
      !(trace.step_time_s <= trace.first_voltage_s && trace.first_voltage_s <= trace.t_s.back())) {
    throw std::invalid_argument(
        kWhere + ": first_voltage_s must lie between step_time_s and the trace's end");
  }
  detail::requirePositive(kWhere, "voltage_on_v", criteria.voltage_on_v);
  detail::requirePositive(kWhere, "moving_threshold_m", criteria.moving_threshold_m);
  detail::requirePositive(kWhere, "speed_window_s", criteria.speed_window_s);
  detail::requirePositive(kWhere, "rest_speed_m_s", criteria.rest_speed_m_s);
  detail::requirePositive(kWhere, "rest_duration_s", criteria.rest_duration_s);
  detail::requirePositive(kWhere, "deadband_m", criteria.deadband_m);
  if (!(trace.t_s.front() < trace.step_time_s && trace.step_time_s < trace.t_s.back())) {
    throw std::invalid_argument(kWhere +
                                ": step_time_s must lie inside the trace, after its first sample");
  }
}

double meanOver(const std::vector<double>& values, std::size_t first, std::size_t last) {
  double sum = 0.0;
  for (std::size_t i = first; i <= last; ++i) sum += values[i];
  return sum / static_cast<double>(last - first + 1);
}

std::size_t firstIndexAtOrAfter(const std::vector<double>& t_s, double time_s) {
  return static_cast<std::size_t>(std::lower_bound(t_s.begin(), t_s.end(), time_s) - t_s.begin());
}

// First sample after `from` at which the implement is beyond the threshold
// towards `direction` (+1 or -1) and stays there for a whole speed window.
std::optional<std::size_t> findMovingCrossing(const std::vector<double>& t_s,
                                              const std::vector<double>& y, std::size_t from,
                                              double y0, double direction,
                                              const StepCriteria& criteria) {
  const auto beyond = [&](std::size_t i) {
    return direction * (y[i] - y0) > criteria.moving_threshold_m;
  };
  for (std::size_t i = from + 1; i < y.size(); ++i) {
    if (!beyond(i)) continue;
    std::size_t j = i;
    while (j + 1 < y.size() && t_s[j + 1] <= t_s[i] + criteria.speed_window_s && beyond(j + 1)) {
      ++j;
    }
    const bool window_complete = j + 1 >= y.size() || t_s[j + 1] > t_s[i] + criteria.speed_window_s;
    if (window_complete) return i;
    i = j;  // fell back inside the threshold at j + 1: keep looking after it
  }
  return std::nullopt;
}

// Instant at which `line` passes `level`, clamped to [earliest, latest];
// `fallback` when the line's slope does not have the sign of `heading`
// (+1 or -1), i.e. the fitted motion is not the one being timed.
double lineReachesLevel(const Line& line, double level, double heading, double earliest,
                        double latest, double fallback) {
  if (!(heading * line.slope_per_s > 0.0)) return fallback;
  return std::clamp(line.timeAt(level), earliest, latest);
}

// The start of motion after the first voltage at sample `on`: the sample
// of the threshold crossing and the back-extrapolated instant (see the
// header). Throws when the implement never starts.
struct MotionStart {
  std::size_t crossing;
  double time_s;
};

// `on` is the first sample at or after the first voltage, output at t_on_s.
MotionStart findMotionStart(const StepTrace& trace, std::size_t on, double t_on_s,
                            double target_after, const StepCriteria& criteria) {
  const std::vector<double>& t = trace.t_s;
  const std::vector<double>& y = trace.implement_y_m;
  const std::size_t rest_first = firstIndexAtOrAfter(t, t[on] - criteria.speed_window_s);
  const double y0 = meanOver(y, rest_first, on);
  const double direction = target_after > y0 ? 1.0 : -1.0;
  const std::optional<std::size_t> crossing = findMovingCrossing(t, y, on, y0, direction, criteria);
  if (!crossing) {
    throw std::invalid_argument(kWhere +
                                ": the implement never moves more than moving_threshold_m "
                                "towards the target after the voltage");
  }
  const std::size_t cross = *crossing;
  const Line start_line = fitLine(t, y, t[cross], t[cross] + criteria.speed_window_s);
  return MotionStart{cross,
                     lineReachesLevel(start_line, y0, direction, t_on_s, t[cross], t[cross])};
}

// The rest inside the band after the start of motion: its settling instant
// and mean error target - implement [m]; none if the implement never
// comes to rest there.
struct Rest {
  double settled_s;
  double mean_error_m;
};

std::optional<Rest> findRestInBand(const StepTrace& trace, std::size_t cross,
                                   const StepCriteria& criteria) {
  const std::vector<double>& t = trace.t_s;
  const std::vector<double>& y = trace.implement_y_m;
  const std::vector<double> speed = centredSpeed(t, y, criteria.speed_window_s);
  for (const Dwell& dwell : findDwells(t, speed, criteria.rest_speed_m_s, criteria.rest_duration_s,
                                       0.5 * criteria.speed_window_s)) {
    if (dwell.first <= cross) continue;
    const double y_rest = meanOver(y, dwell.first, dwell.last);
    const double mean_error = meanOver(trace.target_y_m, dwell.first, dwell.last) - y_rest;
    if (std::abs(mean_error) > criteria.deadband_m) continue;

    const auto away = [&](std::size_t i) {
      return std::abs(y[i] - y_rest) > criteria.moving_threshold_m;
    };
    std::size_t last_away = dwell.first;
    while (last_away > cross && !away(last_away)) --last_away;
    if (!away(last_away)) return Rest{dwell.start_s, mean_error};
    const Line stop_line = fitLine(t, y, t[last_away] - criteria.speed_window_s, t[last_away]);
    const double heading = y_rest > y[last_away] ? 1.0 : -1.0;
    return Rest{
        lineReachesLevel(stop_line, y_rest, heading, t[last_away], dwell.end_s, dwell.start_s),
        mean_error};
  }
  return std::nullopt;
}

}  // namespace

StepMetrics analyseStep(const StepTrace& trace, const StepCriteria& criteria) {
  validate(trace, criteria);
  const std::vector<double>& t = trace.t_s;

  const std::size_t first_after_step = firstIndexAtOrAfter(t, trace.step_time_s);
  const double target_before = trace.target_y_m[first_after_step - 1];
  const double target_after = trace.target_y_m.back();
  const double step_distance_m = std::abs(target_after - target_before);
  if (step_distance_m == 0.0) {
    throw std::invalid_argument(
        kWhere + ": the target does not step (it ends where it was before step_time_s)");
  }

  std::size_t on = first_after_step;
  double t_on_s = trace.first_voltage_s;
  if (std::isnan(t_on_s)) {
    while (on < t.size() && !(std::abs(trace.voltage_v[on]) > criteria.voltage_on_v)) ++on;
    if (on == t.size()) {
      throw std::invalid_argument(kWhere + ": no control voltage above " +
                                  std::to_string(criteria.voltage_on_v) +
                                  " V is output after the step");
    }
    t_on_s = t[on];
  } else {
    on = firstIndexAtOrAfter(t, t_on_s);
  }
  const MotionStart start = findMotionStart(trace, on, t_on_s, target_after, criteria);

  StepMetrics metrics{};
  metrics.step_distance_mm = mToMm(step_distance_m);
  metrics.controller_delay_s = t_on_s - trace.step_time_s;
  metrics.dead_time_s = start.time_s - t_on_s;
  if (const std::optional<Rest> rest = findRestInBand(trace, start.crossing, criteria)) {
    metrics.settled = true;
    metrics.settling_time_s = rest->settled_s - start.time_s;
    metrics.residual_error_mm = mToMm(std::abs(rest->mean_error_m));
    metrics.cylinder_speed_mm_s = metrics.step_distance_mm / metrics.settling_time_s;
  } else {
    metrics.settled = false;
    metrics.settling_time_s = std::numeric_limits<double>::quiet_NaN();
    metrics.cylinder_speed_mm_s = std::numeric_limits<double>::quiet_NaN();
    metrics.residual_error_mm =
        mToMm(std::abs(trace.target_y_m.back() - trace.implement_y_m.back()));
  }
  return metrics;
}

}  // namespace rowsim::metrics
