// models/implement/side_shift_implement.urdf: the slide, the frame and the
// sensor mounting the simulator relies on, and how it fits the tractor.

#include <gtest/gtest.h>

#include <cmath>

#include "sim/model/model_names.hpp"
#include "sim/model/robot_description.hpp"

namespace rowsim::model {
namespace {

namespace fs = std::filesystem;

// Dimensions come straight from the file; only rounding separates them.
constexpr double kLengthTolerance_m = 1e-9;

constexpr double kStroke_m = 0.15;  // each way from the centre
constexpr double kReliefPressure_Pa = 14e6;
constexpr double kBore_m = 0.040;
constexpr double kEffortRounding_N = 10;  // the file rounds the force to 17.6 kN
constexpr double kVelocityLimit_m_per_s = 0.3;
const Eigen::Vector3d kSensor_HitchFrame_m(-0.40, 0.0, -0.05);  // mirror axis, docs/models.md
constexpr double kSensorAboveSoil_m = 0.40;                     // every trial of the thesis

RobotDescription implement() {
  return loadRobotDescription(fs::path(ROWSIM_MODELS_DIR) / "implement/side_shift_implement.urdf");
}

TEST(SideShiftImplementUrdf, HasTheLinksAndJointsTheSimulatorNeeds) {
  const RobotDescription robot = implement();
  EXPECT_EQ(robot.root_link, names::kHitchFrame);
  for (const char* name : names::kImplementLinks) EXPECT_NO_THROW(robot.link(name)) << name;
  for (const char* name : names::kImplementJoints) EXPECT_NO_THROW(robot.joint(name)) << name;
}

TEST(SideShiftImplementUrdf, SideShiftSlidesTheFrameSideways) {
  const RobotDescription robot = implement();
  const Joint& slide = robot.joint(names::kSideShift);
  EXPECT_EQ(slide.type, Joint::Type::Prismatic);
  EXPECT_EQ(slide.parent, names::kHitchFrame);
  EXPECT_EQ(slide.child, names::kImplementFrame);
  EXPECT_TRUE(slide.axis_J.isApprox(Eigen::Vector3d::UnitY(), kLengthTolerance_m));
  EXPECT_TRUE(slide.X_PJ.linear().isIdentity(kLengthTolerance_m));
  EXPECT_NEAR(slide.lower, -kStroke_m, kLengthTolerance_m);
  EXPECT_NEAR(slide.upper, kStroke_m, kLengthTolerance_m);
  EXPECT_NEAR(slide.velocity, kVelocityLimit_m_per_s, kLengthTolerance_m);
}

TEST(SideShiftImplementUrdf, EffortIsReliefPressureOnThePiston) {
  const double piston_area_m2 = EIGEN_PI / 4 * kBore_m * kBore_m;
  EXPECT_NEAR(implement().joint(names::kSideShift).effort, kReliefPressure_Pa * piston_area_m2,
              kEffortRounding_N);
}

TEST(SideShiftImplementUrdf, FrameMassAndWidth) {
  const RobotDescription robot = implement();
  const Link& frame = robot.link(names::kImplementFrame);
  ASSERT_TRUE(frame.inertial.has_value());
  EXPECT_GE(frame.inertial->mass_kg, 150.0);  // class range, docs/models.md
  EXPECT_LE(frame.inertial->mass_kg, 250.0);
  double half_width_m = 0;
  for (const Shape& visual : frame.visuals) {
    if (visual.kind != Shape::Kind::Box) continue;
    half_width_m = std::max(half_width_m,
                            std::abs(visual.X_LS.translation().y()) + 0.5 * visual.box_size_m.y());
  }
  EXPECT_GE(2 * half_width_m, 1.5);
  EXPECT_LE(2 * half_width_m, 2.0);
}

TEST(SideShiftImplementUrdf, SensorSitsOnTheFrameCentreBehindTheHitch) {
  const RobotDescription robot = implement();
  const Joint& mount = robot.joint(names::kSensorMount);
  EXPECT_EQ(mount.type, Joint::Type::Fixed);
  EXPECT_EQ(mount.parent, names::kImplementFrame);
  EXPECT_EQ(mount.child, names::kLaserSensor);
  const Eigen::Isometry3d X_HitchFrameSensor = robot.X_RootLink(names::kLaserSensor);
  EXPECT_TRUE(X_HitchFrameSensor.translation().isApprox(kSensor_HitchFrame_m, kLengthTolerance_m));
  EXPECT_TRUE(X_HitchFrameSensor.linear().isIdentity(kLengthTolerance_m));
  EXPECT_FALSE(robot.link(names::kLaserSensor).visuals.empty());
}

TEST(SideShiftImplementUrdf, OnTheTractorTheSensorIs400MillimetresAboveTheSoil) {
  const RobotDescription tractor =
      loadRobotDescription(fs::path(ROWSIM_MODELS_DIR) / "tractor/kubota_zl1_33.urdf");
  const RobotDescription robot = implement();
  const double rear_tyre_radius_m = tractor.link(names::kWheelRearLeft).collisions.at(0).radius_m;
  const double ground_z_Chassis_m =
      tractor.X_RootLink(names::kWheelRearLeft).translation().z() - rear_tyre_radius_m;
  // The implement's root frame coincides with the tractor's hitch frame.
  const Eigen::Isometry3d X_ChassisSensor =
      tractor.X_RootLink(names::kHitch) * robot.X_RootLink(names::kLaserSensor);
  EXPECT_NEAR(X_ChassisSensor.translation().z() - ground_z_Chassis_m, kSensorAboveSoil_m,
              kLengthTolerance_m);
}

}  // namespace
}  // namespace rowsim::model
