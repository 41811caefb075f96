#pragma once
// The scenario's engineering values (mm, rpm, deg, L/min, MPa) turned into
// the parameters the parts compute with (SI units). The scenario is the one
// source of the parts' defaults: a part's parameters come from here.

#include "sim/hydraulics/valve.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/sensor/laser_scanner.hpp"
#include "sim/world/implement.hpp"
#include "sim/world/tractor.hpp"

namespace rowsim::run {

// The side-shift valve and its double-rod cylinder: the flow cap and the
// relief force follow from the annulus area.
hydraulics::ValveParams valveParams(const scenario::HydraulicsParams& hydraulics);

// The laser sensor and its mirror, the mirror standing at angle 0 at t = 0
// (the simulation draws the real phase).
sensor::LaserParams laserParams(const scenario::SensorParams& sensor);

// The tractor's link roles (the scenario checked their form when it loaded):
// the steered wheels, the front pair unless named.
world::TractorRoles tractorRoles(const scenario::TractorParams& tractor);

// The implement's joint and link roles.
world::ImplementRoles implementRoles(const scenario::ImplementParams& implement);

}  // namespace rowsim::run
