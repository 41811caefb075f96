#pragma once
// A run's metrics (summary.json's `metrics`), from its records: the
// thesis's definitions, computed by sim/metrics.

#include <nlohmann/json.hpp>

namespace rowsim::run {

class Simulation;

// Field: tractor_rms_mm, tractor_max_mm, implement_rms_mm, implement_max_mm
// (stations every 0.2 m), implement_to_tractor_rms_ratio, detection_rms_mm,
// detection_found_fraction. Rig: the step or crank metrics, and the
// detection error. A metric that cannot be measured (a step that never
// settled) is null, with the reason under `notes`.
nlohmann::json computeMetrics(const Simulation& sim);

}  // namespace rowsim::run
