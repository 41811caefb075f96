// Steps 4 and 5: dead band and proportional valve voltage.
#ifndef ROWGUIDE_VALVE_COMMAND_H
#define ROWGUIDE_VALVE_COMMAND_H

#include "config.h"

namespace rowguide {

// The valve voltage (V) for a filtered target position error_m (m, target
// rel. to the sensor centre, + left):
//   0                                         when |error| <= deadband_mm,
//   gain_v_per_mm * error_mm, its magnitude clamped to [v_min_v, v_max_v],
//                                             otherwise.
// The sign follows the error: a positive voltage drives the implement left,
// toward a target on the left. The clamp keeps the valve in its linear
// region: below v_min_v the spool does not open, above v_max_v the cylinder
// speed no longer grows.
double valve_voltage_v(double error_m, const Config& config);

}  // namespace rowguide

#endif  // ROWGUIDE_VALVE_COMMAND_H
