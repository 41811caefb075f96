#include "sim/run/metrics.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/metrics/frequency_response.hpp"
#include "sim/metrics/series.hpp"
#include "sim/metrics/step_response.hpp"
#include "sim/run/simulation.hpp"

namespace rowsim::run {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

void detectionMetrics(const Simulation& sim, nlohmann::json& m) {
  std::vector<double> errors_mm;
  int in_run = 0;
  int found = 0;
  for (const FaceRow& face : sim.faces()) {
    if (!face.in_run) continue;
    ++in_run;
    if (!face.found) continue;
    ++found;
    if (std::isfinite(face.truth_y_m)) errors_mm.push_back((face.detected_y_m - face.truth_y_m) * 1e3);
  }
  m["detection_rms_mm"] = errors_mm.empty() ? nlohmann::json(nullptr)
                                            : number(metrics::errorStats(errors_mm).rms);
  m["detection_found_fraction"] = in_run > 0 ? number(static_cast<double>(found) / in_run)
                                             : nlohmann::json(nullptr);
  m["faces"] = in_run;
}

void fieldMetrics(const Simulation& sim, nlohmann::json& m) {
  std::vector<double> tractor_mm;
  std::vector<double> implement_mm;
  for (const StationRow& st : sim.stations()) {
    tractor_mm.push_back(st.tractor_offset_m * 1e3);
    implement_mm.push_back(st.implement_offset_m * 1e3);
  }
  if (tractor_mm.empty()) {
    m["notes"].push_back("no stations were reached");
    return;
  }
  const metrics::ErrorStats tractor = metrics::errorStats(tractor_mm);
  const metrics::ErrorStats implement = metrics::errorStats(implement_mm);
  m["stations"] = tractor.count;
  m["tractor_rms_mm"] = number(tractor.rms);
  m["tractor_max_mm"] = number(tractor.max_abs);
  m["tractor_min_offset_mm"] = number(tractor.min);
  m["tractor_max_offset_mm"] = number(tractor.max);
  m["implement_rms_mm"] = number(implement.rms);
  m["implement_max_mm"] = number(implement.max_abs);
  m["implement_to_tractor_rms_ratio"] = number(implement.rms / tractor.rms);
}

void stepMetrics(const Simulation& sim, nlohmann::json& m) {
  const RigSeries& r = sim.rigSeries();
  metrics::StepTrace trace;
  // The analysis wants a sample before the step: the start of the run.
  trace.t_s = r.t_s;
  trace.target_y_m = r.target_y_m;
  trace.implement_y_m = r.implement_y_m;
  trace.voltage_v = r.voltage_v;
  trace.step_time_s = sim.scenario().rig.step_time_s;
  // The rig's record is every physics step and noise-free, so motion is
  // resolved far finer than the analysis's defaults (made for 100 Hz logs
  // with millimetre noise) assume: a 0.5 mm threshold and a 20 ms window
  // keep the start of motion from being read late when the cylinder speeds
  // up face by face as the moving average fills.
  metrics::StepCriteria criteria;
  criteria.deadband_m = sim.scenario().controller.deadband_mm * 1e-3;
  criteria.moving_threshold_m = 0.0005;
  criteria.speed_window_s = 0.02;
  try {
    const metrics::StepMetrics s = metrics::analyseStep(trace, criteria);
    m["step_distance_mm"] = number(s.step_distance_mm);
    m["controller_delay_s"] = number(s.controller_delay_s);
    m["dead_time_s"] = number(s.dead_time_s);
    m["settling_time_s"] = number(s.settling_time_s);
    m["residual_error_mm"] = number(s.residual_error_mm);
    m["cylinder_speed_mm_s"] = number(s.cylinder_speed_mm_s);
    m["settled"] = s.settled;
  } catch (const std::invalid_argument& e) {
    m["notes"].push_back(std::string("step analysis: ") + e.what());
  }
}

void crankMetrics(const Simulation& sim, nlohmann::json& m) {
  const RigSeries& r = sim.rigSeries();
  metrics::CrankCriteria criteria;
  criteria.settle_cycles = sim.scenario().rig.settle_cycles;
  try {
    const metrics::CrankMetrics c = metrics::analyseCrank(r.t_s, r.target_y_m, r.implement_y_m,
                                                          sim.scenario().rig.frequency_hz, criteria);
    m["frequency_hz"] = number(c.frequency_hz);
    m["gain_db"] = number(c.gain_db);
    m["phase_lag_deg"] = number(c.phase_lag_deg);
    m["target_full_amplitude_mm"] = number(c.target_full_amplitude_mm);
    m["implement_full_amplitude_mm"] = number(c.implement_full_amplitude_mm);
    m["cycles_used"] = c.cycles_used;
    m["stair_count"] = c.stair_count;
    m["stairs_per_cycle"] = number(c.stairs_per_cycle);
  } catch (const std::invalid_argument& e) {
    m["notes"].push_back(std::string("crank analysis: ") + e.what());
  }
}

void trajectoryMetrics(const Simulation& sim, nlohmann::json& m) {
  const RigSeries& r = sim.rigSeries();
  std::vector<double> error_mm;
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    error_mm.push_back((r.implement_y_m[i] - r.target_y_m[i]) * 1e3);
  }
  if (error_mm.empty()) return;
  const metrics::ErrorStats e = metrics::errorStats(error_mm);
  m["tracking_rms_mm"] = number(e.rms);
  m["tracking_max_mm"] = number(e.max_abs);
}

}  // namespace

nlohmann::json computeMetrics(const Simulation& sim) {
  nlohmann::json m = nlohmann::json::object();
  m["notes"] = nlohmann::json::array();
  const auto& s = sim.scenario();
  if (s.sim.type == "field") {
    fieldMetrics(sim, m);
  } else if (s.rig.motion == "step") {
    stepMetrics(sim, m);
  } else if (s.rig.motion == "crank") {
    crankMetrics(sim, m);
  } else {
    trajectoryMetrics(sim, m);
  }
  detectionMetrics(sim, m);
  m["sim_time_s"] = sim.time_s();
  m["valve_saturated_fraction"] = sim.valveSaturatedFraction();
  m["physics_steps"] = sim.steps();
  m["laser_rays"] = sim.raysCast();
  return m;
}

}  // namespace rowsim::run
