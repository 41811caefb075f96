#include "sim/metrics/metric_table.hpp"

#include <sstream>

namespace rowsim::metrics {
namespace {

// The run kinds of a bit set, for the Markdown table.
std::string kindNames(unsigned kinds) {
  if (kinds == kNoRun) return "—";
  if (kinds == kAnyRun) return "every run";
  static const std::pair<RunKind, const char*> kNames[] = {{kFieldRun, "field"},
                                                           {kStepRun, "rig step"},
                                                           {kCrankRun, "rig crank"},
                                                           {kTrajectoryRun, "rig trajectory"}};
  std::string out;
  for (const auto& [kind, name] : kNames) {
    if ((kinds & kind) == 0) continue;
    out += (out.empty() ? "" : ", ") + std::string(name);
  }
  return out;
}

}  // namespace

const std::vector<MetricSpec>& metricTable() {
  using namespace metric;
  static const std::vector<MetricSpec> table = {kStations,
                                                kTractorRms,
                                                kTractorMax,
                                                kTractorMinOffset,
                                                kTractorMaxOffset,
                                                kImplementRms,
                                                kImplementMax,
                                                kImplementToTractorRmsRatio,
                                                kWeaveSpeedP95,
                                                kStepDistance,
                                                kControllerDelay,
                                                kDeadTime,
                                                kSettlingTime,
                                                kResidualError,
                                                kCylinderSpeed,
                                                kSettled,
                                                kFrequency,
                                                kGain,
                                                kPhaseLag,
                                                kTargetFullAmplitude,
                                                kImplementFullAmplitude,
                                                kCyclesUsed,
                                                kStairCount,
                                                kStairsPerCycle,
                                                kTrackingRms,
                                                kTrackingMax,
                                                kDetectionRms,
                                                kDetectionAtStationRms,
                                                kDetectionFoundFraction,
                                                kFaces,
                                                kSimTime,
                                                kValveSaturatedFraction,
                                                kPhysicsSteps,
                                                kLaserRays,
                                                kWallTime,
                                                kRealTimeFactor,
                                                kRenderTime};
  return table;
}

const MetricSpec* findMetric(const std::string& name) {
  for (const MetricSpec& spec : metricTable()) {
    if (name == spec.name) return &spec;
  }
  return nullptr;
}

namespace {

std::vector<std::string> namesWhere(unsigned MetricSpec::*bits, RunKind kind) {
  std::vector<std::string> names;
  for (const MetricSpec& spec : metricTable()) {
    if ((spec.*bits & kind) != 0) names.emplace_back(spec.name);
  }
  return names;
}

}  // namespace

std::vector<std::string> producedMetricNames(RunKind kind) {
  return namesWhere(&MetricSpec::produced_by, kind);
}

std::vector<std::string> expectableMetricNames(RunKind kind) {
  return namesWhere(&MetricSpec::expect_in, kind);
}

std::string metricsMarkdown() {
  std::ostringstream md;
  md << "| metric | unit | produced by | `expect` in | meaning |\n"
        "| --- | --- | --- | --- | --- |\n";
  for (const MetricSpec& spec : metricTable()) {
    md << "| `" << spec.name << "` | " << spec.unit << " | " << kindNames(spec.produced_by) << " | "
       << kindNames(spec.expect_in) << " | " << spec.meaning << " |\n";
  }
  return md.str();
}

}  // namespace rowsim::metrics
