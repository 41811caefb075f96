#include "sim/metrics/frequency_response.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "synthetic_signals.hpp"

namespace rowsim::metrics {
namespace {

using test::kPi;

constexpr double kCrankAmplitude_m = 0.075;  // +-75 mm: 150 mm full amplitude (6.2.2.1)
// Table 6.1's crank frequencies [Hz].
const std::vector<double> kThesisFrequencies_hz{0.025, 0.033, 0.040, 0.050, 0.060, 0.080,
                                                0.100, 0.170, 0.200, 0.250, 0.330};

struct CrankRun {
  std::vector<double> t_s, target_y_m, implement_y_m;
};

// The crank target A sin(2 pi f t) and an implement given as a function of
// time, over one settle cycle and three analysed ones (plus half a second,
// so that the last cycle is whole despite rounding the duration to samples).
CrankRun crankRun(double frequency_hz, double rate_hz,
                  const std::function<double(double)>& implement_y_m) {
  CrankRun run;
  run.t_s = test::uniformTimes(rate_hz, 4.0 / frequency_hz + 0.5);
  run.target_y_m = test::sampled(run.t_s, [&](double t) {
    return kCrankAmplitude_m * std::sin(2.0 * kPi * frequency_hz * t);
  });
  run.implement_y_m = test::sampled(run.t_s, implement_y_m);
  return run;
}

CrankMetrics analyse(const CrankRun& run, double frequency_hz) {
  return analyseCrank(run.t_s, run.target_y_m, run.implement_y_m, frequency_hz);
}

// Exact sines inside the fitted model: only rounding remains.
constexpr double kExactGain_db = 1e-8;
constexpr double kExactPhase_deg = 1e-6;

TEST(AnalyseCrank, APureDelayHasUnitGainAndAPhaseOf360FTimesTheDelay) {
  // About the controller delay plus dead time of figure 6.6.
  constexpr double kDelay_s = 0.29;
  for (const double f : kThesisFrequencies_hz) {
    const CrankRun run = crankRun(f, 100.0, [&](double t) {
      return kCrankAmplitude_m * std::sin(2.0 * kPi * f * (t - kDelay_s));
    });
    const CrankMetrics m = analyse(run, f);
    EXPECT_NEAR(m.gain_db, 0.0, kExactGain_db) << f << " Hz";
    EXPECT_NEAR(m.phase_lag_deg, 360.0 * f * kDelay_s, kExactPhase_deg) << f << " Hz";
    EXPECT_NEAR(m.target_full_amplitude_mm, 150.0, 1e-6) << f << " Hz";
    EXPECT_NEAR(m.implement_full_amplitude_mm, 150.0, 1e-6) << f << " Hz";
    EXPECT_EQ(m.cycles_used, 3) << f << " Hz";
    EXPECT_DOUBLE_EQ(m.frequency_hz, f);
    // A smooth follower still dwells at its reversals when they are slow: a
    // +-75 mm sine stays below 5 mm/s for 0.34 s at 0.1 Hz (a stair), but
    // only 0.12 s at 0.17 Hz (none).
    const int expected_stops_per_cycle = f <= 0.1 ? 2 : 0;
    EXPECT_EQ(m.stair_count, 3 * expected_stops_per_cycle) << f << " Hz";
    EXPECT_DOUBLE_EQ(m.stairs_per_cycle, expected_stops_per_cycle);
  }
}

TEST(AnalyseCrank, AFirstOrderLagMatchesItsBodeFormulas) {
  // tau y' + y = A sin(w t) from rest: the steady sine plus a transient
  // A w tau / (1 + (w tau)^2) e^(-t / tau) that the settle cycle skips.
  // After one cycle at most e^(-T / tau) = 0.23 % of it is left (0.33 Hz),
  // and it decays within the three analysed cycles: it moves the fitted
  // amplitude by about 0.002 dB and the phase by about 0.015 deg.
  constexpr double kTransientGain_db = 0.01;
  constexpr double kTransientPhase_deg = 0.05;
  constexpr double kLag_s = 0.5;
  for (const double f : {0.05, 0.2, 0.33}) {
    const double w_tau = 2.0 * kPi * f * kLag_s;
    const CrankRun run = crankRun(f, 100.0, [&](double t) {
      const double w = 2.0 * kPi * f;
      return kCrankAmplitude_m / (1.0 + w_tau * w_tau) *
             (std::sin(w * t) - w_tau * std::cos(w * t) + w_tau * std::exp(-t / kLag_s));
    });
    const CrankMetrics m = analyse(run, f);
    EXPECT_NEAR(m.gain_db, -10.0 * std::log10(1.0 + w_tau * w_tau), kTransientGain_db)
        << f << " Hz";
    EXPECT_NEAR(m.phase_lag_deg, std::atan(w_tau) * 180.0 / kPi, kTransientPhase_deg) << f << " Hz";
  }
}

// A staircase: the sine r A sin(w (t - delay)) sampled every hold_s and held
// (a zero-order hold), each hold an ideal stop. On a grid of `rate_hz` with
// M = hold_s * rate_hz samples a hold, its fundamental has the gain
// r sin(w hold / 2) / (M sin(w dt / 2)) and lags by w (delay + (hold - dt) / 2):
// the held samples are centred (hold - dt) / 2 after each hold's start.
struct Staircase {
  double frequency_hz = 0.05;
  double hold_s = 2.0;  // 10 stairs a cycle
  double ratio = 0.9;
  // Places the held samples at 18 deg + k 36 deg of the sine, so that no two
  // neighbouring holds are equal (that would merge two stairs into one).
  double delay_s = 1.0;
  double rate_hz = 100.0;

  double expectedGainDb() const {
    const double w = 2.0 * kPi * frequency_hz;
    const double dt = 1.0 / rate_hz;
    const double samples_per_hold = hold_s * rate_hz;
    return 20.0 * std::log10(ratio * std::sin(w * hold_s / 2.0) /
                             (samples_per_hold * std::sin(w * dt / 2.0)));
  }
  double expectedPhaseLagDeg() const {
    return 360.0 * frequency_hz * (delay_s + (hold_s - 1.0 / rate_hz) / 2.0);
  }
  CrankRun run() const {
    CrankRun run = crankRun(frequency_hz, rate_hz, [](double) { return 0.0; });
    const auto samples_per_hold = static_cast<std::size_t>(std::llround(hold_s * rate_hz));
    for (std::size_t i = 0; i < run.t_s.size(); ++i) {
      const double hold_start_s = static_cast<double>(i / samples_per_hold) * hold_s;
      run.implement_y_m[i] =
          ratio * kCrankAmplitude_m * std::sin(2.0 * kPi * frequency_hz * (hold_start_s - delay_s));
    }
    return run;
  }
};

TEST(AnalyseCrank, AStaircaseGivesTheGainAndPhaseOfItsFundamentalAndCountsItsStairs) {
  const Staircase stairs;
  const CrankMetrics m = analyse(stairs.run(), stairs.frequency_hz);
  // About -0.99 dB and 36 deg: a plain peak-to-peak reading would instead
  // see the held extremes, 0.9 * sin(90 deg): -0.92 dB.
  EXPECT_NEAR(m.gain_db, stairs.expectedGainDb(), kExactGain_db);
  EXPECT_NEAR(m.phase_lag_deg, stairs.expectedPhaseLagDeg(), kExactPhase_deg);
  EXPECT_EQ(m.stair_count, 30);
  EXPECT_DOUBLE_EQ(m.stairs_per_cycle, 10.0);
}

TEST(AnalyseCrank, IsNotFooledByNoiseOnAStaircase) {
  // 0.3 mm noise and 0.1 mm quantisation at 1 kHz over 60000 samples: the
  // fitted amplitude scatters by 0.3 mm * sqrt(2 / 60000) = 0.002 mm
  // (2e-4 dB), the phase by 3e-5 rad; the speed estimate by 1 mm/s, a fifth
  // of the 5 mm/s stop speed, so no stair splits or vanishes.
  constexpr double kNoisyGain_db = 0.005;
  constexpr double kNoisyPhase_deg = 0.02;
  Staircase stairs;
  stairs.rate_hz = 1000.0;
  CrankRun run = stairs.run();
  run.implement_y_m = test::quantised(test::withNoise(run.implement_y_m, 0.0003, 3), 0.0001);
  const CrankMetrics m = analyse(run, stairs.frequency_hz);
  EXPECT_NEAR(m.gain_db, stairs.expectedGainDb(), kNoisyGain_db);
  EXPECT_NEAR(m.phase_lag_deg, stairs.expectedPhaseLagDeg(), kNoisyPhase_deg);
  EXPECT_EQ(m.stair_count, 30);
}

TEST(AnalyseCrank, FindsNoStairsInANoisySmoothFollowerAt033Hz) {
  // Same noise; 9000 samples: 0.3 mm * sqrt(2 / 9000) = 0.0045 mm, 5e-4 dB.
  constexpr double kNoisyGain_db = 0.005;
  constexpr double kNoisyPhase_deg = 0.02;
  constexpr double kF_hz = 0.33;
  constexpr double kDelay_s = 0.29;
  CrankRun run = crankRun(kF_hz, 1000.0, [&](double t) {
    return kCrankAmplitude_m * std::sin(2.0 * kPi * kF_hz * (t - kDelay_s));
  });
  run.implement_y_m = test::quantised(test::withNoise(run.implement_y_m, 0.0003, 5), 0.0001);
  const CrankMetrics m = analyse(run, kF_hz);
  EXPECT_NEAR(m.gain_db, 0.0, kNoisyGain_db);
  EXPECT_NEAR(m.phase_lag_deg, 360.0 * kF_hz * kDelay_s, kNoisyPhase_deg);
  EXPECT_EQ(m.stair_count, 0);
}

TEST(AnalyseCrank, WrapsThePhaseLagIntoMinus180To180) {
  constexpr double kF_hz = 0.1;
  const auto delayed = [&](double delay_s) {
    return crankRun(kF_hz, 100.0, [=](double t) {
      return kCrankAmplitude_m * std::sin(2.0 * kPi * kF_hz * (t - delay_s));
    });
  };
  // A lead of 0.5 s is -18 deg, not 342; a lag of 5.5 s (198 deg) is -162.
  EXPECT_NEAR(analyse(delayed(-0.5), kF_hz).phase_lag_deg, -18.0, kExactPhase_deg);
  EXPECT_NEAR(analyse(delayed(5.5), kF_hz).phase_lag_deg, -162.0, kExactPhase_deg);
}

TEST(AnalyseCrank, UsesOnlyWholeCyclesAfterTheSettleCycles) {
  constexpr double kF_hz = 0.2;
  CrankRun run = crankRun(
      kF_hz, 100.0, [](double t) { return kCrankAmplitude_m * std::sin(2.0 * kPi * kF_hz * t); });
  CrankCriteria two_settle_cycles;
  two_settle_cycles.settle_cycles = 2.0;
  const CrankMetrics m =
      analyseCrank(run.t_s, run.target_y_m, run.implement_y_m, kF_hz, two_settle_cycles);
  EXPECT_EQ(m.cycles_used, 2);  // 4 cycles and 0.5 s: 2 whole ones after 2 settle cycles
}

TEST(AnalyseCrank, RejectsRunsShorterThanACycleAfterTheTransient) {
  constexpr double kF_hz = 0.1;
  const std::vector<double> t = test::uniformTimes(100.0, 19.0);
  const std::vector<double> y =
      test::sampled(t, [](double s) { return std::sin(2.0 * kPi * 0.1 * s); });
  EXPECT_THROW(analyseCrank(t, y, y, kF_hz), std::invalid_argument);
}

TEST(AnalyseCrank, RejectsATargetThatDoesNotMoveAndMalformedInput) {
  constexpr double kF_hz = 0.2;
  const std::vector<double> t = test::uniformTimes(100.0, 30.0);
  const std::vector<double> still(t.size(), 0.0);
  const std::vector<double> moving =
      test::sampled(t, [](double s) { return std::sin(2.0 * kPi * 0.2 * s); });
  EXPECT_THROW(analyseCrank(t, still, moving, kF_hz), std::invalid_argument);
  EXPECT_THROW(analyseCrank(t, moving, moving, 0.0), std::invalid_argument);
  EXPECT_THROW(analyseCrank(t, moving, std::vector<double>(3, 0.0), kF_hz), std::invalid_argument);
  CrankCriteria bad;
  bad.stop_speed_m_s = -1.0;
  EXPECT_THROW(analyseCrank(t, moving, moving, kF_hz, bad), std::invalid_argument);
}

}  // namespace
}  // namespace rowsim::metrics
