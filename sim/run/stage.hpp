#pragma once
// What differs between a field run and a rig run, in two parts:
//   Stage          what acts on the dynamics: the scenery, what carries the
//                  implement, how the tractor or the rig's target moves.
//   StageRecorder  what only reads: where the truth is, the records (the
//                  field's stations, the rig's series), when the run ends.
// The simulation's step calls them at fixed points (simulation.hpp):
//   Stage::drive -> valve, cylinder, soil drag -> Bullet step -> laser,
//   controller -> Stage::keepScenery -> StageRecorder::record.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "sim/run/field_scene.hpp"
#include "sim/run/records.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/world/implement.hpp"
#include "sim/world/physics_world.hpp"
#include "sim/world/tractor.hpp"

namespace rowsim::run {

// Reads the world, never changes it: its only writes are its own records.
class StageRecorder {
 public:
  virtual ~StageRecorder() = default;
  // Records what the world holds at t1_s, the step's end [s]: the field's
  // stations and the travel, the rig's series; voltage_v is the
  // controller's last valve command [V].
  virtual void record(double t0_s, double t1_s, double voltage_v) = 0;

  virtual bool finished(double t_s) const = 0;
  virtual double progress(double t_s) const = 0;  // 0..1
  // How long the run is planned to take, simulated [s] (its records are
  // reserved for that long; a run may end later, a field run that stalls).
  virtual double plannedDuration_s() const = 0;
  // Inside the measured part of the run (field) or the analysis window (rig).
  virtual bool measuring(double t_s) const = 0;

  // True target position relative to the sensor along its lateral axis
  // [m, +left]; NaN when no target is visible (the rig's plate covers both).
  virtual double targetRelative_m(double t_s, const Eigen::Isometry3d& X_WS) const = 0;
  // The stage's columns of a trace row at t_s, with the sensor at X_WS: the
  // target, the tractor (the rig: its fixed frame) and, in a field, the travel.
  virtual void fillTrace(double t_s, const Eigen::Isometry3d& X_WS, TraceRow& row) const = 0;

  // What a stage records for its metrics and plots (null where it has none):
  // the field's stations along the travel, the rig's full-rate series.
  virtual const std::vector<StationRow>* stations() const { return nullptr; }
  virtual const RigSeries* rigSeries() const { return nullptr; }

  // Scenery for a renderer (null where a stage has none).
  virtual const FieldScene* fieldScene() const { return nullptr; }
  virtual const RigScene* rigScene() const { return nullptr; }
  virtual const world::Tractor* tractor() const { return nullptr; }
};

// Acts on the dynamics; its recorder reads what that did.
class Stage {
 public:
  virtual ~Stage() = default;
  // The carrier of the implement's slide and the slide frame's pose.
  virtual world::ImplementMount mount() = 0;
  // Called once the implement exists, before the first step.
  virtual void attach(world::Implement& implement) = 0;
  // Soil height under a world point [m], to set the sensor's height.
  virtual double soilHeight_m(double x_m, double y_m) const = 0;

  // At t_s, before the step of dt_s [s]: the driver steers and throttles
  // the tractor, or the rig moves its target or plate. Reads the poses at t_s.
  virtual void drive(double t_s, double dt_s) = 0;
  // After the step: the scenery follows the machine (a field's tiles made
  // ahead and dropped behind); nothing for the rig.
  virtual void keepScenery() {}
  // The soil's lateral drag on the implement [N s/m].
  virtual double soilDrag_n_s_per_m() const = 0;
  // Whether what the laser sees moves every step (the rig's target): then
  // each step's rays are cast at once, not on a thread beside the physics,
  // which would have to wait for them every step.
  virtual bool sceneryMovesEachStep() const { return false; }

  virtual StageRecorder& recorder() = 0;
};

// viewer: whether a renderer draws the field, which keeps more of it ahead
// (field_scene.hpp); the results are the same either way.
std::unique_ptr<Stage> makeFieldStage(const scenario::Scenario& s, world::PhysicsWorld& world,
                                      SceneryViewer viewer);
std::unique_ptr<Stage> makeRigStage(const scenario::Scenario& s, world::PhysicsWorld& world);

}  // namespace rowsim::run
