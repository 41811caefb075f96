#include "sim/field/cubic_spline.hpp"

#include <algorithm>
#include <stdexcept>

namespace rowsim::field {

CubicSpline::CubicSpline(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)), curvature_(x_.size(), 0.0) {
  if (x_.size() < 2 || x_.size() != y_.size()) {
    throw std::invalid_argument("CubicSpline: needs at least two points, as many x as y");
  }
  for (std::size_t i = 1; i < x_.size(); ++i) {
    if (!(x_[i] > x_[i - 1])) throw std::invalid_argument("CubicSpline: x must ascend strictly");
  }
  // The tridiagonal system of the interior curvatures (natural ends: zero),
  // h[i-1] M[i-1] + 2 (h[i-1] + h[i]) M[i] + h[i] M[i+1] = 6 (slope[i] - slope[i-1]),
  // solved by forward elimination and back substitution.
  const std::size_t n = x_.size();
  if (n < 3) return;
  std::vector<double> diagonal(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x_[i] - x_[i - 1];
    const double h1 = x_[i + 1] - x_[i];
    diagonal[i] = 2.0 * (h0 + h1);
    rhs[i] = 6.0 * ((y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0);
    if (i > 1) {
      const double factor = h0 / diagonal[i - 1];
      diagonal[i] -= factor * h0;
      rhs[i] -= factor * rhs[i - 1];
    }
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    const double h1 = x_[i + 1] - x_[i];
    curvature_[i] = (rhs[i] - h1 * curvature_[i + 1]) / diagonal[i];
  }
}

std::size_t CubicSpline::intervalOf(double x) const {
  const auto above = std::upper_bound(x_.begin(), x_.end(), x);
  const std::size_t i = above == x_.begin() ? 0 : static_cast<std::size_t>(above - x_.begin()) - 1;
  return std::min(i, x_.size() - 2);
}

double CubicSpline::valueAt(double x) const {
  if (x < x_.front()) return y_.front() + slopeAt(x_.front()) * (x - x_.front());
  if (x > x_.back()) return y_.back() + slopeAt(x_.back()) * (x - x_.back());
  const std::size_t i = intervalOf(x);
  const double h = x_[i + 1] - x_[i];
  const double a = (x_[i + 1] - x) / h;  // weight of the left knot
  const double b = 1.0 - a;
  return a * y_[i] + b * y_[i + 1] +
         ((a * a * a - a) * curvature_[i] + (b * b * b - b) * curvature_[i + 1]) * h * h / 6.0;
}

double CubicSpline::slopeAt(double x) const {
  const double clamped = std::clamp(x, x_.front(), x_.back());
  const std::size_t i = intervalOf(clamped);
  const double h = x_[i + 1] - x_[i];
  const double a = (x_[i + 1] - clamped) / h;
  const double b = 1.0 - a;
  return (y_[i + 1] - y_[i]) / h +
         ((1.0 - 3.0 * a * a) * curvature_[i] + (3.0 * b * b - 1.0) * curvature_[i + 1]) * h / 6.0;
}

double CubicSpline::secondDerivativeAt(double x) const {
  if (x < x_.front() || x > x_.back()) return 0.0;
  const std::size_t i = intervalOf(x);
  const double a = (x_[i + 1] - x) / (x_[i + 1] - x_[i]);
  return a * curvature_[i] + (1.0 - a) * curvature_[i + 1];
}

}  // namespace rowsim::field
