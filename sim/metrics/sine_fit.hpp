// Least-squares fit of a sine of known frequency: the fundamental of a
// periodic response, unaffected by the harmonics of a staircase when the
// window spans whole cycles.
#pragma once

#include <vector>

namespace rowsim::metrics {

// y(t) ≈ offset + amplitude * sin(2*pi*f*t + phase_rad), t in s.
struct SineFit {
  double offset;        // in the unit of y (m for a position)
  double amplitude;     // half the peak-to-peak of the fitted sine, >= 0, unit of y
  double phase_rad;     // phase at t = 0 [rad], in [-pi, pi]
  double rms_residual;  // RMS of y minus the fitted sine over the window, unit of y
};

// Fits offset + a*sin(w t) + b*cos(w t) (linear least squares) to the
// samples with t_s in [t_begin_s, t_end_s). The window is half-open so that
// a window of k whole periods on a uniform grid holds the same number of
// samples in every cycle and weighs every phase alike (then the fit is the
// discrete Fourier coefficient and ignores the harmonics exactly), and so
// that back-to-back windows share no sample. t_s strictly ascending and the
// same size as y. Throws std::invalid_argument on bad input, or when the
// samples in the window are too few (under 4) or too close together in
// phase to determine a sine.
SineFit fitSine(const std::vector<double>& t_s, const std::vector<double>& y, double frequency_hz,
                double t_begin_s, double t_end_s);

}  // namespace rowsim::metrics
