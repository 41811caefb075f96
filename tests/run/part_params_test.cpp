// Tests of sim/run/part_params: the default scenario's valve, cylinder,
// slide friction and laser sensor turned into the parts' SI parameters, each against a hand
// calculation.

#include "sim/run/part_params.hpp"

#include <gtest/gtest.h>

#include "sim/scenario/scenario.hpp"

namespace rowsim::run {
namespace {

constexpr double kPi = 3.14159265358979323846;
// One or two double operations on values of order 1: rounding only.
constexpr double kExact = 1e-12;
// The 40/22 mm double-rod cylinder's annulus, pi / 4 * (40^2 - 22^2) mm^2 [m^2].
const double kAnnulus_m2 = 0.25 * kPi * (0.040 * 0.040 - 0.022 * 0.022);

TEST(PartParams, ValveTakesTheScenarioTimingAndVoltages) {
  const scenario::HydraulicsParams h;
  const hydraulics::ValveParams p = valveParams(h);
  EXPECT_EQ(p.dead_time_s, h.dead_time_s);
  EXPECT_EQ(p.spool_time_constant_s, h.spool_time_constant_s);
  EXPECT_EQ(p.spool_hysteresis_v, h.spool_hysteresis_v);
  EXPECT_EQ(p.spool_slew_v_per_s, h.spool_slew_v_per_s);
  EXPECT_EQ(p.opening_v, h.opening_v);
  EXPECT_EQ(p.v_max_v, h.v_max_v);
  // The calibrated 25 mm/s per volt [m/s/V].
  EXPECT_NEAR(p.speed_per_volt_m_s, 0.025, kExact);
}

TEST(PartParams, CylinderReliefAndAreaAreTheAnnulus) {
  // 14 MPa on the 40/22 mm double-rod cylinder's annulus,
  // pi / 4 * (40^2 - 22^2) mm^2 = 876.50 mm^2: 14e6 Pa * 876.50e-6 m^2 = 12271 N.
  const hydraulics::CylinderParams p = cylinderParams(scenario::HydraulicsParams{}, 150);
  EXPECT_NEAR(p.area_m2, kAnnulus_m2, kExact);
  EXPECT_EQ(p.relief_pressure_pa, 14e6);
  EXPECT_NEAR(p.relief_pressure_pa * p.area_m2, 12271.0, 1.0);
}

TEST(PartParams, OilStiffnessIsBothSidesCompressing) {
  // Each side at mid stroke: 876.50 mm^2 * 150 mm = 131.5 cm^3, plus the
  // hose's 32 cm^3: 163.5 cm^3. Both sides compress by A dx: the load
  // pressure rises 2 * 700 MPa * 876.50e-6 m^2 / 163.5e-6 m^3 = 7.51e9 Pa
  // per metre, 6.58 MN/m as a force on the piston.
  const scenario::HydraulicsParams h;
  const hydraulics::CylinderParams p = cylinderParams(h, 150);
  const double side_m3 = kAnnulus_m2 * 0.150 + 32e-6;
  EXPECT_NEAR(p.stiffness_pa_per_m, 2.0 * 700e6 * kAnnulus_m2 / side_m3, 1.0);
  EXPECT_NEAR(p.stiffness_pa_per_m * p.area_m2, 6.58e6, 0.01e6);
  // A longer stroke holds more oil: a softer column.
  EXPECT_LT(cylinderParams(h, 300).stiffness_pa_per_m, p.stiffness_pa_per_m);
}

TEST(PartParams, SlideFrictionTakesTheImplementsFigures) {
  const scenario::ImplementParams implement;
  const world::SlideFriction f = slideFriction(implement);
  EXPECT_EQ(f.coulomb_n, implement.slide_coulomb_n);
  EXPECT_EQ(f.static_n, implement.slide_static_n);
  EXPECT_EQ(f.viscous_n_s_per_m, implement.slide_viscous_n_s_per_m);
  // At rest below 1 mm/s: under the valve's slowest 25 mm/s (1 V).
  EXPECT_EQ(f.stick_speed_m_s, 0.001);
}

TEST(PartParams, RatedFlowOverTheAnnulusCapsTheSpeed) {
  // 8 L/min = 133.3e-6 m^3/s over 876.50e-6 m^2 = 0.1521 m/s.
  const hydraulics::ValveParams p = valveParams(scenario::HydraulicsParams{});
  EXPECT_NEAR(p.max_speed_m_s, 8.0e-3 / 60.0 / kAnnulus_m2, kExact);
  EXPECT_NEAR(p.max_speed_m_s, 0.1521, 1e-4);
}

TEST(PartParams, ABiggerBoreGivesMoreForceAndLessSpeed) {
  scenario::HydraulicsParams h;
  h.bore_mm = 50;
  const hydraulics::CylinderParams bigger = cylinderParams(h, 150);
  const hydraulics::CylinderParams standard = cylinderParams(scenario::HydraulicsParams{}, 150);
  EXPECT_GT(bigger.area_m2 * bigger.relief_pressure_pa,
            standard.area_m2 * standard.relief_pressure_pa);
  EXPECT_LT(valveParams(h).max_speed_m_s, valveParams(scenario::HydraulicsParams{}).max_speed_m_s);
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
