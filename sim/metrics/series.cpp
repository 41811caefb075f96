#include "sim/metrics/series.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/metrics/input_checks.hpp"

namespace rowsim::metrics {

std::vector<double> interpolateAt(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& x_query) {
  const std::string where = "rowsim::metrics::interpolateAt";
  detail::requireSize(where, "x", x, 2);
  detail::requireSameSize(where, "x", x, "y", y);
  detail::requireFinite(where, "x", x);
  detail::requireFinite(where, "y", y);
  detail::requireStrictlyAscending(where, "x", x);

  std::vector<double> result;
  result.reserve(x_query.size());
  for (std::size_t q = 0; q < x_query.size(); ++q) {
    const double xq = x_query[q];
    if (!(xq >= x.front() && xq <= x.back())) {
      std::ostringstream message;
      message.precision(10);
      message << where << ": x_query[" << q << "] = " << xq << " lies outside the sampled range ["
              << x.front() << ", " << x.back() << "]";
      throw std::invalid_argument(message.str());
    }
    // Index of the first sample above xq, clamped so that xq == x.back()
    // uses the last interval.
    const auto above = std::upper_bound(x.begin(), x.end(), xq);
    const std::size_t hi =
        std::min<std::size_t>(static_cast<std::size_t>(above - x.begin()), x.size() - 1);
    const std::size_t lo = hi - 1;
    const double fraction = (xq - x[lo]) / (x[hi] - x[lo]);
    result.push_back(y[lo] + fraction * (y[hi] - y[lo]));
  }
  return result;
}

std::vector<double> stationGrid(double start_m, double end_m, double spacing_m) {
  const std::string where = "rowsim::metrics::stationGrid";
  detail::requireFinite(where, "start_m", start_m);
  detail::requireFinite(where, "end_m", end_m);
  detail::requirePositive(where, "spacing_m", spacing_m);
  if (end_m < start_m) {
    throw std::invalid_argument(where + ": end_m must not be below start_m");
  }
  // The 1e-9 keeps an end that is meant to be on the grid (20 m at 0.2 m:
  // 100 spacings, computed as 99.999999...) from being dropped.
  constexpr double kOnGridTolerance = 1e-9;
  const auto intervals =
      static_cast<std::size_t>(std::floor((end_m - start_m) / spacing_m + kOnGridTolerance));
  std::vector<double> stations(intervals + 1);
  for (std::size_t i = 0; i <= intervals; ++i) {
    stations[i] = start_m + static_cast<double>(i) * spacing_m;
  }
  return stations;
}

ErrorStats errorStats(const std::vector<double>& e) {
  const std::string where = "rowsim::metrics::errorStats";
  detail::requireSize(where, "e", e, 1);
  detail::requireFinite(where, "e", e);
  double sum = 0.0;
  double sum_squares = 0.0;
  ErrorStats stats{0.0, 0.0, 0.0, e.front(), e.front(), e.size()};
  for (const double value : e) {
    sum += value;
    sum_squares += value * value;
    stats.max_abs = std::max(stats.max_abs, std::abs(value));
    stats.min = std::min(stats.min, value);
    stats.max = std::max(stats.max, value);
  }
  const auto n = static_cast<double>(e.size());
  stats.rms = std::sqrt(sum_squares / n);
  stats.mean = sum / n;
  return stats;
}

Spread spread(const std::vector<double>& values) {
  const std::string where = "rowsim::metrics::spread";
  detail::requireSize(where, "values", values, 1);
  detail::requireFinite(where, "values", values);
  const auto n = static_cast<double>(values.size());
  double sum = 0.0;
  for (const double value : values) sum += value;
  const double mean = sum / n;
  // Two passes: the squared deviations from the mean do not cancel the way
  // sum(x^2) - n*mean^2 does when the spread is small against the mean.
  double sum_squared_deviation = 0.0;
  for (const double value : values) {
    sum_squared_deviation += (value - mean) * (value - mean);
  }
  const double stddev = values.size() > 1 ? std::sqrt(sum_squared_deviation / (n - 1.0)) : 0.0;
  const auto [min_it, max_it] = std::minmax_element(values.begin(), values.end());
  return Spread{mean, stddev, *min_it, *max_it, values.size()};
}

}  // namespace rowsim::metrics
