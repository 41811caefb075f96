#pragma once
// One rowsim run: the Bullet world, the stage (field or rig), the implement
// on its slide, the valve, the laser scanner and the controller behind its
// plugin ABI. The simulator owns time: every step is a fixed physics step
// and nothing reads a clock, so the same scenario and seed give the same
// results bit for bit.
//
// One step() (one physics step dt from t0 to t1 = t0 + dt) is these phases,
// in this order (simulation.cpp, each a function):
//   driveStage     the stage acts: the driver steers and throttles the tractor
//                  (the rig moves its target). Reads the poses at t0.
//   openValve      the valve takes the commands whose dead time has passed:
//                  its no-load flow as a cylinder speed; counts the steps at
//                  its rated flow. Reads the valve's command queue.
//   pushSlide      soil drag on the implement, then the cylinder's oil column
//                  turns that flow into the force on the piston, against the
//                  slide's friction. Reads the slide's position and speed now.
//   stepPhysics    Bullet steps by dt (one substep, passed explicitly).
//   sweepLaser     the laser asks the rays of the samples of (t0, t1], each at
//                  its own time and pose (in a field they are cast on a thread
//                  beside the physics); notes each face that ended.
//   handleEndedFaces  each ended face, its rays answered, goes to the
//                  controller; its voltage is commanded at the face's end (the
//                  dead time runs from then). With the rays on their own
//                  thread a face may wait for them, and the controller, as long
//                  as its command cannot have reached the spool: the trace
//                  rows recorded meanwhile are brought up to date then, so the
//                  results are the same bit for bit.
//   keepScenery    the scenery follows the machine: a field's tiles made
//                  ahead and dropped behind (Stage). Reads the poses at t1.
//   recordStage    the stage's recorder reads the world at t1: the field's
//                  stations and travel, the rig's series (StageRecorder).
//   recordTrace    a trace row at the trace rate.
//   finishRun      (after the last step) the last faces, the controller's goodbye.

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/controller_link/controller_link.hpp"
#include "sim/hydraulics/cylinder.hpp"
#include "sim/hydraulics/valve.hpp"
#include "sim/run/records.hpp"
#include "sim/run/stage.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/sensor/laser_scanner.hpp"
#include "sim/world/implement.hpp"
#include "sim/world/physics_world.hpp"

namespace rowsim::run {

// Makes the run's controller link from its rowguide.h configuration string,
// in place of the one the scenario's controller keys ask for (a controller
// written in Python, sim/python).
using ControllerFactory =
    std::function<std::unique_ptr<controller_link::ControllerLink>(const std::string& config)>;

class Simulation {
 public:
  // threads: how many the run may use [-, >= 1]. With 2 or more, a field's
  // laser rays are cast on a second thread while this one steps the
  // machine; the results are the same bit for bit (RayQueue).
  // make_controller: empty, the controller the scenario names.
  // viewer: kRenderer where a renderer draws the run, so that a field keeps
  // the renderer's view ahead (field_scene.hpp); the results are the same.
  explicit Simulation(const scenario::Scenario& scenario, int threads = 1,
                      const ControllerFactory& make_controller = {},
                      SceneryViewer viewer = SceneryViewer::kPhysics);
  ~Simulation();

  void step();
  bool finished() const;
  double time_s() const { return static_cast<double>(steps_) * dt_s_; }
  double progress() const;
  std::int64_t steps() const { return steps_; }
  std::int64_t raysCast() const { return rays_; }
  // Share of the measured run's steps in which the cylinder ran at the
  // valve's rated flow (the speed limit) [-].
  double valveSaturatedFraction() const {
    return measured_steps_ > 0 ? static_cast<double>(saturated_steps_) / measured_steps_ : 0.0;
  }

  // The metrics of the run so far (complete once finished()).
  nlohmann::json metrics() const;

  const std::vector<TraceRow>& trace() const { return trace_; }
  const std::vector<FaceRow>& faces() const { return faces_; }

  // For renderers (read only).
  const scenario::Scenario& scenario() const { return scenario_; }
  // What the stage recorded and tells of the run (read only).
  const StageRecorder& stage() const { return *recorder_; }
  const world::Implement& implement() const { return *implement_; }
  // The scanner with its face in progress complete so far (the rays cast
  // beside the physics are waited for: what they answer does not depend on
  // when they are read, so this changes nothing the run computes).
  const sensor::LaserScanner& scanner() const;
  double voltage_v() const { return voltage_v_; }
  const std::string& controllerConfig() const { return controller_config_; }
  // For summary.json: the controller's transport and identity, its
  // configuration string and the round-trip timing of its faces.
  nlohmann::json controllerSummary() const;
  double dt_s() const { return dt_s_; }
  // The Bullet world itself, for benchmarks that time its work alone.
  world::PhysicsWorld& physics() { return world_; }

 private:
  // What a face's records take from the step its sweep ended in, kept
  // while the face waits for its rays.
  struct FaceEnd {
    double sensor_y_m;      // the sensor's position then [m, world y]
    bool in_run;            // recorder_->measuring(the face's end)
    std::size_t trace_row;  // the first trace row recorded since
  };
  // Hands the ended faces to the controller: all of them, or (`all` false,
  // faces_may_wait_) those whose command could reach the spool in the next
  // step.
  void handleEndedFaces(bool all);
  void handleScan(const sensor::Scan& scan, const FaceEnd& end);
  // The phases of step(), in order (the file's top comment).
  void driveStage(double t0_s);
  // Returns the valve's no-load piston speed [m/s, +left].
  double openValve(double t0_s);
  void pushSlide(double no_load_speed_m_s);
  // The cylinder's force from the valve's flow (no-load piston speed
  // [m/s, +left]) on the slide, for the coming physics step.
  void applyCylinder(double no_load_speed_m_s);
  void stepPhysics();
  // X_WS0, X_WS1: the sensor's pose at t0_s and t1_s [world].
  void sweepLaser(double t0_s, double t1_s, const Eigen::Isometry3d& X_WS0,
                  const Eigen::Isometry3d& X_WS1);
  void keepScenery();
  void recordStage(double t0_s, double t1_s);
  void finishRun();
  // Throws naming the controller, the face and the time when a command holds
  // a non-finite number: it must never reach the valve or the results.
  void checkCommand(const rg_command& command, std::size_t face, double t_s) const;
  void recordTrace();

  scenario::Scenario scenario_;
  double dt_s_;
  std::int64_t steps_ = 0;
  std::int64_t rays_ = 0;
  std::int64_t measured_steps_ = 0;   // steps inside the measured run
  std::int64_t saturated_steps_ = 0;  // of those, with the valve at its rated flow
  world::PhysicsWorld world_;
  std::unique_ptr<Stage> stage_;
  StageRecorder* recorder_ = nullptr;  // the stage's, from attach on
  std::unique_ptr<world::Implement> implement_;
  std::unique_ptr<sensor::RaySource> laser_rays_;  // the scanner's rays, through world_
  std::unique_ptr<sensor::LaserScanner> scanner_;
  std::deque<FaceEnd> face_ends_;  // of the scanner's ended faces, oldest first
  bool faces_may_wait_ = false;
  std::string controller_config_;
  std::unique_ptr<controller_link::ControllerLink> controller_;
  hydraulics::ValveParams valve_params_;
  hydraulics::ValveState valve_state_;
  hydraulics::CylinderParams cylinder_params_;
  hydraulics::CylinderState cylinder_state_;
  world::SlideFriction slide_friction_;
  double cylinder_speed_m_s_ = 0;
  double voltage_v_ = 0;
  double detected_world_y_m_;
  std::int64_t next_trace_ = 0;
  std::vector<TraceRow> trace_;
  std::vector<FaceRow> faces_;
  std::vector<rg_sample> rg_samples_;  // reused buffer for the controller's scan
};

// The controller configuration string the scenario asks for (rowguide.h keys).
std::string controllerConfig(const scenario::Scenario& s);

}  // namespace rowsim::run
