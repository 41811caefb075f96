#include "sim/metrics/frequency_response.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/core/units.hpp"
#include "sim/metrics/dwell.hpp"
#include "sim/metrics/input_checks.hpp"
#include "sim/metrics/line_fit.hpp"
#include "sim/metrics/sine_fit.hpp"

namespace rowsim::metrics {
namespace {

const std::string kWhere = "rowsim::metrics::analyseCrank";

// An angle in degrees wrapped into [-180, 180).
double wrapDegrees(double angle_deg) {
  const double wrapped = std::fmod(angle_deg + 180.0, 360.0);
  return (wrapped < 0.0 ? wrapped + 360.0 : wrapped) - 180.0;
}

}  // namespace

CrankMetrics analyseCrank(const std::vector<double>& t_s, const std::vector<double>& target_y_m,
                          const std::vector<double>& implement_y_m, double frequency_hz,
                          const CrankCriteria& criteria) {
  detail::requireSize(kWhere, "t_s", t_s, 2);
  detail::requireSameSize(kWhere, "t_s", t_s, "target_y_m", target_y_m);
  detail::requireSameSize(kWhere, "t_s", t_s, "implement_y_m", implement_y_m);
  detail::requireFinite(kWhere, "t_s", t_s);
  detail::requireFinite(kWhere, "target_y_m", target_y_m);
  detail::requireFinite(kWhere, "implement_y_m", implement_y_m);
  detail::requireStrictlyAscending(kWhere, "t_s", t_s);
  detail::requirePositive(kWhere, "frequency_hz", frequency_hz);
  detail::requireNonNegative(kWhere, "settle_cycles", criteria.settle_cycles);
  detail::requirePositive(kWhere, "speed_window_s", criteria.speed_window_s);
  detail::requirePositive(kWhere, "stop_speed_m_s", criteria.stop_speed_m_s);
  detail::requirePositive(kWhere, "stop_min_duration_s", criteria.stop_min_duration_s);

  const double period_s = 1.0 / frequency_hz;
  const double begin_s = t_s.front() + criteria.settle_cycles * period_s;
  // A trace logged for exactly k periods ends a rounding error short of the
  // k-th; the tolerance (a millionth of a cycle) keeps that cycle.
  constexpr double kWholeCycleTolerance = 1e-6;
  const double cycles_available = (t_s.back() - begin_s) / period_s;
  const int cycles = cycles_available > 0.0
                         ? static_cast<int>(std::floor(cycles_available + kWholeCycleTolerance))
                         : 0;
  if (cycles < 1) {
    throw std::invalid_argument(kWhere + ": less than one whole cycle of " +
                                std::to_string(period_s) + " s remains after skipping " +
                                std::to_string(criteria.settle_cycles) + " settle cycles");
  }
  // The window may end up to the tolerance after the last sample; fitSine
  // only uses the samples inside it.
  const double end_s = begin_s + cycles * period_s;

  const SineFit target = fitSine(t_s, target_y_m, frequency_hz, begin_s, end_s);
  const SineFit implement = fitSine(t_s, implement_y_m, frequency_hz, begin_s, end_s);
  if (!(target.amplitude > 0.0)) {
    throw std::invalid_argument(kWhere + ": the target does not move at " +
                                std::to_string(frequency_hz) + " Hz");
  }

  CrankMetrics metrics{};
  metrics.frequency_hz = frequency_hz;
  metrics.gain_db = 20.0 * std::log10(implement.amplitude / target.amplitude);
  metrics.phase_lag_deg = wrapDegrees(radToDeg(target.phase_rad - implement.phase_rad));
  metrics.target_full_amplitude_mm = mToMm(2.0 * target.amplitude);
  metrics.implement_full_amplitude_mm = mToMm(2.0 * implement.amplitude);
  metrics.cycles_used = cycles;

  const std::vector<double> speed = centredSpeed(t_s, implement_y_m, criteria.speed_window_s);
  int stairs = 0;
  for (const Dwell& dwell :
       findDwells(t_s, speed, criteria.stop_speed_m_s, criteria.stop_min_duration_s,
                  0.5 * criteria.speed_window_s)) {
    const double midpoint_s = 0.5 * (dwell.start_s + dwell.end_s);
    if (midpoint_s >= begin_s && midpoint_s < end_s) ++stairs;
  }
  metrics.stair_count = stairs;
  metrics.stairs_per_cycle = static_cast<double>(stairs) / cycles;
  return metrics;
}

}  // namespace rowsim::metrics
