// Indoor frequency response (thesis table 6.1, figures 6.7-6.30): a crank
// moves the V-model target sinusoidally, full amplitude 150 mm; the
// implement follows, smoothly at high frequency, as a staircase of stops at
// 0.1 Hz and below (the error falls inside the dead band and the valve
// closes).
#pragma once

#include <vector>

namespace rowsim::metrics {

// How a crank run is analysed; every field must be positive.
struct CrankCriteria {
  // Whole drive cycles skipped at the start of the trace before analysis:
  // the start-up transient (the implement catching the target from rest)
  // [cycles]. Afterwards as many whole cycles as the trace holds are used.
  double settle_cycles = 1.0;
  // Window of the least-squares speed estimate used to find stops [s]
  // (see centredSpeed). Its noise is about sigma * sqrt(12 / n) / window for
  // n samples with noise sigma in the window: 1 mm/s for 0.3 mm at 1 kHz.
  // Widen it for noisier or sparser logs.
  double speed_window_s = 0.1;
  // |speed| below this is "stopped" [m/s]: far below the cylinder's speed
  // while the valve is open (60-100 mm/s in table 6.2).
  double stop_speed_m_s = 0.005;
  // Shortest stop that counts as a stair [s]. A stair lasts at least the
  // controller delay plus dead time (about 0.3 s, figure 6.6), because the
  // valve reopens no sooner; a smooth reversal at 0.17 Hz with +-75 mm
  // spends only 0.12 s below 5 mm/s, so it is not counted.
  double stop_min_duration_s = 0.2;
};

// Amplitudes are those of the fitted fundamentals, peak to peak ("full
// amplitude": 150 mm for the thesis's crank). An implement that stands
// still gives a very negative gain (down to -inf) and a meaningless phase.
struct CrankMetrics {
  double frequency_hz;                 // drive frequency [Hz]
  double gain_db;                      // 20 log10(implement / target full amplitude) [dB]
  double phase_lag_deg;                // implement behind target [deg], in [-180, 180); + = lag
  double target_full_amplitude_mm;     // peak-to-peak of the target's fundamental [mm]
  double implement_full_amplitude_mm;  // peak-to-peak of the implement's fundamental [mm]
  int cycles_used;                     // whole cycles analysed
  int stair_count;                     // stops found in the analysed cycles
  double stairs_per_cycle;             // stair_count / cycles_used
};

// Analyses a crank run at the drive frequency frequency_hz.
//
// The analysed window starts settle_cycles periods after the first sample
// and spans the largest whole number of periods that the trace still holds.
// Gain and phase come from least-squares sines at the drive frequency
// (fitSine) over that window, so they describe the fundamental: the
// harmonics of a staircase average out over whole cycles. The phase lag is
// wrapped into [-180, 180): this plant (a type-1 loop with about 0.3 s of
// delay) lags well under 180 degrees up to 0.33 Hz, and a negative value
// then says plainly that the implement leads instead of showing as 359 deg.
//
// A stair is a dwell of the implement (findDwells on its centred speed,
// merging gaps shorter than half the speed window) of at least
// stop_min_duration_s whose midpoint lies in the analysed window. Stops at
// the reversals count too: a smooth follower that dwells at each reversal
// gives 2 per cycle, a staircase more.
//
// Throws std::invalid_argument on malformed series, on a target that does
// not move, or when less than one whole cycle remains after the transient.
CrankMetrics analyseCrank(const std::vector<double>& t_s, const std::vector<double>& target_y_m,
                          const std::vector<double>& implement_y_m, double frequency_hz,
                          const CrankCriteria& criteria = CrankCriteria{});

}  // namespace rowsim::metrics
