#pragma once
// The path a person means to drive: the row line plus the weave of a human
// driver. A sum of a slow drift and a faster wander, each a smoothed
// Gauss-Markov process along the travel distance (people weave per metre
// driven, not per second: the thesis characterised the weave by a PSD per
// unit travel distance), scaled so that its RMS about the nominal line over
// the measured run is exactly the given value.

#include <cstdint>
#include <vector>

namespace rowsim::driver {

struct WeaveParams {
  double rms_m = 0.05;         // RMS about the nominal line over [x_begin, x_end] [m]
  double correlation_m = 4.0;  // correlation length of the wander along travel [m]
  double drift_fraction =
      0.5;  // share of the variance in the slow drift (4x longer correlation) [-]
};

// A lateral offset tabulated along the travel distance (x, world) [m].
class LateralProfile {
 public:
  LateralProfile(double x0_m, double spacing_m, std::vector<double> y_m);
  double y_m(double x_m) const;  // linear interpolation, held constant beyond the ends
  double x0_m() const { return x0_m_; }
  double spacing_m() const { return spacing_m_; }
  const std::vector<double>& values() const { return y_m_; }

 private:
  double x0_m_;
  double spacing_m_;
  std::vector<double> y_m_;
};

// A seeded weave over [x_begin_m, x_end_m], RMS normalised over
// [rms_begin_m, rms_end_m] (the measured run).
LateralProfile makeWeave(const WeaveParams& params, double x_begin_m, double x_end_m,
                         double rms_begin_m, double rms_end_m, std::uint64_t seed);

}  // namespace rowsim::driver
