#pragma once
// Stations every fixed distance of travel, as the thesis read positions off
// video stills every 0.2 m: the recorder is fed the travel position and the
// offsets after every physics step and reads each station where the travel
// crosses it, interpolating linearly between the two steps around it.

#include <cstddef>
#include <optional>
#include <vector>

#include "sim/run/records.hpp"

namespace rowsim::run {

class StationSampler {
 public:
  // Stations at start_x_m + i * spacing_m for i = 0 .. floor(length / spacing).
  StationSampler(double start_x_m, double length_m, double spacing_m);

  // Travel position x [m], the time [s] and the two offsets [m] now.
  void add(double x_m, double t_s, double tractor_offset_m, double implement_offset_m);

  bool complete() const { return next_ >= count_; }
  const std::vector<StationRow>& stations() const { return stations_; }

 private:
  struct Sample {
    double x_m, t_s, tractor_m, implement_m;
  };
  double start_x_m_;
  double spacing_m_;
  std::size_t count_;
  std::size_t next_ = 0;
  std::optional<Sample> previous_;
  std::vector<StationRow> stations_;
};

}  // namespace rowsim::run
