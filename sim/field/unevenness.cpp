#include "sim/field/unevenness.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/field/random_draws.hpp"

namespace rowsim::field {
namespace {

constexpr double kReferenceFrequency_cycles_m = 0.1;  // ISO 8608's n0 [cycle/m]
constexpr double kTwoPi = 6.283185307179586;

void require(bool ok, const char* field, const char* expected) {
  if (!ok) {
    throw std::invalid_argument(std::string("UnevennessSpec.") + field + ": expected " + expected);
  }
}

struct PlaneWave {
  double amplitude_m;
  double kx_rad_m;  // wavenumber along world x [rad/m]
  double ky_rad_m;  // along world y [rad/m]
  double phase_rad;
};

}  // namespace

double unevennessPsd_m3(UnevennessClass unevenness) {
  switch (unevenness) {
    case UnevennessClass::kNone:
      return 0.0;
    case UnevennessClass::kA:
      return 16e-6;
    case UnevennessClass::kB:
      return 64e-6;
    case UnevennessClass::kC:
      return 256e-6;
    case UnevennessClass::kD:
      return 1024e-6;
    case UnevennessClass::kE:
      return 4096e-6;
  }
  return 0.0;
}

double unevennessVariance_m2(const UnevennessSpec& spec) {
  const double n0 = kReferenceFrequency_cycles_m;
  return spec.psd_m3 * n0 * n0 * (spec.wavelength_max_m - spec.wavelength_min_m);
}

ElevationModel generateUnevenness(const UnevennessSpec& spec, std::uint64_t seed) {
  require(spec.psd_m3 >= 0.0, "psd_m3", ">= 0 m^3");
  require(spec.wavelength_min_m > 0.0, "wavelength_min_m", "> 0 m");
  require(spec.wavelength_max_m > spec.wavelength_min_m, "wavelength_max_m", "> wavelength_min_m");
  require(spec.waves >= 1, "waves", ">= 1");
  require(spec.spacing_m > 0.0 && spec.spacing_m <= 0.2 * spec.wavelength_min_m, "spacing_m",
          "> 0 m and at most a fifth of wavelength_min_m (bilinear within 2 % of the shortest "
          "wave)");
  require(spec.x_max_m > spec.x_min_m, "x_max_m", "> x_min_m");
  require(spec.y_max_m > spec.y_min_m, "y_max_m", "> y_min_m");

  // Frequencies evenly spaced in log n, each at the middle of its share.
  const double n_lo = 1.0 / spec.wavelength_max_m;
  const double n_hi = 1.0 / spec.wavelength_min_m;
  const double log_step = std::log(n_hi / n_lo) / spec.waves;
  std::mt19937_64 rng(seed);
  std::vector<PlaneWave> waves;
  waves.reserve(static_cast<std::size_t>(spec.waves));
  for (int i = 0; i < spec.waves; ++i) {
    const double n = n_lo * std::exp((i + 0.5) * log_step);
    const double dn = n * log_step;
    const double psd =
        spec.psd_m3 * std::pow(n / kReferenceFrequency_cycles_m, -2.0);  // waviness 2
    const double direction_rad = 0.5 * kTwoPi * uniform01(rng);  // a wave and its opposite are one
    const double phase_rad = kTwoPi * uniform01(rng);
    waves.push_back({std::sqrt(2.0 * psd * dn), kTwoPi * n * std::cos(direction_rad),
                     kTwoPi * n * std::sin(direction_rad), phase_rad});
  }

  const int columns =
      static_cast<int>(std::ceil((spec.x_max_m - spec.x_min_m) / spec.spacing_m - 1e-9)) + 1;
  const int rows =
      static_cast<int>(std::ceil((spec.y_max_m - spec.y_min_m) / spec.spacing_m - 1e-9)) + 1;
  // Along a row each wave's phase advances by kx h a column: its cosine is
  // the real part of a phasor turned by that step, one complex product a
  // sample instead of a cosine (a 5 km field holds 250 million samples of
  // waves). The drift over 50 000 columns stays near 1e-11 of a wave's
  // amplitude.
  std::vector<double> row_m(static_cast<std::size_t>(columns));
  std::vector<float> heights_m(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) {
    const double y_m = spec.y_min_m + r * spec.spacing_m;
    std::fill(row_m.begin(), row_m.end(), 0.0);
    for (const PlaneWave& w : waves) {
      const double start_rad = w.kx_rad_m * spec.x_min_m + w.ky_rad_m * y_m + w.phase_rad;
      const double step_rad = w.kx_rad_m * spec.spacing_m;
      const double step_re = std::cos(step_rad);
      const double step_im = std::sin(step_rad);
      double re = w.amplitude_m * std::cos(start_rad);
      double im = w.amplitude_m * std::sin(start_rad);
      for (double& z_m : row_m) {
        z_m += re;
        const double next_re = re * step_re - im * step_im;
        im = re * step_im + im * step_re;
        re = next_re;
      }
    }
    for (int c = 0; c < columns; ++c)
      heights_m[static_cast<std::size_t>(r) * columns + c] =
          static_cast<float>(row_m[static_cast<std::size_t>(c)]);
  }
  PixelPlacement placement;
  placement.column_0 = -spec.x_min_m / spec.spacing_m;
  placement.column_per_x = 1.0 / spec.spacing_m;
  placement.row_0 = -spec.y_min_m / spec.spacing_m;
  placement.row_per_y = 1.0 / spec.spacing_m;
  return ElevationModel(columns, rows, std::move(heights_m), placement);
}

}  // namespace rowsim::field
