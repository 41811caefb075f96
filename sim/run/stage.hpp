#pragma once
// What differs between a field run and a rig run: the scenery, what carries
// the implement, how the target or the tractor moves, where the truth is and
// when the run ends. The simulation's step calls a stage at fixed points:
//   beforeStep (drive the tractor / move the rig's target)
//   -> valve, cylinder, soil drag -> Bullet step -> laser, controller
//   -> afterStep (the field's stations, the rig's series).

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

class Stage {
 public:
  virtual ~Stage() = default;
  // The carrier of the implement's slide and the slide frame's pose.
  virtual world::ImplementMount mount() = 0;
  // Called once the implement exists, before the first step.
  virtual void attach(world::Implement& implement) = 0;
  // Soil height under a world point [m], to set the sensor's height.
  virtual double soilHeight_m(double x_m, double y_m) const = 0;

  virtual void beforeStep(double t_s, double dt_s) = 0;
  // After the laser's faces of the step: voltage_v is the controller's last
  // valve command [V].
  virtual void afterStep(double t0_s, double t1_s, double voltage_v) = 0;
  virtual bool finished(double t_s) const = 0;
  virtual double progress(double t_s) const = 0;  // 0..1
  // How long the run is planned to take, simulated [s] (its records are
  // reserved for that long; a run may end later, a field run that stalls).
  virtual double plannedDuration_s() const = 0;

  // True target position relative to the sensor along its lateral axis
  // [m, +left]; NaN when no target is visible (the rig's plate covers both).
  virtual double targetRelative_m(double t_s, const Eigen::Isometry3d& X_WS) const = 0;
  // The stage's columns of a trace row at t_s, with the sensor at X_WS: the
  // target, the tractor (the rig: its fixed frame) and, in a field, the travel.
  virtual void fillTrace(double t_s, const Eigen::Isometry3d& X_WS, TraceRow& row) const = 0;

  // Whether what the laser sees moves every step (the rig's target): then
  // each step's rays are cast at once, not on a thread beside the physics,
  // which would have to wait for them every step.
  virtual bool sceneryMovesEachStep() const { return false; }

  // Inside the measured part of the run (field) or the analysis window (rig).
  virtual bool measuring(double t_s) const = 0;
  virtual double soilDrag_n_s_per_m() const = 0;

  // What a stage records for its metrics and plots (null where it has none):
  // the field's stations along the travel, the rig's full-rate series.
  virtual const std::vector<StationRow>* stations() const { return nullptr; }
  virtual const RigSeries* rigSeries() const { return nullptr; }

  // Scenery for a renderer (null where a stage has none).
  virtual const FieldScene* fieldScene() const { return nullptr; }
  virtual const RigScene* rigScene() const { return nullptr; }
  virtual const world::Tractor* tractor() const { return nullptr; }
};

std::unique_ptr<Stage> makeFieldStage(const scenario::Scenario& s, world::PhysicsWorld& world);
std::unique_ptr<Stage> makeRigStage(const scenario::Scenario& s, world::PhysicsWorld& world);

}  // namespace rowsim::run
