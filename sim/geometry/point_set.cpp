#include "sim/geometry/point_set.hpp"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <utility>

namespace rowsim::geometry {

double largestSquaredDistance_m2(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 2) return 0.0;
  // Two points are at most r_a + r_b apart, r their distances from the
  // first point. Taken farthest first, once that bound falls below the
  // best distance found no later pair can beat it. The bound is widened by
  // far more than the rounding of either side (1e-9 against about 1e-15),
  // so a pair it skips is surely shorter than the best: the maximum is the
  // one the full search finds.
  constexpr double kBoundSlack = 1.0 + 1e-9;
  std::vector<std::pair<double, std::size_t>> by_reach;  // (r [m], index), farthest first
  by_reach.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    by_reach.emplace_back((points[i] - points.front()).norm(), i);
  }
  std::sort(by_reach.begin(), by_reach.end(), std::greater<>());
  double largest_m2 = 0.0;
  for (std::size_t a = 0; a + 1 < by_reach.size(); ++a) {
    for (std::size_t b = a + 1; b < by_reach.size(); ++b) {
      const double bound_m = by_reach[a].first + by_reach[b].first;
      if (bound_m * bound_m * kBoundSlack < largest_m2) break;
      // Subtracted in index order, as the full search does: the same rounding.
      const std::size_t i = std::min(by_reach[a].second, by_reach[b].second);
      const std::size_t j = std::max(by_reach[a].second, by_reach[b].second);
      largest_m2 = std::max(largest_m2, (points[i] - points[j]).squaredNorm());
    }
  }
  return largest_m2;
}

}  // namespace rowsim::geometry
