#include "render/reports/plot/decimation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rowsim::plot {

std::vector<std::size_t> envelopeIndices(const std::vector<double>& x, const std::vector<double>& y,
                                         double bucket_width) {
  std::vector<std::size_t> all(x.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  // A bucket keeps up to five samples: only a series with more per bucket
  // gets shorter.
  constexpr double kKeptPerBucket = 5.0;
  const bool usable = x.size() == y.size() && x.size() > 2 && bucket_width > 0.0 &&
                      std::isfinite(bucket_width) &&
                      std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); }) &&
                      std::is_sorted(x.begin(), x.end());
  if (!usable ||
      (x.back() - x.front()) / bucket_width * kKeptPerBucket >= static_cast<double>(x.size())) {
    return all;
  }

  std::vector<std::size_t> kept;
  std::size_t first = 0;
  while (first < x.size()) {
    const double bucket_end = x[first] + bucket_width;
    std::size_t last = first;
    while (last + 1 < x.size() && x[last + 1] < bucket_end) ++last;
    std::size_t lowest = first, highest = first, gap = x.size();
    for (std::size_t i = first; i <= last; ++i) {
      if (!std::isfinite(y[i])) {
        if (gap == x.size()) gap = i;
        continue;
      }
      if (!std::isfinite(y[lowest]) || y[i] < y[lowest]) lowest = i;
      if (!std::isfinite(y[highest]) || y[i] > y[highest]) highest = i;
    }
    const std::size_t before = kept.size();
    for (const std::size_t i : {first, lowest, highest, last}) kept.push_back(i);
    if (gap != x.size()) kept.push_back(gap);
    std::sort(kept.begin() + static_cast<std::ptrdiff_t>(before), kept.end());
    first = last + 1;
  }
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

}  // namespace rowsim::plot
