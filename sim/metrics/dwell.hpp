// Dwells: intervals during which something stood still. A step response
// settles into one; a low-frequency crank run is a staircase of them.
#pragma once

#include <cstddef>
#include <vector>

namespace rowsim::metrics {

// Samples first..last (inclusive) of a series, covering [start_s, end_s].
struct Dwell {
  std::size_t first;
  std::size_t last;
  double start_s;  // t_s[first] [s]
  double end_s;    // t_s[last] [s]
  double durationS() const { return end_s - start_s; }
};

// The dwells of a speed series: maximal runs of samples with
// |speed| < max_speed that last at least min_duration_s. Two runs separated
// by less than merge_gap_s are first joined into one. With a speed smoothed
// over a window w (centredSpeed), any real move, however short, keeps the
// speed up for about w, while an excursion caused by noise lasts a fraction
// of w: the analyses here merge gaps shorter than w / 2 (0 merges nothing).
// t_s in s, strictly ascending; speed and max_speed in one unit (e.g. m/s).
std::vector<Dwell> findDwells(const std::vector<double>& t_s, const std::vector<double>& speed,
                              double max_speed, double min_duration_s, double merge_gap_s);

}  // namespace rowsim::metrics
