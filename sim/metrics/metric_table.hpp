#pragma once
// Every metric a run reports (summary.json's `metrics`): its name, unit,
// meaning, which kinds of run produce it and where an `expect` bound may
// name it. computeMetrics writes values under these names, the scenario
// schema allows `expect` keys from it, the report takes units from it and
// `rowsim metrics` (docs/metrics.md) prints it.

#include <string>
#include <vector>

namespace rowsim::metrics {

// Kinds of run, as bits: a metric names every kind that produces it.
enum RunKind : unsigned {
  kFieldRun = 1u << 0,       // sim.type field
  kStepRun = 1u << 1,        // rig, rig.motion step
  kCrankRun = 1u << 2,       // rig, rig.motion crank
  kTrajectoryRun = 1u << 3,  // rig, rig.motion trajectory
  kAnyRun = kFieldRun | kStepRun | kCrankRun | kTrajectoryRun,
  kNoRun = 0,
};

struct MetricSpec {
  const char* name;      // the key in summary.json's `metrics`
  const char* unit;      // SI-derived unit as written in the name; "-" when dimensionless
  const char* meaning;   // one line
  unsigned produced_by;  // RunKind bits
  unsigned expect_in;    // RunKind bits of runs whose `expect` block may bound it
};

namespace metric {
// Field runs: lateral offsets from the target line at the metric stations.
inline constexpr MetricSpec kStations{"stations", "-", "metric stations reached along the travel",
                                      kFieldRun, kNoRun};
inline constexpr MetricSpec kTractorRms{
    "tractor_rms_mm", "mm", "RMS of the tractor centre's lateral offset over the stations",
    kFieldRun, kFieldRun};
inline constexpr MetricSpec kTractorMax{"tractor_max_mm", "mm",
                                        "largest absolute tractor centre offset at a station",
                                        kFieldRun, kFieldRun};
inline constexpr MetricSpec kTractorMinOffset{"tractor_min_offset_mm", "mm",
                                              "most negative tractor centre offset (signed)",
                                              kFieldRun, kNoRun};
inline constexpr MetricSpec kTractorMaxOffset{"tractor_max_offset_mm", "mm",
                                              "most positive tractor centre offset (signed)",
                                              kFieldRun, kNoRun};
inline constexpr MetricSpec kImplementRms{
    "implement_rms_mm", "mm", "RMS of the implement centre's lateral offset over the stations",
    kFieldRun, kFieldRun};
inline constexpr MetricSpec kImplementMax{"implement_max_mm", "mm",
                                          "largest absolute implement centre offset at a station",
                                          kFieldRun, kFieldRun};
// The actuator speed the weave demands (chapter 2's requirement): the
// tractor's lateral speed against its line, from station to station.
inline constexpr MetricSpec kWeaveSpeedP95{
    "weave_speed_p95_mm_s", "mm/s",
    "95th percentile of the tractor's lateral speed from its line, station to station", kFieldRun,
    kFieldRun};
inline constexpr MetricSpec kImplementToTractorRmsRatio{
    "implement_to_tractor_rms_ratio", "-", "implement RMS over tractor RMS", kFieldRun, kFieldRun};

// Step runs (thesis table 6.2).
inline constexpr MetricSpec kStepDistance{"step_distance_mm", "mm",
                                          "distance between the target before and after the step",
                                          kStepRun, kNoRun};
inline constexpr MetricSpec kControllerDelay{
    "controller_delay_s", "s", "from the step to the first valve voltage", kStepRun, kStepRun};
inline constexpr MetricSpec kDeadTime{
    "dead_time_s", "s", "from the first valve voltage to the start of motion", kStepRun, kStepRun};
inline constexpr MetricSpec kSettlingTime{
    "settling_time_s", "s", "from the start of motion to the rest inside the dead band", kStepRun,
    kStepRun};
inline constexpr MetricSpec kResidualError{"residual_error_mm", "mm",
                                           "mean absolute target-implement distance over the rest",
                                           kStepRun, kStepRun};
inline constexpr MetricSpec kCylinderSpeed{
    "cylinder_speed_mm_s", "mm/s", "step_distance_mm over settling_time_s (as in table 6.2)",
    kStepRun, kStepRun};
inline constexpr MetricSpec kSettled{"settled", "-", "whether the step settled (true/false)",
                                     kStepRun, kNoRun};

// Crank runs (thesis table 6.1, figure 6.30).
inline constexpr MetricSpec kFrequency{"frequency_hz", "Hz", "crank drive frequency", kCrankRun,
                                       kCrankRun};
inline constexpr MetricSpec kGain{
    "gain_db", "dB", "implement over target amplitude of the fundamental", kCrankRun, kCrankRun};
inline constexpr MetricSpec kPhaseLag{
    "phase_lag_deg", "deg", "implement's phase lag behind the target", kCrankRun, kCrankRun};
inline constexpr MetricSpec kTargetFullAmplitude{"target_full_amplitude_mm", "mm",
                                                 "peak-to-peak of the target's fundamental",
                                                 kCrankRun, kNoRun};
inline constexpr MetricSpec kImplementFullAmplitude{"implement_full_amplitude_mm", "mm",
                                                    "peak-to-peak of the implement's fundamental",
                                                    kCrankRun, kNoRun};
inline constexpr MetricSpec kCyclesUsed{"cycles_used", "-", "crank cycles analysed", kCrankRun,
                                        kNoRun};
inline constexpr MetricSpec kStairCount{
    "stair_count", "-", "stops of the implement within the analysed cycles", kCrankRun, kCrankRun};
inline constexpr MetricSpec kStairsPerCycle{
    "stairs_per_cycle", "-", "stops per cycle (two are the reversals)", kCrankRun, kCrankRun};

// Trajectory runs.
inline constexpr MetricSpec kTrackingRms{"tracking_rms_mm", "mm",
                                         "RMS of implement minus target over the run",
                                         kTrajectoryRun, kTrajectoryRun};
inline constexpr MetricSpec kTrackingMax{"tracking_max_mm", "mm",
                                         "largest absolute implement minus target", kTrajectoryRun,
                                         kTrajectoryRun};

// Every run.
inline constexpr MetricSpec kDetectionRms{
    "detection_rms_mm", "mm", "RMS of detected minus true target position over found faces",
    kAnyRun, kAnyRun};
inline constexpr MetricSpec kDetectionAtStationRms{
    "detection_station_rms_mm", "mm",
    "RMS over the stations of the last detection then against the target's place then", kFieldRun,
    kFieldRun};
inline constexpr MetricSpec kDetectionFoundFraction{
    "detection_found_fraction", "-", "share of faces in the run that found the target", kAnyRun,
    kFieldRun};
inline constexpr MetricSpec kFaces{
    "faces", "-", "mirror faces (scans) inside the measured run (faces.csv rows with in_run = 1)",
    kAnyRun, kNoRun};
inline constexpr MetricSpec kSimTime{"sim_time_s", "s", "simulated time", kAnyRun, kNoRun};
inline constexpr MetricSpec kValveSaturatedFraction{
    "valve_saturated_fraction", "-",
    "share of the run's physics steps with the cylinder at rated flow", kAnyRun, kNoRun};
inline constexpr MetricSpec kPhysicsSteps{"physics_steps", "-", "Bullet steps taken", kAnyRun,
                                          kNoRun};
inline constexpr MetricSpec kLaserRays{"laser_rays", "-", "laser rays cast", kAnyRun, kNoRun};
inline constexpr MetricSpec kWallTime{
    "wall_time_s", "s", "wall-clock time of the simulation, rendering excluded", kAnyRun, kNoRun};
inline constexpr MetricSpec kRealTimeFactor{"real_time_factor", "-",
                                            "simulated time over wall_time_s", kAnyRun, kAnyRun};
inline constexpr MetricSpec kRenderTime{
    "render_time_s", "s",
    "wall-clock time of rendering (drawing, stills, video encoding); rendered runs only", kAnyRun,
    kNoRun};
}  // namespace metric

// The whole table, in the order above.
const std::vector<MetricSpec>& metricTable();
// The entry of that name, or nullptr.
const MetricSpec* findMetric(const std::string& name);
// Names a run of this kind reports, in table order.
std::vector<std::string> producedMetricNames(RunKind kind);
// Names an `expect` block of a run of this kind may bound, in table order.
std::vector<std::string> expectableMetricNames(RunKind kind);
// The table as Markdown (`rowsim metrics`, docs/metrics.md).
std::string metricsMarkdown();

}  // namespace rowsim::metrics
