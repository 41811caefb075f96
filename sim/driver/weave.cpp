#include "sim/driver/weave.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace rowsim::driver {
namespace {

constexpr double kSpacing_m =
    0.05;  // tabulation step: far finer than any wavelength a driver makes

// A Gauss-Markov process filtered twice (critically damped second order),
// so the path is smooth enough to steer along; unit variance is not needed
// because the sum is normalised afterwards.
std::vector<double> smoothWander(std::size_t n, double correlation_m, std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  const double a = std::exp(-kSpacing_m / correlation_m);
  const double drive = std::sqrt(1.0 - a * a);
  std::vector<double> out(n);
  // Start both stages in their joint steady state (the second stage's
  // variance is (1 + a^2) / d^2, its covariance with the first 1 / d), so
  // the weave is as strong at the field's start as at its end.
  double first = unit(rng);
  double second = (first + a * unit(rng)) / drive;
  for (std::size_t i = 0; i < n; ++i) {
    first = a * first + drive * unit(rng);
    second = a * second + drive * first;
    out[i] = second;
  }
  return out;
}

}  // namespace

LateralProfile::LateralProfile(double x0_m, double spacing_m, std::vector<double> y_m)
    : x0_m_(x0_m), spacing_m_(spacing_m), y_m_(std::move(y_m)) {
  if (y_m_.size() < 2 || !(spacing_m_ > 0)) {
    throw std::invalid_argument("LateralProfile needs at least two points and a positive spacing");
  }
}

double LateralProfile::y_m(double x_m) const {
  const double u = (x_m - x0_m_) / spacing_m_;
  if (u <= 0) return y_m_.front();
  const auto last = static_cast<double>(y_m_.size() - 1);
  if (u >= last) return y_m_.back();
  const auto i = static_cast<std::size_t>(u);
  const double f = u - static_cast<double>(i);
  return (1.0 - f) * y_m_[i] + f * y_m_[i + 1];
}

LateralProfile makeWeave(const WeaveParams& params, double x_begin_m, double x_end_m,
                         double rms_begin_m, double rms_end_m, std::uint64_t seed) {
  const auto n = static_cast<std::size_t>(std::ceil((x_end_m - x_begin_m) / kSpacing_m)) + 1;
  std::mt19937_64 rng(seed);
  const std::vector<double> drift = smoothWander(n, 4.0 * params.correlation_m, rng);
  const std::vector<double> wander = smoothWander(n, params.correlation_m, rng);

  auto rmsOver = [&](const std::vector<double>& v) {
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = x_begin_m + static_cast<double>(i) * kSpacing_m;
      if (x < rms_begin_m || x > rms_end_m) continue;
      sum += v[i] * v[i];
      ++count;
    }
    return count > 0 ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
  };
  // Each part scaled to its share of the variance, then the sum to the RMS.
  const double drift_rms = rmsOver(drift);
  const double wander_rms = rmsOver(wander);
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) {
    y[i] = std::sqrt(params.drift_fraction) * drift[i] / std::max(drift_rms, 1e-12) +
           std::sqrt(1.0 - params.drift_fraction) * wander[i] / std::max(wander_rms, 1e-12);
  }
  const double total_rms = rmsOver(y);
  for (double& v : y) v *= params.rms_m / std::max(total_rms, 1e-12);
  return LateralProfile(x_begin_m, kSpacing_m, std::move(y));
}

}  // namespace rowsim::driver
