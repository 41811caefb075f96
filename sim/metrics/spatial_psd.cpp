#include "sim/metrics/spatial_psd.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/FFT>

namespace rowsim::metrics {
namespace {

constexpr double kPi = 3.14159265358979323846;

// y at x_0, x_0 + spacing, ... up to the last x, linear between samples.
std::vector<double> resampled(const std::vector<double>& x, const std::vector<double>& y,
                              double spacing) {
  std::vector<double> out;
  std::size_t j = 0;
  for (double xs = x.front(); xs <= x.back(); xs = x.front() + spacing * out.size()) {
    while (j + 2 < x.size() && x[j + 1] < xs) ++j;
    const double span = x[j + 1] - x[j];
    const double f = span > 0 ? std::clamp((xs - x[j]) / span, 0.0, 1.0) : 0.0;
    out.push_back(y[j] + f * (y[j + 1] - y[j]));
  }
  return out;
}

}  // namespace

SpatialPsd welchPsd(const std::vector<double>& x_m, const std::vector<double>& y_m,
                    const WelchSettings& settings) {
  if (x_m.size() != y_m.size() || x_m.size() < 2) {
    throw std::invalid_argument("welchPsd: needs x and y of one length, at least 2");
  }
  const std::vector<double> samples = resampled(x_m, y_m, settings.spacing_m);
  const auto n = static_cast<std::size_t>(std::lround(settings.segment_m / settings.spacing_m));
  if (n < 8 || samples.size() < n) {
    throw std::invalid_argument("welchPsd: the series (" + std::to_string(samples.size()) +
                                " samples) is shorter than one segment (" + std::to_string(n) +
                                ")");
  }
  std::vector<double> window(n);
  double window_power = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(i) / static_cast<double>(n));
    window_power += window[i] * window[i];
  }
  const std::size_t bins = n / 2 + 1;
  SpatialPsd psd;
  psd.resolution_cpm = 1.0 / (static_cast<double>(n) * settings.spacing_m);
  psd.density_m2_cpm.assign(bins, 0.0);
  Eigen::FFT<double> fft;
  std::vector<double> segment(n);
  std::vector<std::complex<double>> spectrum;
  // No mean is removed: an offset from the line is part of what the
  // implement must cancel; it and whatever varies slower than a segment
  // (the driver's drift) lands in the lowest two bins.
  for (std::size_t start = 0; start + n <= samples.size(); start += n / 2) {
    for (std::size_t i = 0; i < n; ++i) segment[i] = samples[start + i] * window[i];
    fft.fwd(spectrum, segment);
    for (std::size_t k = 0; k < bins; ++k) {
      // One-sided: every bin but 0 and Nyquist holds its negative twin too.
      const double one_sided = k == 0 || 2 * k == n ? 1.0 : 2.0;
      psd.density_m2_cpm[k] +=
          one_sided * std::norm(spectrum[k]) * settings.spacing_m / window_power;
    }
    ++psd.segments;
  }
  for (std::size_t k = 0; k < bins; ++k) {
    psd.density_m2_cpm[k] /= static_cast<double>(psd.segments);
    psd.frequency_cpm.push_back(static_cast<double>(k) * psd.resolution_cpm);
  }
  return psd;
}

double bandVariance(const SpatialPsd& psd, double from_cpm, double to_cpm) {
  double sum = 0.0;
  for (std::size_t k = 0; k < psd.frequency_cpm.size(); ++k) {
    if (psd.frequency_cpm[k] >= from_cpm && psd.frequency_cpm[k] < to_cpm) {
      sum += psd.density_m2_cpm[k];
    }
  }
  return sum * psd.resolution_cpm;
}

}  // namespace rowsim::metrics
