// Tests of sim/driver/driver: the pure-pursuit driver closed around a
// kinematic bicycle model written here (rear-axle reference point, 1.75 m
// wheelbase, 1 m/s, 1 kHz): it settles onto an offset straight path,
// follows a seeded human weave, and respects its steering limits.

#include "sim/driver/driver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "sim/driver/weave.hpp"

namespace rowsim::driver {
namespace {

constexpr double kDt_s = 0.001;        // 1 kHz, the simulator's physics rate
constexpr double kSpeed_m_s = 1.0;     // travel speed of the thesis's middle runs
constexpr double kWheelbase_m = 1.75;  // Kubota ZL1-33

DriverParams tractorDriver() {
  DriverParams p;
  p.lookahead_m = 2.5;
  p.reaction_time_s = 0.3;
  p.wheelbase_m = kWheelbase_m;
  p.max_steer_rad = 0.61;
  p.steer_rate_rad_s = 0.70;
  return p;
}

// Kinematic bicycle, rear-axle reference: the rear axle moves along the
// heading; the heading turns at v tan(steer) / wheelbase.
struct Bicycle {
  double x_m = 0;
  double y_m = 0;
  double heading_rad = 0;

  void step(double steer_rad, double dt_s) {
    // Exact for a constant steer over the step: an arc of curvature k.
    const double k = std::tan(steer_rad) / kWheelbase_m;
    const double ds = kSpeed_m_s * dt_s;
    const double turn = k * ds;
    if (std::abs(turn) < 1e-12) {
      x_m += ds * std::cos(heading_rad);
      y_m += ds * std::sin(heading_rad);
    } else {
      x_m += (std::sin(heading_rad + turn) - std::sin(heading_rad)) / k;
      y_m -= (std::cos(heading_rad + turn) - std::cos(heading_rad)) / k;
    }
    heading_rad += turn;
  }
};

struct Record {
  std::vector<double> t_s, x_m, y_m, steer_rad;
};

// The driver steering the bicycle along `path` for `duration_s`.
Record drive(const DriverParams& params, const std::function<double(double)>& path,
             double duration_s, Bicycle bicycle = {}) {
  DriverState state;
  Record r;
  const auto steps = static_cast<int>(std::lround(duration_s / kDt_s));
  for (int i = 0; i < steps; ++i) {
    const double t_s = i * kDt_s;
    const DriverView view{bicycle.x_m, bicycle.y_m, bicycle.heading_rad};
    const double steer_rad = stepDriver(params, state, t_s, kDt_s, view, path);
    bicycle.step(steer_rad, kDt_s);
    r.t_s.push_back(t_s + kDt_s);
    r.x_m.push_back(bicycle.x_m);
    r.y_m.push_back(bicycle.y_m);
    r.steer_rad.push_back(steer_rad);
  }
  return r;
}

TEST(Driver, SettlesOntoAStraightPathOffsetBy100mm) {
  // Linearised, pure pursuit from the rear axle makes the lateral error obey
  // y'' + (2 v / l) y' + (2 v^2 / l^2) y = 0: poles v / l (-1 +- i), a decay
  // of 0.4 1/s for l = 2.5 m, so 100 mm shrink to under 1 mm in 15 s even
  // with the 0.3 s reaction delay's extra lag.
  constexpr double kSettled_m = 0.005;  // the brief's bound, 5 % of the offset
  const Record r = drive(
      tractorDriver(), [](double) { return 0.1; }, 25.0);
  bool checked = false;
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    if (r.x_m[i] < 15.0) continue;
    EXPECT_NEAR(r.y_m[i], 0.1, kSettled_m) << "x " << r.x_m[i];
    checked = true;
  }
  EXPECT_TRUE(checked);
  // It does get there: after 25 m the linear decay exp(-0.4 * 25) leaves
  // 5 um of the 100 mm; 1 mm allows for the delay's slower decay.
  constexpr double kAfter25m_m = 0.001;
  EXPECT_NEAR(r.y_m.back(), 0.1, kAfter25m_m);
}

TEST(Driver, FollowsAHumanWeaveWithASmallTrackingError) {
  // The weave (RMS 50 mm, wander correlation 4 m, half the variance in a
  // 16 m drift) is smooth on the driver's scale: its slope has an RMS of
  // about 50 mm * sqrt(0.5) / 4 m = 9 mm/m. Pure pursuit previews the path
  // l ahead, which cancels its own lag up to second order in the path's
  // wavenumber; the reaction delay tau undoes the preview by v tau, so to
  // first order the error is v tau times the slope: 0.3 m * 9 mm/m = 3 mm.
  // The bound, 10 mm = a fifth of the weave's RMS, leaves room for the
  // higher-order terms and the drift, and is still "well below" the weave.
  constexpr double kWeaveRms_m = 0.05;
  constexpr double kErrorBound_m = 0.2 * kWeaveRms_m;
  WeaveParams w;
  w.rms_m = kWeaveRms_m;
  w.correlation_m = 4.0;
  w.drift_fraction = 0.5;
  for (const std::uint64_t seed : {3u, 11u}) {
    const LateralProfile weave = makeWeave(w, 0.0, 140.0, 10.0, 110.0, seed);
    Bicycle start;
    start.y_m = weave.y_m(0.0);
    const Record r = drive(
        tractorDriver(), [&](double x) { return weave.y_m(x); }, 112.0, start);
    double sum_squares = 0;
    double slope_squares = 0;
    int n = 0;
    for (std::size_t i = 0; i < r.t_s.size(); ++i) {
      if (r.x_m[i] < 10.0 || r.x_m[i] > 110.0) continue;
      sum_squares += std::pow(r.y_m[i] - weave.y_m(r.x_m[i]), 2);
      slope_squares +=
          std::pow((weave.y_m(r.x_m[i] + 0.01) - weave.y_m(r.x_m[i] - 0.01)) / 0.02, 2);
      ++n;
    }
    ASSERT_GT(n, 90000);
    const double error_rms_m = std::sqrt(sum_squares / n);
    const double slope_rms = std::sqrt(slope_squares / n);
    EXPECT_LT(error_rms_m, kErrorBound_m) << "seed " << seed;
    RecordProperty("tracking_rms_mm_seed_" + std::to_string(seed),
                   std::to_string(error_rms_m * 1e3));
    // The first-order estimate v tau slope holds to a factor of two (the
    // neglected terms are of higher order in the path's wavenumber, and
    // the drift's slope is part of the measured slope).
    constexpr double kFirstOrderFactor = 2.0;
    const double first_order_m = kSpeed_m_s * tractorDriver().reaction_time_s * slope_rms;
    RecordProperty("first_order_mm_seed_" + std::to_string(seed),
                   std::to_string(first_order_m * 1e3));
    EXPECT_LT(error_rms_m, kFirstOrderFactor * first_order_m) << "seed " << seed;
    EXPECT_GT(error_rms_m, first_order_m / kFirstOrderFactor) << "seed " << seed;
  }
}

TEST(Driver, WaitsTheReactionTimeBeforeSteering) {
  const Record r = drive(
      tractorDriver(), [](double) { return 0.5; }, 1.0);
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    const double t_decided = r.t_s[i] - kDt_s;  // the step's start, when the driver looks
    if (t_decided < 0.3 - 0.5 * kDt_s) {
      EXPECT_EQ(r.steer_rad[i], 0.0) << "t " << t_decided;
    } else if (t_decided > 0.3 + 0.5 * kDt_s) {
      EXPECT_GT(r.steer_rad[i], 0.0) << "t " << t_decided;
    }
  }
}

TEST(Driver, SteeringRespectsTheRateAndAngleLimits) {
  // Pure pursuit asks for at most atan(wheelbase / lookahead): with 2.5 m
  // that is atan(0.7) = 0.611 rad, just the 0.61 rad limit. A 1 m lookahead
  // and paths 2 m to either side ask for up to atan(1.75) = 1.05 rad, so
  // both limits are met.
  DriverParams p = tractorDriver();
  p.lookahead_m = 1.0;
  // Rate and angle limits are applied by one clamp each: rounding only.
  constexpr double kRounding_rad = 1e-12;
  const Record r = drive(
      p, [](double x) { return x < 12.0 ? 2.0 : -2.0; }, 30.0);
  double previous = 0;
  bool reached_limit = false;
  int at_full_rate = 0;
  for (std::size_t i = 0; i < r.steer_rad.size(); ++i) {
    const double change = r.steer_rad[i] - previous;
    EXPECT_LE(std::abs(change), p.steer_rate_rad_s * kDt_s + kRounding_rad) << "t " << r.t_s[i];
    EXPECT_LE(std::abs(r.steer_rad[i]), p.max_steer_rad + kRounding_rad) << "t " << r.t_s[i];
    if (std::abs(std::abs(r.steer_rad[i]) - p.max_steer_rad) < kRounding_rad) reached_limit = true;
    if (std::abs(std::abs(change) - p.steer_rate_rad_s * kDt_s) < kRounding_rad) ++at_full_rate;
    previous = r.steer_rad[i];
  }
  EXPECT_TRUE(reached_limit);
  // From 0 to the limit at 0.7 rad/s takes 0.87 s: 870 steps at full rate,
  // and as many again for each swing between the limits.
  EXPECT_GT(at_full_rate, 800);
}

}  // namespace
}  // namespace rowsim::driver
