#include "sim/metrics/line_fit.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "sim/metrics/input_checks.hpp"

namespace rowsim::metrics {
namespace {

// Least-squares line through samples [first, last] (inclusive), which must
// hold at least two distinct times.
Line fitIndexRange(const std::vector<double>& t_s, const std::vector<double>& y, std::size_t first,
                   std::size_t last) {
  const auto n = static_cast<double>(last - first + 1);
  double t_sum = 0.0;
  double y_sum = 0.0;
  for (std::size_t i = first; i <= last; ++i) {
    t_sum += t_s[i];
    y_sum += y[i];
  }
  const double t_mean = t_sum / n;
  const double y_mean = y_sum / n;
  double tt = 0.0;
  double ty = 0.0;
  for (std::size_t i = first; i <= last; ++i) {
    const double dt = t_s[i] - t_mean;
    tt += dt * dt;
    ty += dt * (y[i] - y_mean);
  }
  return Line{t_mean, y_mean, ty / tt};
}

}  // namespace

double Line::valueAt(double t_s) const { return value_at_ref + slope_per_s * (t_s - t_ref_s); }

double Line::timeAt(double value) const { return t_ref_s + (value - value_at_ref) / slope_per_s; }

Line fitLine(const std::vector<double>& t_s, const std::vector<double>& y, double t_begin_s,
             double t_end_s) {
  const std::string where = "rowsim::metrics::fitLine";
  detail::requireSameSize(where, "t_s", t_s, "y", y);
  detail::requireStrictlyAscending(where, "t_s", t_s);
  const auto first =
      static_cast<std::size_t>(std::lower_bound(t_s.begin(), t_s.end(), t_begin_s) - t_s.begin());
  const auto end =
      static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), t_end_s) - t_s.begin());
  if (end < first + 2) {
    throw std::invalid_argument(where + ": fewer than two samples in the window [" +
                                std::to_string(t_begin_s) + ", " + std::to_string(t_end_s) + "] s");
  }
  return fitIndexRange(t_s, y, first, end - 1);
}

std::vector<double> centredSpeed(const std::vector<double>& t_s, const std::vector<double>& y,
                                 double window_s) {
  const std::string where = "rowsim::metrics::centredSpeed";
  detail::requireSize(where, "t_s", t_s, 2);
  detail::requireSameSize(where, "t_s", t_s, "y", y);
  detail::requireStrictlyAscending(where, "t_s", t_s);
  detail::requirePositive(where, "window_s", window_s);
  const double half = 0.5 * window_s;
  const std::size_t n = t_s.size();
  std::vector<double> speed(n);
  std::size_t lo = 0;
  std::size_t hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (t_s[lo] < t_s[i] - half) ++lo;
    while (hi + 1 < n && t_s[hi + 1] <= t_s[i] + half) ++hi;
    const std::size_t first = std::min(lo, i > 0 ? i - 1 : i);
    const std::size_t last = std::max(hi, i + 1 < n ? i + 1 : i);
    speed[i] = fitIndexRange(t_s, y, first, last).slope_per_s;
  }
  return speed;
}

}  // namespace rowsim::metrics
