#include "synthetic_scan.h"

#include <cmath>
#include <stdexcept>

namespace rowguide::testing {
namespace {

// Beam marching step (m): finer than any feature of the test surfaces (the
// narrowest, a weed, is 30 mm wide), then refined by bisection.
constexpr double kMarchStep_m = 1e-3;
constexpr int kBisections = 40;  // 1 mm / 2^40: far below a nanometre

// Distance along the beam at world angle theta from a mirror at height_m to
// the first surface hit, or a negative value when there is none.
double first_hit_m(const Surface& surface, double height_m, double theta_rad) {
  const double down = std::cos(theta_rad);
  const double across = std::sin(theta_rad);
  // Height of the beam above the surface at distance l.
  const auto clearance_m = [&](double l) { return height_m - l * down - surface(l * across); };
  double near_m = (height_m - kMaxSurfaceHeight_m) / down;
  if (clearance_m(near_m) <= 0.0) throw std::logic_error("test surface above kMaxSurfaceHeight_m");
  const double far_m = (height_m - kMinSurfaceHeight_m) / down;
  for (double l = near_m + kMarchStep_m; l <= far_m; l += kMarchStep_m) {
    if (clearance_m(l) > 0.0) {
      near_m = l;
      continue;
    }
    double hit_m = l;
    for (int i = 0; i < kBisections; ++i) {
      const double middle = 0.5 * (near_m + hit_m);
      (clearance_m(middle) > 0.0 ? near_m : hit_m) = middle;
    }
    return hit_m;
  }
  return -1.0;
}

}  // namespace

std::vector<Sample> scan_surface(const Surface& surface, const ScannerSetup& setup) {
  std::vector<Sample> samples(static_cast<std::size_t>(setup.sample_count));
  const double steps = static_cast<double>(setup.sample_count - 1);
  for (int i = 0; i < setup.sample_count; ++i) {
    const double fraction = static_cast<double>(i) / steps;
    Sample& sample = samples[static_cast<std::size_t>(i)];
    sample.t_s = setup.face_start_s + fraction * setup.face_duration_s;
    sample.angle_rad = -setup.half_sweep_rad + 2.0 * setup.half_sweep_rad * fraction;
    const double range_m = first_hit_m(surface, setup.height_m, sample.angle_rad + setup.roll_rad);
    sample.valid = range_m >= setup.range_min_m && range_m <= setup.range_max_m;
    sample.range_m = sample.valid ? range_m : kInvalidRange_m;
  }
  return samples;
}

double largest_sample_spacing_m(const ScannerSetup& setup) {
  const double step_rad = 2.0 * setup.half_sweep_rad / (setup.sample_count - 1);
  const double edge_rad = setup.half_sweep_rad + std::abs(setup.roll_rad);
  return setup.height_m * step_rad / (std::cos(edge_rad) * std::cos(edge_rad));
}

void add_range_noise(std::vector<Sample>* samples, double rms_m, std::mt19937* random) {
  std::normal_distribution<double> noise_m(0.0, rms_m);
  for (Sample& sample : *samples) {
    if (sample.valid) sample.range_m += noise_m(*random);
  }
}

void drop_samples(std::vector<Sample>* samples, std::size_t first, std::size_t last) {
  for (std::size_t i = first; i <= last; ++i) {
    (*samples)[i].valid = false;
    (*samples)[i].range_m = kInvalidRange_m;
  }
}

std::size_t sample_nearest(const std::vector<Sample>& samples, double y_m,
                           const ScannerSetup& setup) {
  std::size_t nearest = 0;
  double nearest_distance_m = INFINITY;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double distance_m =
        std::abs(setup.height_m * std::tan(samples[i].angle_rad + setup.roll_rad) - y_m);
    if (distance_m < nearest_distance_m) {
      nearest = i;
      nearest_distance_m = distance_m;
    }
  }
  return nearest;
}

Surface flat_soil() {
  return [](double) { return 0.0; };
}

Surface tilted_soil(double slope) {
  return [slope](double y_m) { return slope * y_m; };
}

Surface rough_soil(double rms_m, std::uint32_t seed) {
  constexpr int kWaves = 24;
  constexpr double kShortest_m = 0.015;
  constexpr double kLongest_m = 0.3;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> wavenumber_per_m(kWaves);
  std::vector<double> phase_rad(kWaves);
  for (int i = 0; i < kWaves; ++i) {
    // Log-uniform wavelengths: clods and furrow-scale waves alike.
    const double wavelength_m = kShortest_m * std::pow(kLongest_m / kShortest_m, unit(random));
    wavenumber_per_m[static_cast<std::size_t>(i)] = 2.0 * kPi / wavelength_m;
    phase_rad[static_cast<std::size_t>(i)] = 2.0 * kPi * unit(random);
  }
  // kWaves sinusoids of amplitude a have an RMS of a * sqrt(kWaves / 2).
  const double amplitude_m = rms_m / std::sqrt(kWaves / 2.0);
  return [=](double y_m) {
    double z_m = 0.0;
    for (int i = 0; i < kWaves; ++i) {
      const auto k = static_cast<std::size_t>(i);
      z_m += amplitude_m * std::sin(wavenumber_per_m[k] * y_m + phase_rad[k]);
    }
    return z_m;
  };
}

Surface with_groove(Surface soil, double centre_y_m, double width_m, double depth_m) {
  return [=](double y_m) {
    const double half_width_m = 0.5 * width_m;
    const double from_centre_m = std::abs(y_m - centre_y_m);
    const double cut_m =
        from_centre_m < half_width_m ? depth_m * (1.0 - from_centre_m / half_width_m) : 0.0;
    return soil(y_m) - cut_m;
  };
}

Surface with_canopy(Surface soil, double centre_y_m, double width_m, double height_m) {
  return [=](double y_m) {
    const double u = (y_m - centre_y_m) / (0.5 * width_m);
    const double canopy_m = std::abs(u) < 1.0 ? height_m * std::sqrt(1.0 - u * u) : 0.0;
    return soil(y_m) + canopy_m;
  };
}

}  // namespace rowguide::testing
