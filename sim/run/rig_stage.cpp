// The indoor test rig (thesis 6.2.2.1): the implement model hangs on its
// slide from a fixed frame; a cardboard V-model lies under the sensor and
// moves instead of the tractor.
//   step:       two V-models side by side, the step distance apart, under a
//               plate with two windows. Pulling the plate along the travel
//               direction closes the first window over the first V-model and
//               opens the second over the second one: the target jumps by the
//               step distance, and in between the sensor sees flat plate.
//   crank:      one V-model moved sideways sinusoidally by a crank.
//   trajectory: one V-model moved sideways along a CSV trajectory.

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "sim/core/input_error.hpp"
#include "sim/core/seeds.hpp"
#include "sim/core/units.hpp"
#include "sim/field/plant_field.hpp"
#include "sim/geometry/triangle_mesh.hpp"
#include "sim/input/csv_table.hpp"
#include "sim/run/stage.hpp"
#include "sim/world/collision_groups.hpp"
#include "sim/world/rig_models.hpp"

namespace rowsim::run {
namespace {

// Slide frame above the board; the sensor is then set to its height.
constexpr double kFrameHeight_m = 0.6;
// V-model board: covers the +-180 mm window plus the crank stroke.
constexpr double kBoardHalfWidth_m = 0.40;
constexpr double kBoardHalfLength_m = 0.20;
// Sliding plate (its drawing is not in the thesis; sizes chosen so that
// one window shows one V-model whole and nothing of its neighbour):
constexpr double kWindowLength_m = 0.040;  // window along travel
constexpr double kWindowGap_m = 0.040;     // solid plate between the two windows along travel
constexpr double kWindowMargin_m = 0.010;  // window wider than the V-model on each side
constexpr double kPlateHeight_m = 0.003;   // plate thickness over the board

class RigStage final : public Stage, public StageRecorder {
 public:
  RigStage(const scenario::Scenario& s, world::PhysicsWorld& world) : s_(s), world_(world) {
    if (s.rig.motion == scenario::RigMotion::kStep &&
        std::abs(s.rig.step_mm) < s.rig.v_model_width_mm) {
      throw InputError(s.source.empty() ? "scenario" : s.source.string(),
                       "rig.step_mm: |step| must be at least rig.v_model_width_mm (" +
                           std::to_string(s.rig.v_model_width_mm) +
                           " mm): the two V-models lie side by side");
    }
    if (s.rig.motion == scenario::RigMotion::kTrajectory) {
      trajectory_ = readInterpolationTable(s.resolve(s.rig.trajectory_csv), "t_s, target_y_m");
    }
    Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
    X_WF.translation() = Eigen::Vector3d(0, 0, kFrameHeight_m);
    frame_ = world.addFixedMachineBody(X_WF);
    X_W_F_ = X_WF;
  }

  world::ImplementMount mount() override {
    world::ImplementMount m;
    m.carrier = frame_;
    m.X_CarrierCom_F = Eigen::Isometry3d::Identity();
    m.X_WF = X_W_F_;
    m.stroke_m = mmToM(s_.implement.stroke_mm);
    m.sensor_lateral_offset_m = s_.sensorLateralOffset_m();
    return m;
  }

  void attach(world::Implement& implement) override {
    implement_ = &implement;
    const Eigen::Vector3d p_S = implement.X_WS().translation();
    scan_x_m_ = p_S.x();
    sensor_y0_m_ = p_S.y();
    const double v_width_m = mmToM(s_.rig.v_model_width_mm);
    const double v_depth_m = mmToM(s_.rig.v_model_depth_mm);
    const world::Rect board{-kBoardHalfLength_m, kBoardHalfLength_m, -kBoardHalfWidth_m,
                            kBoardHalfWidth_m};
    if (s_.rig.motion == scenario::RigMotion::kStep) {
      step_m_ = mmToM(s_.rig.step_mm);
      const auto board_mesh = world::vModelBoard({0.0, step_m_}, v_width_m, v_depth_m, board);
      board_ = world_.addKinematicMesh(board_mesh, world::kRigTargetGroup, atBoard(0.0));
      scene_.props.push_back({board_mesh, atBoard(0.0), false});
      const double half_open_y = 0.5 * v_width_m + kWindowMargin_m;
      plate_travel_m_ = kWindowLength_m + kWindowGap_m;
      const world::Rect first{-0.5 * kWindowLength_m, 0.5 * kWindowLength_m, -half_open_y,
                              half_open_y};
      const world::Rect second{first.x_min_m - plate_travel_m_, first.x_max_m - plate_travel_m_,
                               step_m_ - half_open_y, step_m_ + half_open_y};
      const world::Rect outline{-kBoardHalfLength_m - plate_travel_m_, kBoardHalfLength_m,
                                -kBoardHalfWidth_m, kBoardHalfWidth_m};
      const auto plate_mesh = world::plateWithWindows(outline, {first, second}, kPlateHeight_m);
      plate_ = world_.addKinematicMesh(plate_mesh, world::kRigTargetGroup, atBoard(0.0));
      scene_.props.push_back({plate_mesh, atBoard(0.0), true});
    } else {
      const auto board_mesh = s_.rig.target == scenario::RigTarget::kCropModel
                                  ? cropModel(board)
                                  : world::vModelBoard({0.0}, v_width_m, v_depth_m, board);
      board_ =
          world_.addKinematicMesh(board_mesh, world::kRigTargetGroup, atBoard(targetMotion_m(0.0)));
      scene_.props.push_back({board_mesh, atBoard(targetMotion_m(0.0)), false});
    }
  }

  double soilHeight_m(double, double) const override { return 0.0; }  // the board's top

  void drive(double t_s, double dt_s) override {
    // Kinematic props take the pose of the step's end, which is when the
    // laser's rays of this step are cast.
    const double t_end = t_s + dt_s;
    // The moving prop is the last one attach() added: the plate, or the V-model.
    RigScene::Prop& moving = scene_.props.back();
    moving.X_WM = plate_ ? atBoard(0.0, platePosition_m(t_end)) : atBoard(targetMotion_m(t_end));
    world_.setKinematicPose(plate_ ? plate_ : board_, moving.X_WM);
  }
  StageRecorder& recorder() override { return *this; }

  void record(double, double t1_s, double voltage_v) override {
    series_.t_s.push_back(t1_s);
    series_.target_y_m.push_back(targetY_m(t1_s));
    series_.implement_y_m.push_back(implement_->X_WS().translation().y());
    series_.voltage_v.push_back(voltage_v);
  }

  bool finished(double t_s) const override { return t_s >= duration_s(); }
  bool sceneryMovesEachStep() const override { return true; }
  double plannedDuration_s() const override { return duration_s(); }
  double progress(double t_s) const override { return std::clamp(t_s / duration_s(), 0.0, 1.0); }

  double targetRelative_m(double t_s, const Eigen::Isometry3d& X_WS) const override {
    const double visible_y = visibleTarget_m(t_s);
    if (std::isnan(visible_y)) return visible_y;
    return visible_y - X_WS.translation().y();
  }
  // The rig does not travel: the trace's distance stays 0.
  void fillTrace(double t_s, const Eigen::Isometry3d&, TraceRow& row) const override {
    row.target_y_m = targetY_m(t_s);
    row.tractor_y_m = X_W_F_.translation().y();
    row.tractor_nominal_y_m = X_W_F_.translation().y();
  }

  bool measuring(double t_s) const override {
    const bool crank = s_.rig.motion == scenario::RigMotion::kCrank;
    return !crank || t_s >= s_.rig.settle_cycles / s_.rig.frequency_hz;
  }
  double soilDrag_n_s_per_m() const override { return 0.0; }  // the rig's model runs in the air
  const RigSeries* rigSeries() const override { return &series_; }
  const RigScene* rigScene() const override { return &scene_; }

 private:
  // The V-model under the sensor [m, world y]: the step's second one from its time on.
  double targetY_m(double t_s) const {
    if (plate_) return t_s >= s_.rig.step_time_s ? sensor_y0_m_ + step_m_ : sensor_y0_m_;
    return sensor_y0_m_ + targetMotion_m(t_s);
  }
  // Chapter 4's crop model: a replica soybean plant standing on the
  // table, made by the field's plant model from the field.* plant keys
  // (its height, leaf span, stage and leaflet mesh; no scatter, no size
  // variation, no stage spread: a replica is the nominal plant of its
  // stage, and its leaves scatter in size and angle only as
  // rig.crop_model_leaf_scatter says, none by default), its stem at the
  // board's origin, under the scan line. In the board's frame [m].
  geometry::TriangleMesh cropModel(const world::Rect& board) const {
    geometry::TriangleMesh mesh = world::vModelBoard({}, 0.0, 0.0, board);
    field::PlantFieldSpec spec;
    spec.row_offsets_m = {0.0};
    spec.x_begin_m = 0.0;
    spec.x_end_m = 0.5 * mmToM(s_.field.plant_spacing_mm);  // one slot
    spec.spacing_m = mmToM(s_.field.plant_spacing_mm);
    spec.scatter_along_m = 0.0;
    spec.scatter_across_m = 0.0;
    spec.gap_probability = 0.0;
    spec.height_m = mmToM(s_.field.plant_height_mm);
    spec.leaf_width_m = mmToM(s_.field.leaf_width_mm);
    spec.size_variation = 0.0;
    spec.stage = s_.field.plant_stage;
    spec.stage_spread = 0.0;
    spec.leaf_scatter_share = s_.rig.crop_model_leaf_scatter;
    spec.leaflet_mesh = s_.resolve(s_.field.leaflet_mesh);
    const field::PlantGenerator replica(spec, streamSeed(s_.sim.seed, Stream::kPlants));
    for (field::Plant plant : replica.plantsIn(-1.0, 1.0, [](double, double) { return 0.0; })) {
      turnAcrossTheScan(plant);
      geometry::appendMesh(mesh, plant.mesh_W);
    }
    return mesh;
  }

  // As the thesis's operator set a replica down, its leaves across the
  // laser's line: the plant is turned about its stem until its canopy's
  // long horizontal axis (the principal axis of its vertices seen from
  // above) lies across the row, along y.
  static void turnAcrossTheScan(field::Plant& plant) {
    Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
    for (const Eigen::Vector3d& v : plant.mesh_W.vertices_m) {
      const Eigen::Vector2d d = (v - plant.base_W).head<2>();
      spread += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> axes(spread);
    const Eigen::Vector2d longest = axes.eigenvectors().col(1);
    const double turn_rad = 0.5 * kPi - std::atan2(longest.y(), longest.x());
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(turn_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (Eigen::Vector3d& v : plant.mesh_W.vertices_m) v = plant.base_W + R * (v - plant.base_W);
  }

  Eigen::Isometry3d atBoard(double y_m, double x_m = 0.0) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(scan_x_m_ + x_m, sensor_y0_m_ + y_m, 0.0);
    return X;
  }
  double platePosition_m(double t_s) const {
    return std::clamp((t_s - s_.rig.step_time_s) * s_.rig.plate_speed_m_s, 0.0, plate_travel_m_);
  }
  // The V-model's lateral position for crank and trajectory [m, from the sensor's start].
  double targetMotion_m(double t_s) const {
    if (trajectory_) return trajectory_->at(t_s);
    return mmToM(s_.rig.crank_amplitude_mm) * std::sin(2.0 * kPi * s_.rig.frequency_hz * t_s);
  }
  // The V-model the sensor can see [m, world y], NaN when the plate covers both.
  double visibleTarget_m(double t_s) const {
    if (!plate_) return sensor_y0_m_ + targetMotion_m(t_s);
    const double p = platePosition_m(t_s);
    if (std::abs(p) < 0.5 * kWindowLength_m) return sensor_y0_m_;
    if (std::abs(p - plate_travel_m_) < 0.5 * kWindowLength_m) return sensor_y0_m_ + step_m_;
    return std::numeric_limits<double>::quiet_NaN();
  }
  double duration_s() const {
    if (s_.rig.motion == scenario::RigMotion::kCrank) {
      return (s_.rig.settle_cycles + s_.rig.cycles) / s_.rig.frequency_hz;
    }
    if (trajectory_) return std::min(s_.rig.duration_s, trajectory_->x.back());
    return s_.rig.duration_s;
  }

  const scenario::Scenario& s_;
  world::PhysicsWorld& world_;
  btRigidBody* frame_ = nullptr;
  btRigidBody* board_ = nullptr;
  btRigidBody* plate_ = nullptr;
  Eigen::Isometry3d X_W_F_;
  std::optional<InterpolationTable> trajectory_;
  world::Implement* implement_ = nullptr;
  RigScene scene_;
  RigSeries series_;
  double scan_x_m_ = 0;
  double sensor_y0_m_ = 0;
  double step_m_ = 0;
  double plate_travel_m_ = 0;
};

}  // namespace

std::unique_ptr<Stage> makeRigStage(const scenario::Scenario& s, world::PhysicsWorld& world) {
  return std::make_unique<RigStage>(s, world);
}

}  // namespace rowsim::run
