// Synthetic signals with known answers for the metrics tests. Times are
// built from an integer sample index (t = i / rate) so that sample instants
// that should coincide with an event do so exactly.
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <random>
#include <vector>

namespace rowsim::metrics::test {

constexpr double kPi = 3.14159265358979323846;

// Sample times [s] from 0 over duration_s at rate_hz (both ends included).
inline std::vector<double> uniformTimes(double rate_hz, double duration_s) {
  const auto count = static_cast<std::size_t>(std::llround(duration_s * rate_hz)) + 1;
  std::vector<double> t(count);
  for (std::size_t i = 0; i < count; ++i) t[i] = static_cast<double>(i) / rate_hz;
  return t;
}

inline std::vector<double> sampled(const std::vector<double>& t_s,
                                   const std::function<double(double)>& f) {
  std::vector<double> y(t_s.size());
  for (std::size_t i = 0; i < t_s.size(); ++i) y[i] = f(t_s[i]);
  return y;
}

// Rounds every value to a multiple of step, as an A/D converter or a
// fixed-point log does.
inline std::vector<double> quantised(std::vector<double> y, double step) {
  for (double& value : y) value = step * std::round(value / step);
  return y;
}

// Adds zero-mean Gaussian noise from a fixed seed: the same every run.
inline std::vector<double> withNoise(std::vector<double> y, double sigma, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (double& value : y) value += noise(generator);
  return y;
}

}  // namespace rowsim::metrics::test
