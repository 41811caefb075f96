// Bode plot points (thesis figure 6.30) and the -3 dB bandwidth: "the
// highest frequency within -3 dB is 0.25 Hz, with a phase lag of 56 deg".
#pragma once

#include <vector>

namespace rowsim::metrics {

struct BodePoint {
  double frequency_hz;   // drive frequency [Hz], > 0
  double gain_db;        // 20 log10(implement / target full amplitude) [dB]
  double phase_lag_deg;  // implement's lag behind the target [deg]; positive = lag
};

struct Bandwidth {
  // false when even the lowest frequency is below -3 dB; the other fields
  // are then NaN.
  bool found;
  // true when every point is within -3 dB: the crossing lies above the
  // measured range, and bandwidth_3db_hz is only a lower bound (the highest
  // measured frequency).
  bool beyond_measured_range;
  // Where the gain crosses -3 dB after the last in-band point, interpolated
  // linearly in log10(frequency) [Hz].
  double bandwidth_3db_hz;
  // Phase lag at bandwidth_3db_hz, interpolated the same way [deg].
  double phase_lag_deg;
  // The highest measured frequency within -3 dB and its phase lag: the
  // thesis's reading of figure 6.30 (0.25 Hz, 56 deg) [Hz], [deg].
  double highest_in_band_hz;
  double highest_in_band_phase_lag_deg;
};

// The -3 dB bandwidth of a set of points (any order; sorted here). "In
// band" means gain_db >= -3. When the gain dips below -3 dB and recovers,
// the highest in-band point counts. Throws std::invalid_argument on an empty
// set, non-finite values, a frequency <= 0 or two points at one frequency.
Bandwidth bandwidth3dB(std::vector<BodePoint> points);

// Where the gain would reach -3 dB above the measured range: the slope of
// the two highest-frequency points in (log10 f, gain) extended to -3 dB
// [Hz]. Infinity when the gain does not fall there. For a bandwidth that is
// beyond_measured_range; same input rules as bandwidth3dB, and at least two
// points.
double extrapolatedBandwidth3dB(std::vector<BodePoint> points);

}  // namespace rowsim::metrics
