// Tests of sim/field/cubic_spline against what a natural cubic spline must
// do: pass through its points, reproduce a straight line exactly, be smooth
// (slope and curvature continuous) at its inner points, and run straight
// beyond its ends.

#include "sim/field/cubic_spline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace rowsim::field {
namespace {

constexpr double kRounding = 1e-12;  // sums of a few metre-sized terms

TEST(CubicSpline, PassesThroughItsPoints) {
  const std::vector<double> x = {0.0, 1.5, 2.0, 4.0, 7.0};
  const std::vector<double> y = {0.0, 0.1, -0.05, 0.2, 0.0};
  const CubicSpline spline(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(spline.valueAt(x[i]), y[i], kRounding);
}

TEST(CubicSpline, ReproducesAStraightLine) {
  const CubicSpline spline({0.0, 1.0, 3.0, 6.0}, {0.5, 0.7, 1.1, 1.7});  // y = 0.5 + 0.2 x
  for (const double x : {-2.0, 0.3, 2.2, 5.9, 9.0}) {
    EXPECT_NEAR(spline.valueAt(x), 0.5 + 0.2 * x, kRounding) << x;
    EXPECT_NEAR(spline.slopeAt(x), 0.2, kRounding) << x;
  }
}

TEST(CubicSpline, IsSmoothAtItsInnerPointsAndStraightBeyondItsEnds) {
  const CubicSpline spline({0.0, 2.0, 4.0, 6.0, 8.0}, {0.0, 0.1, -0.1, 0.05, 0.0});
  // Slope from either side of an inner point agrees to the step's first
  // order (h = 1e-6 m: 1e-5 of the curvature), curvature to its rounding.
  constexpr double h = 1e-6;
  for (const double knot : {2.0, 4.0, 6.0}) {
    EXPECT_NEAR(spline.slopeAt(knot - h), spline.slopeAt(knot + h), 1e-5) << knot;
    const double left = (spline.slopeAt(knot - h) - spline.slopeAt(knot - 2 * h)) / h;
    const double right = (spline.slopeAt(knot + 2 * h) - spline.slopeAt(knot + h)) / h;
    EXPECT_NEAR(left, right, 1e-3) << knot;
  }
  // Beyond the ends: straight along the end slope (natural ends: no curvature).
  EXPECT_NEAR(spline.valueAt(10.0), spline.valueAt(8.0) + 2.0 * spline.slopeAt(8.0), kRounding);
  EXPECT_NEAR(spline.valueAt(-1.0), spline.valueAt(0.0) - spline.slopeAt(0.0), kRounding);
}

TEST(CubicSpline, RefusesTooFewOrUnorderedPoints) {
  EXPECT_THROW(CubicSpline({1.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, 1.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, 2.0, 1.0}, {0.0, 0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::field
