#include "sim/metrics/bode.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

namespace rowsim::metrics {
namespace {

const std::string kWhere = "rowsim::metrics::bandwidth3dB";
constexpr double kBandEdgeDb = -3.0;

void validate(const std::vector<BodePoint>& sorted) {
  if (sorted.empty()) throw std::invalid_argument(kWhere + ": no points");
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const BodePoint& p = sorted[i];
    if (!(std::isfinite(p.frequency_hz) && p.frequency_hz > 0.0 && std::isfinite(p.gain_db) &&
          std::isfinite(p.phase_lag_deg))) {
      throw std::invalid_argument(kWhere +
                                  ": every point needs a finite frequency above 0 Hz and a finite "
                                  "gain and phase lag (point at " +
                                  std::to_string(p.frequency_hz) + " Hz)");
    }
    if (i > 0 && p.frequency_hz == sorted[i - 1].frequency_hz) {
      throw std::invalid_argument(kWhere + ": two points at " + std::to_string(p.frequency_hz) +
                                  " Hz");
    }
  }
}

}  // namespace

Bandwidth bandwidth3dB(std::vector<BodePoint> points) {
  std::sort(points.begin(), points.end(),
            [](const BodePoint& a, const BodePoint& b) { return a.frequency_hz < b.frequency_hz; });
  validate(points);

  const auto in_band = [](const BodePoint& p) { return p.gain_db >= kBandEdgeDb; };
  const auto last_in_band = std::find_if(points.rbegin(), points.rend(), in_band);
  if (!in_band(points.front()) || last_in_band == points.rend()) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    return Bandwidth{false, false, kNaN, kNaN, kNaN, kNaN};
  }

  const BodePoint& below = *last_in_band;
  Bandwidth result{true,
                   false,
                   below.frequency_hz,
                   below.phase_lag_deg,
                   below.frequency_hz,
                   below.phase_lag_deg};
  if (last_in_band == points.rbegin()) {
    result.beyond_measured_range = true;
    return result;
  }
  const BodePoint& above = *std::prev(last_in_band);
  // Fraction of the way from `below` to `above` at which the straight line
  // between them in (log10 f, gain) reaches -3 dB. `above` is out of band,
  // so its gain is strictly lower and the division is safe.
  const double fraction = (below.gain_db - kBandEdgeDb) / (below.gain_db - above.gain_db);
  const double log_f = std::log10(below.frequency_hz) +
                       fraction * (std::log10(above.frequency_hz) - std::log10(below.frequency_hz));
  result.bandwidth_3db_hz = std::pow(10.0, log_f);
  result.phase_lag_deg =
      below.phase_lag_deg + fraction * (above.phase_lag_deg - below.phase_lag_deg);
  return result;
}

double extrapolatedBandwidth3dB(std::vector<BodePoint> points) {
  std::sort(points.begin(), points.end(),
            [](const BodePoint& a, const BodePoint& b) { return a.frequency_hz < b.frequency_hz; });
  validate(points);
  if (points.size() < 2) {
    throw std::invalid_argument(kWhere + ": extrapolation needs at least two points");
  }
  const BodePoint& a = points[points.size() - 2];
  const BodePoint& b = points.back();
  const double slope_db_per_decade =
      (b.gain_db - a.gain_db) / (std::log10(b.frequency_hz) - std::log10(a.frequency_hz));
  if (!(slope_db_per_decade < 0)) return std::numeric_limits<double>::infinity();
  return b.frequency_hz * std::pow(10.0, (kBandEdgeDb - b.gain_db) / slope_db_per_decade);
}

}  // namespace rowsim::metrics
