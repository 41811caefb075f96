// Basic operations on sampled time series and on result sets: resampling onto
// a common axis, the thesis's error statistics, and the spread of a metric
// across seeds. Pure functions; units pass through unchanged.
#pragma once

#include <cstddef>
#include <vector>

namespace rowsim::metrics {

// Linear interpolation of the samples (x, y) at each x_query. x must be
// strictly ascending with at least two samples, and every query must lie
// within [x.front(), x.back()]: extrapolation would invent data, so it throws
// std::invalid_argument instead. Queries need not be sorted.
std::vector<double> interpolateAt(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& x_query);

// Stations along the travel direction [m]: start_m, start_m + spacing_m, ...,
// up to end_m. Each is computed as start_m + i * spacing_m, so a long grid
// does not drift by accumulated rounding, and end_m itself is included when
// it is a whole number of spacings away (to a relative 1e-9 of a spacing).
// Throws if spacing_m <= 0 or end_m < start_m.
std::vector<double> stationGrid(double start_m, double end_m, double spacing_m);

// Statistics of an error series, in the unit of the input (e.g. m).
struct ErrorStats {
  double rms;         // root mean square about zero (thesis tables 6.3/6.4), not about the mean
  double max_abs;     // largest |e|
  double mean;        // arithmetic mean (the bias)
  double min;         // most negative value (for a lateral error: furthest right)
  double max;         // most positive value (furthest left)
  std::size_t count;  // number of samples
};
// Throws on an empty or non-finite series.
ErrorStats errorStats(const std::vector<double>& e);

// Spread of one metric across repeated runs (e.g. seeds), in the metric's unit.
struct Spread {
  double mean;
  double stddev;  // sample standard deviation (divides by count - 1); 0 for a single value
  double min;
  double max;
  std::size_t count;
};
// Throws on an empty or non-finite set.
Spread spread(const std::vector<double>& values);

}  // namespace rowsim::metrics
