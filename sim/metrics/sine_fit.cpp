#include "sim/metrics/sine_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/core/units.hpp"
#include "sim/metrics/input_checks.hpp"

namespace rowsim::metrics {

SineFit fitSine(const std::vector<double>& t_s, const std::vector<double>& y, double frequency_hz,
                double t_begin_s, double t_end_s) {
  const std::string where = "rowsim::metrics::fitSine";
  detail::requireSameSize(where, "t_s", t_s, "y", y);
  detail::requireFinite(where, "t_s", t_s);
  detail::requireFinite(where, "y", y);
  detail::requireStrictlyAscending(where, "t_s", t_s);
  detail::requirePositive(where, "frequency_hz", frequency_hz);
  detail::requireFinite(where, "t_begin_s", t_begin_s);
  detail::requireFinite(where, "t_end_s", t_end_s);

  const auto first =
      static_cast<std::size_t>(std::lower_bound(t_s.begin(), t_s.end(), t_begin_s) - t_s.begin());
  const auto end =
      static_cast<std::size_t>(std::lower_bound(t_s.begin(), t_s.end(), t_end_s) - t_s.begin());
  constexpr std::size_t kMinSamples = 4;  // three unknowns and a residual
  if (end < first + kMinSamples) {
    throw std::invalid_argument(where + ": fewer than 4 samples in [" + std::to_string(t_begin_s) +
                                ", " + std::to_string(t_end_s) + ") s");
  }

  const double omega = 2.0 * kPi * frequency_hz;
  const Eigen::Index n = static_cast<Eigen::Index>(end - first);
  Eigen::MatrixXd design(n, 3);
  Eigen::VectorXd observed(n);
  for (Eigen::Index row = 0; row < n; ++row) {
    const std::size_t i = first + static_cast<std::size_t>(row);
    design(row, 0) = 1.0;
    design(row, 1) = std::sin(omega * t_s[i]);
    design(row, 2) = std::cos(omega * t_s[i]);
    observed(row) = y[i];
  }
  // A QR with column pivoting reports a rank below 3 when the window covers
  // so little of a cycle that sine, cosine and offset cannot be told apart.
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  constexpr double kRankThreshold = 1e-9;  // relative to the largest pivot
  qr.setThreshold(kRankThreshold);
  if (qr.rank() < 3) {
    throw std::invalid_argument(where + ": the samples in the window do not determine a sine at " +
                                std::to_string(frequency_hz) + " Hz (window too short)");
  }
  const Eigen::Vector3d coefficients = qr.solve(observed);
  const double residual_rms =
      std::sqrt((design * coefficients - observed).squaredNorm() / static_cast<double>(n));
  // a sin + b cos = A sin(wt + phase) with A cos(phase) = a, A sin(phase) = b.
  const double a = coefficients(1);
  const double b = coefficients(2);
  return SineFit{coefficients(0), std::hypot(a, b), std::atan2(b, a), residual_rms};
}

}  // namespace rowsim::metrics
