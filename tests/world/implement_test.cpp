// Tests of sim/world/implement: the side-shift implement built from its URDF
// and hung on the rig's fixed frame. The cylinder drives the slide at the
// valve's speed until an end stop holds it at +-stroke; with zero speed and
// the relief valve's force it holds its place against a load.

#include "sim/world/implement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/model/robot_description.hpp"
#include "sim/world/physics_world.hpp"

namespace rowsim::world {
namespace {

constexpr int kSolverIterations = 10;  // sim.solver_iterations's scenario default [-]

constexpr double kDt_s = 0.001;     // the simulator's physics step
constexpr double kStroke_m = 0.15;  // slide end stops at +-150 mm
// 14 MPa relief pressure on the double-rod cylinder's annulus, 40 mm bore
// and 22 mm rod: 14e6 Pa * pi / 4 * (0.040^2 - 0.022^2) m^2 = 12.3 kN, both ways.
constexpr double kForce_n = 12300;
constexpr double kCylinderSpeed_m_s =
    0.2;  // faster than any valve command: reaches the stop in 0.75 s
constexpr double kPi = 3.14159265358979323846;

// Bullet's slider limit is a constraint solved by iterations, so the motor
// pushing at 12.3 kN could press the stop beyond its nominal position.
// Measured with Debian 12's Bullet 3.24, 20 solver iterations, 1 kHz: the
// implement rests 0.02 um short of +-150 mm (the limit's error reduction
// pulls it back every step, and the 200 kg body arriving at 0.2 m/s is
// stopped within the step). The allowance, 0.1 mm, is a hundred times finer
// than the thesis's millimetres and leaves room for another Bullet version.
constexpr double kEndStop_m = 0.0001;
// The motor is a velocity constraint: between the stops the slide moves at
// the commanded speed to single precision (measured: 0.200000 m/s); at rest
// it is still.
constexpr double kSpeed_m_s = 1e-5;

model::RobotDescription implementUrdf() {
  return model::loadRobotDescription(std::string(ROWSIM_SOURCE_DIR) +
                                     "/models/implement/side_shift_implement.urdf");
}

// The rig: a fixed frame 0.6 m above the floor, rolled by roll_rad about the
// travel axis (a slope loads the slide with the implement's weight).
struct Rig {
  PhysicsWorld world{kSolverIterations};
  Implement implement;

  Eigen::Isometry3d X_WF;  // the slide frame, fixed

  explicit Rig(double roll_rad = 0.0)
      : implement(world, implementUrdf(), ImplementRoles{"side_shift", "laser_sensor"},
                  mount(world, frame(roll_rad))),
        X_WF(frame(roll_rad)) {}

  static Eigen::Isometry3d frame(double roll_rad) {
    Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
    X_WF.translation() = Eigen::Vector3d(0.0, 0.0, 0.6);
    X_WF.linear() = Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
    return X_WF;
  }

  static ImplementMount mount(PhysicsWorld& world, const Eigen::Isometry3d& X_WF) {
    ImplementMount m;
    m.carrier = world.addFixedMachineBody(X_WF);
    m.X_CarrierCom_F = Eigen::Isometry3d::Identity();
    m.X_WF = X_WF;
    m.stroke_m = kStroke_m;
    return m;
  }

  // The implement's offset along the slide (the frame's y), from its pose
  // now: the implement frame sits at (-0.12, y, 0) in the slide frame.
  double offsetFromPose_m() const { return (X_WF.inverse() * implement.X_WI().translation()).y(); }

  // Drives the cylinder for `duration_s`; returns the slide position.
  double drive(double speed_m_s, double force_n, double duration_s) {
    const auto steps = static_cast<int>(std::lround(duration_s / kDt_s));
    for (int i = 0; i < steps; ++i) {
      implement.driveCylinder(speed_m_s, force_n);
      world.step(kDt_s);
    }
    return implement.slidePosition_m();
  }
};

TEST(Implement, StartsCentredWithTheUrdfsMass) {
  // Poses built from the URDF's figures in single precision (Bullet's
  // transforms): 1 um.
  constexpr double kPose_m = 1e-6;
  Rig rig;
  EXPECT_NEAR(rig.implement.slidePosition_m(), 0.0, kPose_m);
  EXPECT_EQ(rig.implement.mass_kg(), 200.0);
  // The implement frame hangs 0.12 m behind the hitch (URDF side_shift
  // origin), the sensor 0.28 m behind and 0.05 m below that.
  const Eigen::Vector3d p_I = rig.implement.X_WI().translation();
  EXPECT_NEAR(p_I.x(), -0.12, kPose_m);
  EXPECT_NEAR(p_I.z(), 0.6, kPose_m);
  const Eigen::Vector3d p_S = rig.implement.X_WS().translation();
  EXPECT_NEAR(p_S.x(), -0.40, kPose_m);
  EXPECT_NEAR(p_S.z(), 0.55, kPose_m);
}

// An independent model of the slide between the stops: the 200 kg
// implement, a motor that drives it towards the commanded speed with at most
// the relief force, and a constant load along the slide, integrated as
// Bullet integrates (semi-implicit Euler: velocity first, then position).
struct SlideModel {
  double mass_kg = 200.0;  // URDF implement_frame
  double y_m = 0;
  double v_m_s = 0;
  void step(double speed_m_s, double force_n, double load_n) {
    const double free_v = v_m_s + load_n / mass_kg * kDt_s;  // the load alone
    const double dv_max = force_n / mass_kg * kDt_s;         // what the motor can add or take
    v_m_s = std::clamp(speed_m_s, free_v - dv_max, free_v + dv_max);
    y_m += v_m_s * kDt_s;
  }
};

// Bullet in single precision: positions of 0.1 m carry 1e-8 m, and 500 steps
// of them a few 1e-7 m; 2 um.
constexpr double kFloat_m = 2e-6;

TEST(Implement, CylinderMovesTheSlideAtItsSpeedToThePositiveEndStop) {
  Rig rig;
  SlideModel model;
  // 0.5 s at 0.2 m/s: 0.1 m less what the first steps lose accelerating
  // 200 kg with 12.3 kN (0.0615 m/s per step: 4 steps to full speed).
  for (int i = 0; i < 500; ++i) model.step(kCylinderSpeed_m_s, kForce_n, 0.0);
  rig.drive(kCylinderSpeed_m_s, kForce_n, 0.5);
  EXPECT_NEAR(rig.offsetFromPose_m(), model.y_m, kFloat_m);
  // By hand: (0.1385 + 0.077 + 0.0155) mm lost, to the 0.1 um of the sum.
  constexpr double kHandSum_m = 1e-7;
  EXPECT_NEAR(model.y_m, 0.1 - 0.000231, kHandSum_m);
  EXPECT_NEAR(rig.implement.slideVelocity_m_s(), kCylinderSpeed_m_s, kSpeed_m_s);
  // Positive slide is to the left, +y of the frame (see the test below for
  // the 0.2 mm between the two positions).
  EXPECT_NEAR(rig.implement.X_WI().translation().y(), rig.offsetFromPose_m(), kFloat_m);
  // slidePosition_m() lags by one step (see SlidePositionIsTheImplementsOffsetNow).
  constexpr double kOneStepLag_m = kCylinderSpeed_m_s * kDt_s + kFloat_m;
  EXPECT_NEAR(rig.implement.slidePosition_m(), rig.offsetFromPose_m(), kOneStepLag_m);
  // 2 s in all would be 0.4 m of travel: the stop holds it at +stroke.
  const double end_m = rig.drive(kCylinderSpeed_m_s, kForce_n, 1.5);
  EXPECT_NEAR(end_m, kStroke_m, kEndStop_m);
  EXPECT_NEAR(rig.offsetFromPose_m(), kStroke_m, kEndStop_m);
  EXPECT_NEAR(rig.implement.slideVelocity_m_s(), 0.0, kSpeed_m_s);
  RecordProperty("positive_end_stop_overshoot_mm",
                 std::to_string((rig.offsetFromPose_m() - kStroke_m) * 1e3));
}

TEST(Implement, SlidePositionIsTheImplementsOffsetNow) {
  // slidePosition_m() is "the implement offset along the slide from centre"
  // and feeds trace.csv's slide_m and the renderer. While the slide moves
  // at 0.2 m/s it must agree with the implement's pose to single precision,
  // not lag it by one physics step's travel (0.2 m/s * 1 ms = 0.2 mm).
  Rig rig;
  rig.drive(kCylinderSpeed_m_s, kForce_n, 0.3);
  EXPECT_NEAR(rig.implement.slidePosition_m(), rig.offsetFromPose_m(), kFloat_m)
      << "a difference of " << kCylinderSpeed_m_s * kDt_s * 1e3
      << " mm is the position one step ago";
}

TEST(Implement, CylinderMovesTheSlideToTheNegativeEndStop) {
  Rig rig;
  const double end_m = rig.drive(-kCylinderSpeed_m_s, kForce_n, 2.0);
  EXPECT_NEAR(end_m, -kStroke_m, kEndStop_m);
  EXPECT_NEAR(rig.offsetFromPose_m(), -kStroke_m, kEndStop_m);
  EXPECT_LT(rig.implement.X_WI().translation().y(), 0.0);  // to the right
  RecordProperty("negative_end_stop_overshoot_mm",
                 std::to_string((-kStroke_m - rig.offsetFromPose_m()) * 1e3));
  // And back across to the other stop.
  rig.drive(kCylinderSpeed_m_s, kForce_n, 2.0);
  EXPECT_NEAR(rig.offsetFromPose_m(), kStroke_m, kEndStop_m);
}

TEST(Implement, ZeroSpeedAtFullForceHoldsAgainstAnInclinedLoad) {
  // Rolled by 10 deg about +x, the slide's +y end tilts up and the slide
  // carries W = 200 kg * 9.81 * sin(10 deg) = 341 N of the implement's
  // weight towards -y, far below the 12.3 kN the relief valve allows.
  const double roll_rad = 10.0 * kPi / 180.0;
  const double load_n = -200.0 * 9.81 * std::sin(roll_rad);
  // Once stopped, nothing may move: Bullet's velocity motor holds the
  // position exactly in single precision (measured: no change in 5 s).
  constexpr double kHold_m = kFloat_m;
  Rig rig(roll_rad);
  SlideModel model;
  for (int i = 0; i < 500; ++i) model.step(0.1, kForce_n, load_n);
  rig.drive(0.1, kForce_n, 0.5);  // to +50 mm
  EXPECT_NEAR(rig.offsetFromPose_m(), model.y_m, kFloat_m);
  // The closed valve brakes the 200 kg moving at 0.1 m/s with 12.3 kN (and
  // the load): one step takes 0.0632 m/s, the next the remaining 0.0368, so
  // the slide runs on 0.0368 mm, the braking distance of a force-limited stop.
  const double moving_m = rig.offsetFromPose_m();
  for (int i = 0; i < 20; ++i) model.step(0.0, kForce_n, load_n);
  rig.drive(0.0, kForce_n, 0.02);
  EXPECT_NEAR(rig.offsetFromPose_m(), model.y_m, kFloat_m);
  EXPECT_NEAR(rig.offsetFromPose_m() - moving_m,
              (0.1 - (kForce_n - load_n) / 200.0 * kDt_s) * kDt_s, kFloat_m);
  const double stopped_m = rig.offsetFromPose_m();
  rig.drive(0.0, kForce_n, 1.0);
  EXPECT_NEAR(rig.offsetFromPose_m(), stopped_m, kHold_m);
  RecordProperty("hold_drift_mm", std::to_string((rig.offsetFromPose_m() - stopped_m) * 1e3));
}

TEST(Implement, WithoutForceTheLoadRunsTheSlideToTheStop) {
  // The same slope with the cylinder free (no force): the 341 N load
  // accelerates the implement at 9.81 sin(10 deg) = 1.70 m/s^2 towards -y,
  // from +50 mm to the -150 mm stop (0.2 m) in sqrt(2 * 0.2 / 1.70) = 0.49 s.
  const double roll_rad = 10.0 * kPi / 180.0;
  Rig rig(roll_rad);
  rig.drive(0.1, kForce_n, 0.5);
  const double start_m = rig.offsetFromPose_m();
  // After 0.3 s: 0.5 a t^2 = 76.6 mm down (the motor's last push taken out
  // by the model, which starts from the same state).
  SlideModel model;
  model.y_m = start_m;
  model.v_m_s = rig.implement.slideVelocity_m_s();
  const double load_n = -200.0 * 9.81 * std::sin(roll_rad);
  for (int i = 0; i < 300; ++i) model.step(0.0, 0.0, load_n);
  rig.drive(0.0, 0.0, 0.3);
  // 300 steps of free fall along the slide in single precision, and the
  // constraint's position correction of the stationary axes: 0.1 mm.
  constexpr double kFreeRun_m = 1e-4;
  EXPECT_NEAR(rig.offsetFromPose_m(), model.y_m, kFreeRun_m);
  rig.drive(0.0, 0.0, 0.7);
  EXPECT_NEAR(rig.offsetFromPose_m(), -kStroke_m, kEndStop_m);
}

}  // namespace
}  // namespace rowsim::world
