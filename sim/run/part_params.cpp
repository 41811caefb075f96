#include "sim/run/part_params.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/core/units.hpp"
#include "sim/input/name_list.hpp"

namespace rowsim::run {

namespace {

// A double-rod cylinder: the annulus area acts both ways [m^2].
double annulusArea_m2(const scenario::HydraulicsParams& h) {
  return 0.25 * kPi * (std::pow(mmToM(h.bore_mm), 2) - std::pow(mmToM(h.rod_mm), 2));
}

// Below this relative speed the slide counts as at rest, and breaking away
// takes the static friction [m/s]: a twenty-fifth of the slowest speed the
// valve gives (1 V at 25 mm/s/V), far above Bullet's velocity noise at rest.
constexpr double kSlideStickSpeed_m_s = 0.001;

}  // namespace

hydraulics::ValveParams valveParams(const scenario::HydraulicsParams& h) {
  hydraulics::ValveParams p;
  p.dead_time_s = h.dead_time_s;
  p.spool_time_constant_s = h.spool_time_constant_s;
  p.spool_hysteresis_v = h.spool_hysteresis_v;
  p.spool_slew_v_per_s = h.spool_slew_v_per_s;
  p.speed_per_volt_m_s = mmToM(h.speed_per_volt_mm_s);
  p.opening_v = h.opening_v;
  p.v_max_v = h.v_max_v;
  p.max_speed_m_s = litrePerMinToM3PerS(h.rated_flow_l_min) / annulusArea_m2(h);
  return p;
}

hydraulics::CylinderParams cylinderParams(const scenario::HydraulicsParams& h, double stroke_mm) {
  hydraulics::CylinderParams p;
  p.area_m2 = annulusArea_m2(h);
  const double side_volume_m3 = p.area_m2 * mmToM(stroke_mm) + h.line_volume_cm3 * 1e-6;
  // Both sides compress: the load pressure is twice one side's rise.
  p.stiffness_pa_per_m = 2.0 * mpaToPa(h.bulk_modulus_mpa) * p.area_m2 / side_volume_m3;
  p.relief_pressure_pa = mpaToPa(h.relief_pressure_mpa);
  return p;
}

world::SlideFriction slideFriction(const scenario::ImplementParams& implement) {
  world::SlideFriction f;
  f.coulomb_n = implement.slide_coulomb_n;
  f.static_n = implement.slide_static_n;
  f.viscous_n_s_per_m = implement.slide_viscous_n_s_per_m;
  f.stick_speed_m_s = kSlideStickSpeed_m_s;
  return f;
}

sensor::LaserParams laserParams(const scenario::SensorParams& s) {
  sensor::LaserParams l;
  l.mirror.faces = s.mirror_faces;
  l.mirror.inradius_m = mmToM(s.mirror_inradius_mm);
  l.mirror.speed_rad_s = rpmToRadPerS(s.mirror_rpm);
  l.mirror.phase_rad = 0.0;
  l.sample_rate_hz = s.sample_rate_hz;
  l.half_angle_rad = degToRad(s.scan_half_angle_deg);
  l.range_min_m = mmToM(s.range_min_mm);
  l.range_max_m = mmToM(s.range_max_mm);
  l.range_noise_m = mmToM(s.range_noise_mm);
  return l;
}

world::TractorRoles tractorRoles(const scenario::TractorParams& tractor) {
  world::TractorRoles roles;
  roles.chassis = tractor.chassis_link;
  const std::vector<std::string> wheels = splitList(tractor.wheel_links);
  for (std::size_t i = 0; i < roles.wheels.size() && i < wheels.size(); ++i) {
    roles.wheels[i] = wheels[i];
  }
  const std::vector<std::string> steered = splitList(tractor.steered_wheels);
  for (std::size_t i = 0; i < roles.wheels.size(); ++i) {
    roles.steered[i] = steered.empty() ? i < 2
                                       : std::find(steered.begin(), steered.end(),
                                                   roles.wheels[i]) != steered.end();
  }
  double xyz[3];
  if (!tractor.hitch_xyz_m.empty() && parseTriple(tractor.hitch_xyz_m, xyz)) {
    roles.p_L_hitch_m = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  } else {
    roles.hitch_link = tractor.hitch_link;
  }
  return roles;
}

world::ImplementRoles implementRoles(const scenario::ImplementParams& implement) {
  return {implement.slide_joint, implement.sensor_link};
}

}  // namespace rowsim::run
