#pragma once
// The power spectral density of a lateral deviation per unit of travel
// distance, as the thesis's field survey characterised weaving (chapter 2):
// Welch's method over a series sampled at equal steps of distance.
//
// The series is resampled onto a uniform grid (linear interpolation), cut
// into segments of `segment_m` overlapping by half, and a Hann window
// applied to each; the one-sided periodograms are averaged and scaled so
// that the density integrates to the series' mean square (Parseval, with
// the window's power normalised out). The mean is kept: an offset from the
// line is a deviation to cancel too. It, and what varies slower than a
// segment (a driver's drift over a 20 m run), lands in the lowest two bins
// (the Hann window spreads the zero bin into the next).

#include <cstddef>
#include <vector>

namespace rowsim::metrics {

struct WelchSettings {
  double spacing_m = 0.02;   // resampling step [m]: Nyquist 25 cycles/m
  double segment_m = 10.24;  // segment length [m]: 512 samples, resolution 0.098 cycles/m
};

struct SpatialPsd {
  std::vector<double> frequency_cpm;   // spatial frequency [cycles/m], 0 .. Nyquist
  std::vector<double> density_m2_cpm;  // one-sided PSD of the deviation [m^2 / (cycles/m)]
  std::size_t segments = 0;            // segments averaged [-]
  double resolution_cpm = 0.0;         // bin width [cycles/m]
};

// Welch PSD of y(x) [m] over x [m] (increasing). Throws
// std::invalid_argument when the series is shorter than one segment.
SpatialPsd welchPsd(const std::vector<double>& x_m, const std::vector<double>& y_m,
                    const WelchSettings& settings = {});

// The mean square in [from, to) cycles/m [m^2]: the density summed over
// the bins whose centre lies there, times the bin width.
double bandVariance(const SpatialPsd& psd, double from_cpm, double to_cpm);

}  // namespace rowsim::metrics
