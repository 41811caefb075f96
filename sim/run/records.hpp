#pragma once
// What a run records: plain rows with the unit and frame of every field.
// Lateral positions are world y [m], positive left of travel.

#include <array>
#include <cstdint>
#include <vector>

namespace rowsim::run {

// One row of trace.csv, at the trace rate.
struct TraceRow {
  double t_s;                  // simulated time [s]
  double distance_m;           // tractor travel since the measured run's start [m] (rig: 0)
  double tractor_y_m;          // tractor centre (rear axle centre) [m, world y] (rig: frame)
  double tractor_nominal_y_m;  // where the tractor centre should be without weave [m, world y]
  double implement_y_m;        // sensor centre [m, world y]
  double target_y_m;           // target line (or V-model) at the sensor [m, world y]
  double detected_y_m;         // last detected target [m, world y]; NaN when lost
  double voltage_v;            // controller's last valve command [V]
  double slide_m;              // slide position [m, +left of the tractor frame]
  double cylinder_speed_m_s;   // speed the valve asks of the cylinder [m/s, +left]
};

// trace.csv's columns, in order: each column's name is its TraceRow member's.
struct TraceColumn {
  const char* name;
  double TraceRow::*value;
};
inline constexpr std::array<TraceColumn, 10> kTraceColumns{{
    {"t_s", &TraceRow::t_s},
    {"distance_m", &TraceRow::distance_m},
    {"tractor_y_m", &TraceRow::tractor_y_m},
    {"tractor_nominal_y_m", &TraceRow::tractor_nominal_y_m},
    {"implement_y_m", &TraceRow::implement_y_m},
    {"target_y_m", &TraceRow::target_y_m},
    {"detected_y_m", &TraceRow::detected_y_m},
    {"voltage_v", &TraceRow::voltage_v},
    {"slide_m", &TraceRow::slide_m},
    {"cylinder_speed_m_s", &TraceRow::cylinder_speed_m_s},
}};

// One station every station_spacing_m of travel (field runs), as the
// thesis read them from video stills.
struct StationRow {
  double distance_m;          // travel since the measured run's start [m]
  double t_s;                 // when the tractor passed it [s]
  double tractor_offset_m;    // tractor centre from its nominal line [m, +left]
  double implement_offset_m;  // sensor centre from the target line [m, +left]
};

// One mirror face: what the controller saw and did.
struct FaceRow {
  std::int64_t face;    // mirror's running face number (docs/cosim-protocol.md, "Face numbers")
  double t_s;           // hand-over time (end of the face's sweep) [s]
  int samples;          // samples in the window [-]
  int valid;            // of those, valid [-]
  bool found;           // the controller found a target
  double detected_y_m;  // detected target relative to the sensor [m, +left] (0 if lost)
  double truth_y_m;     // true target relative to the sensor at the detected point [m]; NaN if none
                        // visible
  double voltage_v;     // command [V]
  bool in_run;          // inside the measured run (field) / analysis window (rig)
};

// Full-rate record for the rig's metrics (every physics step).
struct RigSeries {
  std::vector<double> t_s, target_y_m, implement_y_m, voltage_v;
};

}  // namespace rowsim::run
