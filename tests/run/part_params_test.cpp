// Tests of sim/run/part_params: the default scenario's valve, cylinder and
// laser sensor turned into the parts' SI parameters, each against a hand
// calculation.

#include "sim/run/part_params.hpp"

#include <gtest/gtest.h>

#include "sim/scenario/scenario.hpp"

namespace rowsim::run {
namespace {

constexpr double kPi = 3.14159265358979323846;
// One or two double operations on values of order 1: rounding only.
constexpr double kExact = 1e-12;

TEST(PartParams, ValveTakesTheScenarioTimingAndVoltages) {
  const scenario::HydraulicsParams h;
  const hydraulics::ValveParams p = valveParams(h);
  EXPECT_EQ(p.dead_time_s, h.dead_time_s);
  EXPECT_EQ(p.spool_time_constant_s, h.spool_time_constant_s);
  EXPECT_EQ(p.v_min_v, h.v_min_v);
  EXPECT_EQ(p.v_max_v, h.v_max_v);
  // The calibrated 25 mm/s per volt [m/s/V].
  EXPECT_NEAR(p.speed_per_volt_m_s, 0.025, kExact);
}

TEST(PartParams, ReliefForceIsThePressureOnTheAnnulus) {
  // 14 MPa on the 40/22 mm double-rod cylinder's annulus,
  // pi / 4 * (40^2 - 22^2) mm^2 = 876.50 mm^2: 14e6 Pa * 876.50e-6 m^2 = 12271 N.
  const hydraulics::ValveParams p = valveParams(scenario::HydraulicsParams{});
  const double annulus_m2 = 0.25 * kPi * (0.040 * 0.040 - 0.022 * 0.022);
  EXPECT_NEAR(p.force_limit_n, 14e6 * annulus_m2, 1e-8);
  EXPECT_NEAR(p.force_limit_n, 12271.0, 1.0);
}

TEST(PartParams, RatedFlowOverTheAnnulusCapsTheSpeed) {
  // 8 L/min = 133.3e-6 m^3/s over 876.50e-6 m^2 = 0.1521 m/s.
  const hydraulics::ValveParams p = valveParams(scenario::HydraulicsParams{});
  const double annulus_m2 = 0.25 * kPi * (0.040 * 0.040 - 0.022 * 0.022);
  EXPECT_NEAR(p.max_speed_m_s, 8.0e-3 / 60.0 / annulus_m2, kExact);
  EXPECT_NEAR(p.max_speed_m_s, 0.1521, 1e-4);
}

TEST(PartParams, ABiggerBoreGivesMoreForceAndLessSpeed) {
  scenario::HydraulicsParams h;
  h.bore_mm = 50;
  const hydraulics::ValveParams bigger = valveParams(h);
  const hydraulics::ValveParams standard = valveParams(scenario::HydraulicsParams{});
  EXPECT_GT(bigger.force_limit_n, standard.force_limit_n);
  EXPECT_LT(bigger.max_speed_m_s, standard.max_speed_m_s);
}

TEST(PartParams, LaserInSIUnitsWithTheMirrorAtRest) {
  const scenario::SensorParams s;
  const sensor::LaserParams l = laserParams(s);
  EXPECT_EQ(l.mirror.faces, 6);
  EXPECT_NEAR(l.mirror.inradius_m, 0.025, kExact);
  EXPECT_NEAR(l.mirror.speed_rad_s, 140.0 * 2.0 * kPi / 60.0, kExact);  // 14.66 rad/s
  EXPECT_EQ(l.mirror.phase_rad, 0.0);
  EXPECT_EQ(l.sample_rate_hz, 2000.0);  // the calibrated 2 kHz
  EXPECT_NEAR(l.half_angle_rad, 28.0 * kPi / 180.0, kExact);
  EXPECT_NEAR(l.range_min_m, 0.250, kExact);
  EXPECT_NEAR(l.range_max_m, 0.750, kExact);
  EXPECT_NEAR(l.range_noise_m, 0.001, kExact);
}

}  // namespace
}  // namespace rowsim::run
