#pragma once
// Random draws built directly on std::mt19937_64 output. The std::
// distributions' algorithms differ between standard libraries; these depend
// only on the engine (fully specified) and on the math library's sqrt, log
// and exp, so a seed gives the same field wherever those agree. The plant
// generators draw through these; the terrain's noise is counter-based
// (gaussian_random_field.cpp), one hash per sample.

#include <cmath>
#include <cstdint>
#include <random>

#include "sim/core/seeds.hpp"

namespace rowsim::field {

// Seed of an independent random stream derived from a generator's seed
// (sim/core/seeds.hpp). Separate streams keep, for example, the crop plants
// unchanged when only the weed density changes.
inline std::uint64_t substreamSeed(std::uint64_t seed, std::uint64_t stream) {
  return mixSeed(seed, stream);
}

// Uniform on [0, 1) with 53 random bits.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Standard normal draws by Marsaglia's polar method (Box-Muller without the
// sine and cosine): a point uniform in the unit disc gives two independent
// normals; the second is kept for the next call.
class StandardNormal {
 public:
  double operator()(std::mt19937_64& rng) {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u = 0.0, v = 0.0, s = 0.0;
    do {
      u = 2.0 * uniform01(rng) - 1.0;
      v = 2.0 * uniform01(rng) - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);  // keep points inside the disc, away from the log's pole
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * factor;
    has_spare_ = true;
    return u * factor;
  }

 private:
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// Log-normal factor with mean 1 and relative standard deviation close to
// `relative_sd` (exactly sqrt(exp(relative_sd^2) - 1)); always positive, so a
// size drawn with it never turns negative however large the variation.
inline double meanOneLogNormal(std::mt19937_64& rng, StandardNormal& normal, double relative_sd) {
  return std::exp(relative_sd * normal(rng) - 0.5 * relative_sd * relative_sd);
}

}  // namespace rowsim::field
