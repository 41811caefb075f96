// The largest distance in a point set is the one trying every pair gives,
// to the last bit, on sets of every shape: random, clustered as a plant's
// blade points are, collinear, repeated, tiny and huge.

#include "sim/geometry/point_set.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace rowsim::geometry {
namespace {

double everyPair_m2(const std::vector<Eigen::Vector2d>& points) {
  double largest_m2 = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j)
      largest_m2 = std::max(largest_m2, (points[i] - points[j]).squaredNorm());
  }
  return largest_m2;
}

TEST(PointSet, FewerThanTwoPointsHaveNoDistance) {
  EXPECT_EQ(largestSquaredDistance_m2({}), 0.0);
  EXPECT_EQ(largestSquaredDistance_m2({Eigen::Vector2d(0.3, -0.2)}), 0.0);
}

TEST(PointSet, TwoPointsAreTheirDistanceApart) {
  // 3-4-5: exactly 25 m^2.
  EXPECT_EQ(largestSquaredDistance_m2({Eigen::Vector2d(1, 1), Eigen::Vector2d(4, 5)}), 25.0);
}

TEST(PointSet, TheLargestDistanceIsEveryPairsToTheLastBit) {
  std::mt19937_64 draw(20261224);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> count(2, 400);
  for (int set = 0; set < 400; ++set) {
    const int n = count(draw);
    const double scale_m = set % 3 == 0 ? 1e-4 : (set % 3 == 1 ? 0.05 : 1e3);
    std::vector<Eigen::Vector2d> points;
    const int clusters = 1 + set % 6;  // leaflets: clumps of points
    std::vector<Eigen::Vector2d> centres;
    for (int c = 0; c < clusters; ++c) centres.emplace_back(unit(draw), unit(draw));
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& centre = centres[static_cast<std::size_t>(i % clusters)];
      points.push_back(scale_m * (centre + 0.1 * Eigen::Vector2d(unit(draw), unit(draw))));
    }
    ASSERT_EQ(largestSquaredDistance_m2(points), everyPair_m2(points)) << "set " << set;
  }
}

TEST(PointSet, CollinearRepeatedAndSymmetricSetsAgreeToo) {
  std::vector<Eigen::Vector2d> line;
  for (int i = 0; i < 50; ++i) line.emplace_back(0.01 * i, 0.02 * i);
  EXPECT_EQ(largestSquaredDistance_m2(line), everyPair_m2(line));
  const std::vector<Eigen::Vector2d> repeated(20, Eigen::Vector2d(0.1, 0.2));
  EXPECT_EQ(largestSquaredDistance_m2(repeated), 0.0);
  std::vector<Eigen::Vector2d> circle;  // many pairs tie for the largest
  for (int i = 0; i < 64; ++i) {
    const double angle = 6.283185307179586 * i / 64;
    circle.emplace_back(std::cos(angle), std::sin(angle));
  }
  EXPECT_EQ(largestSquaredDistance_m2(circle), everyPair_m2(circle));
}

}  // namespace
}  // namespace rowsim::geometry
