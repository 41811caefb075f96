#include "sim/metrics/dwell.hpp"

#include <cmath>
#include <string>

#include "sim/metrics/input_checks.hpp"

namespace rowsim::metrics {

std::vector<Dwell> findDwells(const std::vector<double>& t_s, const std::vector<double>& speed,
                              double max_speed, double min_duration_s, double merge_gap_s) {
  const std::string where = "rowsim::metrics::findDwells";
  detail::requireSameSize(where, "t_s", t_s, "speed", speed);
  detail::requireStrictlyAscending(where, "t_s", t_s);
  detail::requirePositive(where, "max_speed", max_speed);
  detail::requireNonNegative(where, "min_duration_s", min_duration_s);
  detail::requireNonNegative(where, "merge_gap_s", merge_gap_s);

  std::vector<Dwell> runs;
  for (std::size_t i = 0; i < speed.size(); ++i) {
    if (!(std::abs(speed[i]) < max_speed)) continue;
    const bool extends_last_run = !runs.empty() && runs.back().last + 1 == i;
    const bool bridges_short_gap = !runs.empty() && t_s[i] - runs.back().end_s < merge_gap_s;
    if (extends_last_run || bridges_short_gap) {
      runs.back().last = i;
      runs.back().end_s = t_s[i];
    } else {
      runs.push_back(Dwell{i, i, t_s[i], t_s[i]});
    }
  }

  std::vector<Dwell> dwells;
  for (const Dwell& run : runs) {
    if (run.durationS() >= min_duration_s) dwells.push_back(run);
  }
  return dwells;
}

}  // namespace rowsim::metrics
