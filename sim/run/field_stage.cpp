// A field run: the tractor drives the row at the scenario's speed, weaving
// as its driver does; the implement on its slide follows the groove or the
// soybean row. Stations every station_spacing_m of travel give the thesis's
// RMS and largest offsets.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "sim/core/input_error.hpp"
#include "sim/core/seeds.hpp"
#include "sim/core/units.hpp"
#include "sim/driver/driver.hpp"
#include "sim/driver/throttle.hpp"
#include "sim/driver/weave.hpp"
#include "sim/field/terrain.hpp"
#include "sim/input/csv_table.hpp"
#include "sim/model/robot_description.hpp"
#include "sim/run/field_scene.hpp"
#include "sim/run/field_scenery.hpp"
#include "sim/run/field_specs.hpp"
#include "sim/run/part_params.hpp"
#include "sim/run/stage.hpp"
#include "sim/run/station_sampler.hpp"
#include "sim/sensor/laser_reach.hpp"
#include "sim/world/collision_groups.hpp"
#include "sim/world/tractor.hpp"

namespace rowsim::run {
namespace {

constexpr double kStartX_m = 2.0;  // rear axle at the start: leaves room for the implement behind
constexpr double kAcceleration_m_s2 = 0.5;  // the driver pulls away gently
// A run taking this many times its planned duration, plus the time to pull
// away, has stalled (stuck on the terrain, too little drive force): end it.
constexpr double kStallDurationFactor = 3.0;
constexpr double kStallGrace_s = 10.0;
// Around the start point, the ground the tractor is set down above [m]:
// from its front axle (ahead) to its rear axle (behind), its track across.
constexpr double kFootprintHalfLength_m = 2.0;
constexpr double kFootprintHalfWidth_m = 0.8;

// How far ahead of the machine's foremost point (its rear axle, or the
// sensor) the physics asks of the ground [m, along the tractor's x]: to the
// front edge of the foremost tyre, or the laser fan's farthest ray, and
// kSceneryMargin_m beyond.
double physicsReachAhead_m(const world::TractorGeometry& tractor,
                           const sensor::LaserParams& laser) {
  double reach_m = sensor::LaserFan(laser).radius_m();
  for (const world::WheelGeometry& wheel : tractor.wheels) {
    reach_m = std::max(reach_m, wheel.p_C_m.x() + wheel.radius_m);
  }
  return reach_m + kSceneryMargin_m;
}

// The tyres stand on the live tiles' terrain (beyond them, on the nearest
// tile's edge).
class SceneGround : public world::GroundSurface {
 public:
  explicit SceneGround(const FieldScene& scene) : scene_(scene) {}
  double height_m(double x_m, double y_m) const override { return scene_.heightAt(x_m, y_m); }

 private:
  const FieldScene& scene_;
};

class FieldStage final : public Stage, public StageRecorder {
 public:
  FieldStage(const scenario::Scenario& s, world::PhysicsWorld& world, SceneryViewer viewer)
      : s_(s),
        world_(world),
        stations_(kStartX_m + s.tractor.run_up_m, s.tractor.run_length_m, s.sim.station_spacing_m) {
    // Its meshes are imported in forked children: before the scenery's
    // worker thread starts (prepare).
    const model::RobotDescription urdf =
        model::loadRobotDescription(s.resolve(s.tractor.urdf), s.packageFolders());
    FieldSpecs specs = fieldSpecs(s);
    scene_.line = specs.line;
    scene_.terrain = specs.terrain;
    sensor_offset_m_ = s.sensorLateralOffset_m();

    run_start_x_m_ = kStartX_m + s.tractor.run_up_m;
    run_end_x_m_ = run_start_x_m_ + s.tractor.run_length_m;
    makeDriverPath();

    // On the driver's path at the start, level, as high as the ground
    // beneath the tractor's wheels stands (a measured terrain slopes). Its
    // tyres first ask for the ground in the first step, on the tiles.
    Eigen::Isometry3d X_W_ground = Eigen::Isometry3d::Identity();
    const double start_y_m = pathY_m(kStartX_m);
    double ground_z_m = -std::numeric_limits<double>::infinity();
    for (const double dx_m : {-kFootprintHalfLength_m, 0.0, kFootprintHalfLength_m}) {
      for (const double dy_m : {-kFootprintHalfWidth_m, 0.0, kFootprintHalfWidth_m}) {
        ground_z_m = std::max(
            ground_z_m, field::baseHeight_m(scene_.terrain, kStartX_m + dx_m, start_y_m + dy_m));
      }
    }
    X_W_ground.translation() = Eigen::Vector3d(kStartX_m, start_y_m, ground_z_m);
    tractor_.emplace(world, urdf, tractorRoles(s.tractor), ground_, X_W_ground);

    const sensor::LaserParams laser = laserParams(s.sensor);
    const double physics_ahead_m = physicsReachAhead_m(tractor_->geometry(), laser);
    const double ahead_m = viewer == SceneryViewer::kRenderer
                               ? std::max(kViewAhead_m, physics_ahead_m)
                               : physics_ahead_m;
    try {
      scenery_.emplace(tiledField(s, std::move(specs)), scene_, world_, laser, ahead_m);
      scenery_->prepare(kStartX_m);
    } catch (const std::invalid_argument& e) {
      throw InputError(s.source.empty() ? "scenario" : s.source.string(),
                       std::string("field: ") + e.what());
    }

    driver_params_.lookahead_m = s.driver.lookahead_m;
    driver_params_.reaction_time_s = s.driver.reaction_time_s;
    driver_params_.wheelbase_m = tractor_->geometry().wheelbase_m;
    driver_params_.max_steer_rad = s.tractor.max_steer_deg * kRadPerDeg;
    driver_params_.steer_rate_rad_s = s.tractor.steer_rate_deg_s * kRadPerDeg;
    throttle_params_.set_speed_m_s = s.tractor.speed_m_s;
    throttle_params_.acceleration_m_s2 = kAcceleration_m_s2;
  }

  world::ImplementMount mount() override {
    world::ImplementMount m;
    m.carrier = tractor_->body();
    Eigen::Isometry3d X_CF = Eigen::Isometry3d::Identity();
    X_CF.translation() = tractor_->geometry().p_C_hitch_m;
    m.X_CarrierCom_F = tractor_->X_Com_C() * X_CF;
    m.X_WF = tractor_->X_WC() * X_CF;
    m.stroke_m = mmToM(s_.implement.stroke_mm);
    m.sensor_lateral_offset_m = sensor_offset_m_;
    return m;
  }

  void attach(world::Implement& implement) override {
    implement_ = &implement;
    notePose();  // the trace's t = 0 row and the progress start from the start pose
  }

  // The mean soil level: flat, or the measured surface.
  double soilHeight_m(double x_m, double y_m) const override {
    return field::baseHeight_m(scene_.terrain, x_m, y_m);
  }

  void drive(double t_s, double dt_s) override {
    scenery_->admitPlantsNear(implement_->X_WS());
    const Eigen::Isometry3d X_WC = tractor_->X_WC();
    const driver::DriverView view{X_WC.translation().x(), X_WC.translation().y(),
                                  tractor_->heading_rad()};
    const double steer_rad = driver::stepDriver(driver_params_, driver_state_, t_s, dt_s, view,
                                                [this](double x) { return pathY_m(x); });
    const double mass_kg = tractor_->geometry().mass_kg + implement_->mass_kg();
    const double force_n = driver::stepThrottle(throttle_params_, throttle_state_, t_s, dt_s,
                                                tractor_->forwardSpeed_m_s(), mass_kg);
    tractor_->drive(steer_rad, force_n);
  }

  // The tiles from behind the rearmost to ahead of the foremost of the
  // tractor and the sensor.
  void keepScenery() override {
    const double x_tractor_m = tractor_->X_WC().translation().x();
    const double x_sensor_m = implement_->X_WS().translation().x();
    scenery_->keep(std::min(x_tractor_m, x_sensor_m), std::max(x_tractor_m, x_sensor_m));
  }
  StageRecorder& recorder() override { return *this; }

  void record(double, double t1_s, double) override {
    const Eigen::Isometry3d X_WC = tractor_->X_WC();
    const Eigen::Isometry3d X_WS = implement_->X_WS();
    const double x = X_WC.translation().x();
    const double tractor_offset = X_WC.translation().y() - nominalY_m(x);
    const double implement_offset =
        X_WS.translation().y() - scene_.line.y_m(X_WS.translation().x());
    stations_.add(x, t1_s, tractor_offset, implement_offset);
    notePose();
  }

  bool finished(double t_s) const override {
    // Ends after the last station, or if the tractor has plainly stalled.
    return stations_.complete() ||
           t_s > kStallDurationFactor * expectedDuration_s() + kStallGrace_s;
  }
  double plannedDuration_s() const override { return expectedDuration_s(); }
  double progress(double) const override {
    return std::clamp(
        (distance_m_ + s_.tractor.run_up_m) / (s_.tractor.run_length_m + s_.tractor.run_up_m), 0.0,
        1.0);
  }

  double targetRelative_m(double, const Eigen::Isometry3d& X_WS) const override {
    const Eigen::Vector3d p = X_WS.translation();
    const Eigen::Vector3d on_line(p.x(), scene_.line.y_m(p.x()), p.z());
    return (on_line - p).dot(X_WS.linear().col(1));
  }
  void fillTrace(double, const Eigen::Isometry3d& X_WS, TraceRow& row) const override {
    row.target_y_m = scene_.line.y_m(X_WS.translation().x());
    row.distance_m = distance_m_;
    row.tractor_y_m = tractor_y_m_;
    row.tractor_nominal_y_m = tractor_nominal_y_m_;
  }

  bool measuring(double) const override {
    return distance_m_ >= 0 && distance_m_ <= s_.tractor.run_length_m;
  }
  double soilDrag_n_s_per_m() const override { return s_.implement.soil_drag_n_s_per_m; }
  const std::vector<StationRow>* stations() const override { return &stations_.stations(); }
  const FieldScene* fieldScene() const override { return &scene_; }
  const world::Tractor* tractor() const override { return &*tractor_; }

 private:
  double nominalY_m(double x) const { return scene_.line.y_m(x) - sensor_offset_m_; }
  // The tractor's travel and offsets now, for the trace and the progress.
  void notePose() {
    const Eigen::Isometry3d X_WC = tractor_->X_WC();
    const double x = X_WC.translation().x();
    distance_m_ = x - run_start_x_m_;
    tractor_y_m_ = X_WC.translation().y();
    tractor_nominal_y_m_ = nominalY_m(x);
  }
  double pathY_m(double x) const {
    if (replay_) return nominalY_m(x) + replay_->at(x - run_start_x_m_);
    return nominalY_m(x) + weave_->y_m(x);
  }
  double expectedDuration_s() const {
    return (s_.tractor.run_up_m + s_.tractor.run_length_m) / s_.tractor.speed_m_s;
  }

  void makeDriverPath() {
    if (s_.driver.mode == scenario::DriverMode::kReplay) {
      replay_ =
          readInterpolationTable(s_.resolve(s_.driver.track_csv), "distance_m, lateral_offset_m");
      return;
    }
    driver::WeaveParams weave;
    weave.rms_m = mmToM(s_.driver.weave_rms_mm);
    weave.correlation_m = s_.driver.weave_correlation_m;
    weave.drift_fraction = s_.driver.drift_fraction;
    weave_ =
        driver::makeWeave(weave, 0.0, s_.field.length_m + s_.driver.lookahead_m, run_start_x_m_,
                          run_end_x_m_, streamSeed(s_.sim.seed, Stream::kWeave));
  }

  const scenario::Scenario& s_;
  world::PhysicsWorld& world_;
  FieldScene scene_;
  SceneGround ground_{scene_};           // what the tyres stand on: the live tiles' terrain
  std::optional<FieldScenery> scenery_;  // after scene_ and ground_: makes and drops scene_'s tiles
  double sensor_offset_m_ = 0;
  double run_start_x_m_ = 0;
  double run_end_x_m_ = 0;
  std::optional<driver::LateralProfile> weave_;
  std::optional<InterpolationTable> replay_;
  std::optional<world::Tractor> tractor_;
  world::Implement* implement_ = nullptr;
  driver::DriverParams driver_params_;
  driver::DriverState driver_state_;
  driver::ThrottleParams throttle_params_;
  driver::ThrottleState throttle_state_;
  StationSampler stations_;
  double distance_m_ = 0;
  double tractor_y_m_ = 0;
  double tractor_nominal_y_m_ = 0;
};

}  // namespace

std::unique_ptr<Stage> makeFieldStage(const scenario::Scenario& s, world::PhysicsWorld& world,
                                      SceneryViewer viewer) {
  return std::make_unique<FieldStage>(s, world, viewer);
}

}  // namespace rowsim::run
