#include "sim/run/simulation.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "sim/controller_link/controller_factory.hpp"
#include "sim/controller_link/controller_fault.hpp"
#include "sim/controller_link/controller_spec.hpp"
#include "sim/core/input_error.hpp"
#include "sim/core/seeds.hpp"
#include "sim/core/units.hpp"
#include "sim/model/robot_description.hpp"
#include "sim/os/fault_report.hpp"
#include "sim/run/metrics.hpp"
#include "sim/run/part_params.hpp"
#include "sim/world/collision_groups.hpp"

namespace rowsim::run {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The machine settles on its tyres (or the rig's slide) before t = 0 [s]:
// a time, so it lasts as long at every physics rate.
constexpr double kSettle_s = 0.5;

// The scanner's rays asked of the world, counted.
class WorldRays : public sensor::RaySource {
 public:
  WorldRays(world::PhysicsWorld& world, std::int64_t& count) : world_(world), count_(count) {}
  std::int64_t ask(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& direction_W,
                   double max_m) override {
    ++count_;
    return world_.askRay({origin_W, direction_W, max_m, world::kLaserSees});
  }
  RayAnswer answer(std::int64_t n) override { return world_.rayAnswer(n); }

 private:
  world::PhysicsWorld& world_;
  std::int64_t& count_;
};

// The shortest text that reads back as the same double ("0.4", not
// "0.40000000000000002"), so the configuration reads back exactly and stays readable.
std::string shortestText(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}
}  // namespace

std::string controllerConfig(const scenario::Scenario& s) {
  std::ostringstream config;
  // The rig's V-model is a groove to the controller, its crop model a row.
  const bool groove = s.sim.type == scenario::SimType::kRig
                          ? s.rig.target == scenario::RigTarget::kVModel
                          : s.field.target == scenario::FieldTarget::kGroove;
  config << "mode=" << (groove ? "groove" : "row")
         << ";mount_height_m=" << shortestText(mmToM(s.sensor.mount_height_mm))
         << ";deadband_mm=" << shortestText(s.controller.deadband_mm)
         << ";moving_average=" << s.controller.moving_average
         << ";gain_v_per_mm=" << shortestText(s.controller.gain_v_per_mm)
         << ";v_min_v=" << shortestText(s.hydraulics.v_min_v)
         << ";v_max_v=" << shortestText(s.hydraulics.v_max_v);
  if (!s.controller.extra.empty()) config << ";" << s.controller.extra;
  return config.str();
}

Simulation::Simulation(const scenario::Scenario& scenario, int threads,
                       const ControllerFactory& make_controller, SceneryViewer viewer)
    : scenario_(scenario),
      dt_s_(1.0 / scenario.sim.physics_rate_hz),
      world_(scenario.sim.solver_iterations),
      detected_world_y_m_(kNaN) {
  // Its meshes are imported in forked children: before the stage starts a
  // thread (a field's scenery worker).
  const model::RobotDescription urdf = model::loadRobotDescription(
      scenario_.resolve(scenario_.implement.urdf), scenario_.packageFolders());
  stage_ = scenario_.sim.type == scenario::SimType::kRig
               ? makeRigStage(scenario_, world_)
               : makeFieldStage(scenario_, world_, viewer);
  implement_ = std::make_unique<world::Implement>(world_, urdf, implementRoles(scenario_.implement),
                                                  stage_->mount());
  stage_->attach(*implement_);
  recorder_ = &stage_->recorder();
  valve_params_ = valveParams(scenario_.hydraulics);
  cylinder_params_ = cylinderParams(scenario_.hydraulics, scenario_.implement.stroke_mm);
  slide_friction_ = slideFriction(scenario_.implement);

  // Let the machine settle on its tyres (or its slide), then set the sensor
  // to its mounting height above the soil, as the operator does.
  // The valve is closed: the oil column holds the slide where it stands.
  const long settle_steps = std::lround(kSettle_s / dt_s_);
  hydraulics::lockAt(cylinder_state_, implement_->slidePosition_m());
  for (long i = 0; i < settle_steps; ++i) {
    applyCylinder(0.0);
    world_.step(dt_s_);
  }
  const Eigen::Vector3d p_S = implement_->X_WS().translation();
  implement_->raiseSensor(mmToM(scenario_.sensor.mount_height_mm) -
                          (p_S.z() - stage_->soilHeight_m(p_S.x(), p_S.y())));

  sensor::LaserParams laser = laserParams(scenario_.sensor);
  // The mirror motor runs before the run starts: where it stands at t = 0
  // is chance, and so is the moment the rig's plate is pulled within a face.
  laser.mirror.phase_rad =
      2.0 * kPi * static_cast<double>(streamSeed(scenario_.sim.seed, Stream::kMirrorPhase) >> 11) *
      0x1.0p-53;
  scanner_ = std::make_unique<sensor::LaserScanner>(
      laser, streamSeed(scenario_.sim.seed, Stream::kRangeNoise));
  laser_rays_ = std::make_unique<WorldRays>(world_, rays_);
  // A second CPU casts the laser's rays while this one steps the machine
  // (the thread starts with the first batch of rays, after the set-up has
  // forked).
  if (threads > 1 && !stage_->sceneryMovesEachStep()) {
    world_.castRaysOnThread();
    // Paced to the wall clock, a controller on the implement's computer
    // gets each face as it ends.
    faces_may_wait_ = !scenario_.sim.realtime;
  }
  controller_config_ = run::controllerConfig(scenario_);
  {
    const FaultContext context("controller " +
                               controller_link::controllerName(scenario_.controller) +
                               " (while it starts)");
    controller_ = make_controller
                      ? make_controller(controller_config_)
                      : controller_link::makeControllerLink(scenario_, controller_config_);
  }
  // Room for the planned run's trace rows (and a little more), so that the
  // loop does not copy them as they grow.
  trace_.reserve(static_cast<std::size_t>(std::ceil(recorder_->plannedDuration_s() *
                                                    scenario_.sim.trace_rate_hz * 1.05)) +
                 16);
  recordTrace();
}

// The stage's scenery (the terrain grids the world's heightfields read)
// goes before the world: no ray may be in flight then.
Simulation::~Simulation() { world_.settleRays(); }

const sensor::LaserScanner& Simulation::scanner() const {
  scanner_->settle(*laser_rays_);
  return *scanner_;
}

bool Simulation::finished() const { return recorder_->finished(time_s()); }

double Simulation::progress() const { return recorder_->progress(time_s()); }

// One physics step, t0 -> t0 + dt, as named phases in the order they run;
// each reads only what the world holds or what an earlier phase wrote.
void Simulation::step() {
  const double t0_s = time_s();
  const Eigen::Isometry3d X_WS0 = implement_->X_WS();
  driveStage(t0_s);
  const double no_load_speed_m_s = openValve(t0_s);
  pushSlide(no_load_speed_m_s);
  stepPhysics();
  const double t1_s = time_s();
  sweepLaser(t0_s, t1_s, X_WS0, implement_->X_WS());
  handleEndedFaces(false);
  keepScenery();
  recordStage(t0_s, t1_s);
  recordTrace();
  if (finished()) finishRun();
}

void Simulation::driveStage(double t0_s) { stage_->drive(t0_s, dt_s_); }

void Simulation::keepScenery() { stage_->keepScenery(); }

void Simulation::recordStage(double t0_s, double t1_s) {
  recorder_->record(t0_s, t1_s, voltage_v_);
}

double Simulation::openValve(double t0_s) {
  cylinder_speed_m_s_ = hydraulics::stepValve(valve_params_, valve_state_, t0_s, dt_s_);
  if (recorder_->measuring(t0_s)) {
    ++measured_steps_;
    if (std::abs(cylinder_speed_m_s_) >= valve_params_.max_speed_m_s * (1.0 - 1e-9))
      ++saturated_steps_;
  }
  return cylinder_speed_m_s_;
}

void Simulation::pushSlide(double no_load_speed_m_s) {
  implement_->applySoilDrag(stage_->soilDrag_n_s_per_m());
  applyCylinder(no_load_speed_m_s);
}

void Simulation::applyCylinder(double no_load_speed_m_s) {
  const double force_n = hydraulics::stepCylinder(
      cylinder_params_, cylinder_state_, no_load_speed_m_s, implement_->slidePosition_m(), dt_s_);
  implement_->actuateSlide(force_n, slide_friction_);
}

void Simulation::stepPhysics() {
  world_.step(dt_s_);
  ++steps_;
}

void Simulation::sweepLaser(double t0_s, double t1_s, const Eigen::Isometry3d& X_WS0,
                            const Eigen::Isometry3d& X_WS1) {
  const auto truth = [this](double t, const Eigen::Isometry3d& X_WS) {
    return recorder_->targetRelative_m(t, X_WS);
  };
  scanner_->sweep(t0_s, t1_s, X_WS0, X_WS1, *laser_rays_, truth);
  // A face that ended has its last rays cast while it waits.
  if (face_ends_.size() < scanner_->endedFaces()) world_.flushRays();
  while (face_ends_.size() < scanner_->endedFaces()) {
    face_ends_.push_back({X_WS1.translation().y(),
                          recorder_->measuring(scanner_->endedFaceEnd_s(face_ends_.size())),
                          trace_.size()});
  }
}

void Simulation::finishRun() {
  handleEndedFaces(true);
  // The last face is in: a controller in another process is told goodbye.
  controller_->finish();
}

void Simulation::handleEndedFaces(bool all) {
  while (scanner_->endedFaces() > 0) {
    // The next step's valve takes the commands whose dead time has passed
    // by its end, time_s() + dt; a step more of margin for rounding.
    if (!all && faces_may_wait_ &&
        scanner_->endedFaceEnd_s(0) + valve_params_.dead_time_s > time_s() + 2.0 * dt_s_) {
      return;
    }
    const FaceEnd end = face_ends_.front();
    face_ends_.pop_front();
    handleScan(scanner_->takeEndedFace(*laser_rays_), end);
  }
}

void Simulation::handleScan(const sensor::Scan& scan, const FaceEnd& end) {
  rg_samples_.clear();
  int valid = 0;
  for (const auto& s : scan.samples) {
    rg_samples_.push_back({s.t_s, s.angle_rad, s.range_m, s.valid ? 1 : 0});
    valid += s.valid ? 1 : 0;
  }
  const rg_scan rg{rg_samples_.data(), static_cast<uint32_t>(rg_samples_.size()),
                   static_cast<uint32_t>(scan.face), scan.t_end_s};
  rg_command command{};
  {
    const FaultContext context("controller " + controller_->name() + " (face " +
                               std::to_string(faces_.size()) + ")");
    command = controller_->step(rg);
  }
  checkCommand(command, faces_.size(), scan.t_end_s);
  hydraulics::commandVoltage(valve_state_, scan.t_end_s, command.voltage_v);
  voltage_v_ = command.voltage_v;

  FaceRow row{};
  row.face = scan.face;
  row.t_s = scan.t_end_s;
  row.samples = static_cast<int>(scan.samples.size());
  row.valid = valid;
  row.found = command.target_found != 0;
  row.detected_y_m = row.found ? command.target_y_m : 0.0;
  row.voltage_v = command.voltage_v;
  row.in_run = end.in_run;
  row.truth_y_m = kNaN;
  if (row.found) {
    // Truth where the beam crossed the detected position: the sample whose
    // lateral reach y = L sin(alpha) lies nearest to it (scans are skewed).
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : scan.samples) {
      if (!s.valid) continue;
      const double gap = std::abs(s.range_m * std::sin(s.angle_rad) - row.detected_y_m);
      if (gap < best) {
        best = gap;
        row.truth_y_m = s.truth_y_m;
      }
    }
    detected_world_y_m_ = end.sensor_y_m + row.detected_y_m;
  } else {
    detected_world_y_m_ = kNaN;
  }
  faces_.push_back(row);
  // The trace rows recorded while the face waited show its command.
  for (std::size_t i = end.trace_row; i < trace_.size(); ++i) {
    trace_[i].voltage_v = voltage_v_;
    trace_[i].detected_y_m = detected_world_y_m_;
  }
}

void Simulation::checkCommand(const rg_command& command, std::size_t face, double t_s) const {
  const char* what = !std::isfinite(command.voltage_v)    ? "voltage_v"
                     : !std::isfinite(command.target_y_m) ? "target_y_m"
                                                          : nullptr;
  if (what == nullptr) return;
  std::ostringstream when;
  when << "at face " << face << ", t = " << t_s << " s";
  std::ostringstream message;
  message << "returned a non-finite " << what << " ("
          << (what[0] == 'v' ? command.voltage_v : command.target_y_m)
          << "); the run is stopped, no results";
  throw controller_link::ControllerFault(controller_->name(), when.str(), message.str());
}

void Simulation::recordTrace() {
  const double t = time_s();
  if (std::floor(t * scenario_.sim.trace_rate_hz + 1e-9) < static_cast<double>(next_trace_)) return;
  ++next_trace_;
  const Eigen::Isometry3d X_WS = implement_->X_WS();
  TraceRow row{};
  row.t_s = t;
  recorder_->fillTrace(t, X_WS, row);
  row.implement_y_m = X_WS.translation().y();
  row.detected_y_m = detected_world_y_m_;
  row.voltage_v = voltage_v_;
  row.slide_m = implement_->slidePosition_m();
  row.cylinder_speed_m_s = cylinder_speed_m_s_;
  trace_.push_back(row);
}

nlohmann::json Simulation::metrics() const { return computeMetrics(*this); }

nlohmann::json Simulation::controllerSummary() const {
  nlohmann::json summary = controller_->summary();
  summary["config"] = controller_config_;
  return summary;
}

}  // namespace rowsim::run
