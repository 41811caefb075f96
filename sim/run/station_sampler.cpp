#include "sim/run/station_sampler.hpp"

#include <cmath>

namespace rowsim::run {

StationSampler::StationSampler(double start_x_m, double length_m, double spacing_m)
    : start_x_m_(start_x_m),
      spacing_m_(spacing_m),
      // The small allowance keeps a length that is a whole number of
      // spacings (20 m / 0.2 m) from losing its last station to rounding.
      count_(static_cast<std::size_t>(std::floor(length_m / spacing_m + 1e-9)) + 1) {}

void StationSampler::add(double x_m, double t_s, double tractor_offset_m,
                         double implement_offset_m) {
  while (previous_ && next_ < count_) {
    // Each station's position is computed from its index: no drift.
    const double xs = start_x_m_ + static_cast<double>(next_) * spacing_m_;
    if (xs > x_m) break;
    const double span = x_m - previous_->x_m;
    const double f = span > 0 ? (xs - previous_->x_m) / span : 1.0;
    stations_.push_back(
        {xs - start_x_m_, previous_->t_s + f * (t_s - previous_->t_s),
         previous_->tractor_m + f * (tractor_offset_m - previous_->tractor_m),
         previous_->implement_m + f * (implement_offset_m - previous_->implement_m)});
    ++next_;
  }
  previous_ = Sample{x_m, t_s, tractor_offset_m, implement_offset_m};
}

}  // namespace rowsim::run
