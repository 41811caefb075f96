#pragma once
// The kinds of run a scenario names (sim.type, field.target, rig.motion,
// rig.target, driver.mode),
// read from their text once, when the scenario loads; code compares the
// enums. The scenario file, `rowsim keys` and the JSON dumps use the names
// below, indexed by the enum's value: the schema's choices are these lists.

#include <cstddef>
#include <string>
#include <vector>

#include "sim/metrics/metric_table.hpp"

namespace rowsim::scenario {

enum class SimType { kField, kRig };       // the tractor drives a row; the indoor test rig
enum class FieldTarget { kGroove, kRow };  // line-marker V-groove; soybean rows
enum class RigMotion { kStep, kCrank, kTrajectory };  // sliding plate; crank; rig.trajectory_csv
enum class RigTarget { kVModel, kCropModel };         // cardboard V-model; a replica soybean plant
enum class DriverMode { kWeave, kReplay };  // a seeded human weave; follow driver.track_csv

inline const std::vector<std::string> kSimTypeNames{"field", "rig"};
inline const std::vector<std::string> kFieldTargetNames{"groove", "row"};
inline const std::vector<std::string> kRigMotionNames{"step", "crank", "trajectory"};
inline const std::vector<std::string> kRigTargetNames{"v_model", "crop_model"};
inline const std::vector<std::string> kDriverModeNames{"weave", "replay"};

inline const std::string& name(SimType type) {
  return kSimTypeNames[static_cast<std::size_t>(type)];
}
inline const std::string& name(FieldTarget target) {
  return kFieldTargetNames[static_cast<std::size_t>(target)];
}
inline const std::string& name(RigMotion motion) {
  return kRigMotionNames[static_cast<std::size_t>(motion)];
}
inline const std::string& name(DriverMode mode) {
  return kDriverModeNames[static_cast<std::size_t>(mode)];
}
inline const std::string& name(RigTarget target) {
  return kRigTargetNames[static_cast<std::size_t>(target)];
}

// The run kind of the metric table: a field run, or the rig's motion (a
// field run ignores rig.motion).
inline metrics::RunKind runKind(SimType type, RigMotion motion) {
  static constexpr metrics::RunKind kRigKinds[] = {metrics::kStepRun, metrics::kCrankRun,
                                                   metrics::kTrajectoryRun};
  return type == SimType::kField ? metrics::kFieldRun : kRigKinds[static_cast<std::size_t>(motion)];
}

}  // namespace rowsim::scenario
