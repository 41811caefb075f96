// Straight-line fits to a sampled position, the building block for robust
// speeds and for the start and end of a motion. A least-squares slope over
// a window averages quantisation and noise away, where a difference of two
// neighbouring samples would amplify them by 1/dt.
#pragma once

#include <vector>

namespace rowsim::metrics {

// y(t) = value_at_ref + slope_per_s * (t - t_ref_s). The line is centred on
// t_ref_s (the mean time of the fitted samples) so that large absolute times
// cost no precision. Units: t in s, value in the unit of the fitted samples
// (m for a position), slope in that unit per second.
struct Line {
  double t_ref_s;
  double value_at_ref;
  double slope_per_s;

  double valueAt(double t_s) const;
  // The time at which the line reaches `value`. Only meaningful when the
  // slope is non-zero; the callers check that first.
  double timeAt(double value) const;
};

// Least-squares line through the samples with t_s in [t_begin_s, t_end_s].
// t_s must be strictly ascending and the same size as y; throws
// std::invalid_argument if fewer than two samples lie in the window.
Line fitLine(const std::vector<double>& t_s, const std::vector<double>& y, double t_begin_s,
             double t_end_s);

// Speed at every sample [unit of y per s]: the slope of the least-squares
// line through the samples within +-window_s/2 of it (fewer at the ends of
// the series; always at least the neighbouring samples, so a window shorter
// than the sample interval degrades to a central difference). For noise of
// standard deviation sigma on n samples spread over window_s the slope's
// standard deviation is about sigma * sqrt(12 / n) / window_s.
std::vector<double> centredSpeed(const std::vector<double>& t_s, const std::vector<double>& y,
                                 double window_s);

}  // namespace rowsim::metrics
