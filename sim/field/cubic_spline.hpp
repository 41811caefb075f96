#pragma once
// A natural cubic spline y(x) through measured points: the smooth curve a
// surveyed line takes between its points (continuous in value, slope and
// curvature; straight beyond the last points, along their slope).

#include <vector>

namespace rowsim::field {

class CubicSpline {
 public:
  // x strictly ascending, at least two points, as long as y [any unit].
  // Throws std::invalid_argument otherwise.
  CubicSpline(std::vector<double> x, std::vector<double> y);

  double valueAt(double x) const;  // y at x [unit of y]
  double slopeAt(double x) const;  // dy/dx at x [unit of y per unit of x]
  // d2y/dx2 at x, linear between the knots, 0 beyond the ends [unit of y per unit of x^2].
  double secondDerivativeAt(double x) const;

  const std::vector<double>& knotsX() const { return x_; }  // the points' x, ascending

 private:
  // The interval [x_i, x_i+1] holding x (the first or last beyond the ends).
  std::size_t intervalOf(double x) const;

  std::vector<double> x_, y_;
  std::vector<double> curvature_;  // second derivative at each knot; 0 at the ends (natural)
};

}  // namespace rowsim::field
