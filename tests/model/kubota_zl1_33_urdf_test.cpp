// models/tractor/kubota_zl1_33.urdf: the names, dimensions and masses the
// simulator relies on, as chosen in docs/models.md.

#include <gtest/gtest.h>

#include <algorithm>

#include "sim/model/model_names.hpp"
#include "sim/model/robot_description.hpp"

namespace rowsim::model {
namespace {

namespace fs = std::filesystem;

// Dimensions come straight from the file; only rounding separates them.
constexpr double kLengthTolerance_m = 1e-9;

constexpr double kRearTyreRadius_m = 0.565;  // 12.4-24
constexpr double kRearTyreWidth_m = 0.315;
constexpr double kFrontTyreRadius_m = 0.330;  // 6-14
constexpr double kFrontTyreWidth_m = 0.155;
constexpr double kWheelbase_m = 1.75;
constexpr double kTread_m = 1.20;  // two 600 mm rows between the tyres
constexpr double kHitchBehindRearAxle_m = 0.70;
constexpr double kHitchAboveGround_m = 0.45;

RobotDescription tractor() {
  return loadRobotDescription(fs::path(ROWSIM_MODELS_DIR) / "tractor/kubota_zl1_33.urdf");
}

const Shape& wheelCylinder(const RobotDescription& robot, const char* wheel) {
  const Link& link = robot.link(wheel);
  EXPECT_EQ(link.collisions.size(), 1u) << wheel;
  EXPECT_EQ(link.collisions.at(0).kind, Shape::Kind::Cylinder) << wheel;
  return link.collisions.at(0);
}

Eigen::Vector3d wheelCentre_Chassis_m(const RobotDescription& robot, const char* wheel) {
  return robot.X_RootLink(wheel).translation();
}

TEST(KubotaZl133Urdf, HasTheLinksTheSimulatorNeeds) {
  const RobotDescription robot = tractor();
  EXPECT_EQ(robot.root_link, names::kChassis);
  for (const char* name : names::kTractorLinks) EXPECT_NO_THROW(robot.link(name)) << name;
}

TEST(KubotaZl133Urdf, WheelsSpinAboutTheirYAxisOnContinuousJoints) {
  const RobotDescription robot = tractor();
  for (const char* wheel : {names::kWheelFrontLeft, names::kWheelFrontRight, names::kWheelRearLeft,
                            names::kWheelRearRight}) {
    const auto joint = std::find_if(robot.joints.begin(), robot.joints.end(),
                                    [&](const Joint& j) { return j.child == wheel; });
    ASSERT_NE(joint, robot.joints.end()) << wheel;
    EXPECT_EQ(joint->type, Joint::Type::Continuous) << wheel;
    EXPECT_EQ(joint->parent, names::kChassis) << wheel;
    EXPECT_TRUE(joint->axis_J.isApprox(Eigen::Vector3d::UnitY(), kLengthTolerance_m)) << wheel;
    // The cylinder's own axis (its z) lies along the wheel's spin axis.
    const Eigen::Vector3d cylinder_axis_L =
        wheelCylinder(robot, wheel).X_LS.linear() * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(std::abs(cylinder_axis_L.y()), 1.0, kLengthTolerance_m) << wheel;
  }
}

TEST(KubotaZl133Urdf, TyreSizes) {
  const RobotDescription robot = tractor();
  for (const char* wheel : {names::kWheelFrontLeft, names::kWheelFrontRight}) {
    EXPECT_NEAR(wheelCylinder(robot, wheel).radius_m, kFrontTyreRadius_m, kLengthTolerance_m);
    EXPECT_NEAR(wheelCylinder(robot, wheel).length_m, kFrontTyreWidth_m, kLengthTolerance_m);
  }
  for (const char* wheel : {names::kWheelRearLeft, names::kWheelRearRight}) {
    EXPECT_NEAR(wheelCylinder(robot, wheel).radius_m, kRearTyreRadius_m, kLengthTolerance_m);
    EXPECT_NEAR(wheelCylinder(robot, wheel).length_m, kRearTyreWidth_m, kLengthTolerance_m);
  }
}

TEST(KubotaZl133Urdf, ChassisFrameIsAtTheRearAxleCentre) {
  const RobotDescription robot = tractor();
  const Eigen::Vector3d rear_left = wheelCentre_Chassis_m(robot, names::kWheelRearLeft);
  const Eigen::Vector3d rear_right = wheelCentre_Chassis_m(robot, names::kWheelRearRight);
  EXPECT_TRUE((0.5 * (rear_left + rear_right)).isZero(kLengthTolerance_m));
}

TEST(KubotaZl133Urdf, WheelbaseAndTread) {
  const RobotDescription robot = tractor();
  const Eigen::Vector3d front_left = wheelCentre_Chassis_m(robot, names::kWheelFrontLeft);
  const Eigen::Vector3d front_right = wheelCentre_Chassis_m(robot, names::kWheelFrontRight);
  const Eigen::Vector3d rear_left = wheelCentre_Chassis_m(robot, names::kWheelRearLeft);
  const Eigen::Vector3d rear_right = wheelCentre_Chassis_m(robot, names::kWheelRearRight);
  EXPECT_NEAR(front_left.x() - rear_left.x(), kWheelbase_m, kLengthTolerance_m);
  EXPECT_NEAR(front_right.x() - rear_right.x(), kWheelbase_m, kLengthTolerance_m);
  EXPECT_NEAR(front_left.y() - front_right.y(), kTread_m, kLengthTolerance_m);
  EXPECT_NEAR(rear_left.y() - rear_right.y(), kTread_m, kLengthTolerance_m);
}

TEST(KubotaZl133Urdf, AllFourTyresStandOnOneGround) {
  const RobotDescription robot = tractor();
  const double ground_z_m = -kRearTyreRadius_m;  // below the rear axle centre
  for (const char* wheel : {names::kWheelFrontLeft, names::kWheelFrontRight, names::kWheelRearLeft,
                            names::kWheelRearRight}) {
    const double bottom_z_m =
        wheelCentre_Chassis_m(robot, wheel).z() - wheelCylinder(robot, wheel).radius_m;
    EXPECT_NEAR(bottom_z_m, ground_z_m, kLengthTolerance_m) << wheel;
  }
}

TEST(KubotaZl133Urdf, HitchPoint) {
  const Eigen::Isometry3d X_ChassisHitch = tractor().X_RootLink(names::kHitch);
  EXPECT_NEAR(X_ChassisHitch.translation().x(), -kHitchBehindRearAxle_m, kLengthTolerance_m);
  EXPECT_NEAR(X_ChassisHitch.translation().y(), 0.0, kLengthTolerance_m);
  EXPECT_NEAR(X_ChassisHitch.translation().z(), kHitchAboveGround_m - kRearTyreRadius_m,
              kLengthTolerance_m);
  EXPECT_TRUE(X_ChassisHitch.linear().isIdentity(kLengthTolerance_m));
}

TEST(KubotaZl133Urdf, MassOfAThirtyThreePsCompactTractor) {
  const RobotDescription robot = tractor();
  double mass_kg = 0;
  Eigen::Vector3d first_moment_kg_m = Eigen::Vector3d::Zero();  // sum of m p_ChassisCom
  for (const Link& link : robot.links) {
    if (!link.inertial) continue;
    mass_kg += link.inertial->mass_kg;
    first_moment_kg_m +=
        link.inertial->mass_kg * (robot.X_RootLink(link.name) * link.inertial->com_L_m);
  }
  EXPECT_GE(mass_kg, 1300.0);  // class range, docs/models.md
  EXPECT_LE(mass_kg, 1500.0);
  const Eigen::Vector3d com_Chassis_m = first_moment_kg_m / mass_kg;
  EXPECT_GT(com_Chassis_m.x(), 0.0);  // between the axles
  EXPECT_LT(com_Chassis_m.x(), kWheelbase_m);
  EXPECT_NEAR(com_Chassis_m.y(), 0.0, kLengthTolerance_m);
  // An unballasted compact tractor carries about 40 % of its weight in front.
  constexpr double kFrontAxleShareTolerance = 0.02;
  EXPECT_NEAR(com_Chassis_m.x() / kWheelbase_m, 0.40, kFrontAxleShareTolerance);
}

TEST(KubotaZl133Urdf, BonnetIsAMeshForTheRenderer) {
  const RobotDescription robot = tractor();
  const Link& chassis = robot.link(names::kChassis);
  const auto mesh = std::find_if(chassis.visuals.begin(), chassis.visuals.end(),
                                 [](const Shape& s) { return s.kind == Shape::Kind::Mesh; });
  ASSERT_NE(mesh, chassis.visuals.end());
  EXPECT_TRUE(mesh->mesh_file.is_absolute());
  EXPECT_EQ(mesh->mesh_file, fs::path(ROWSIM_MODELS_DIR) / "tractor/meshes/bonnet.obj");
  EXPECT_TRUE(fs::is_regular_file(mesh->mesh_file));
  // Kubota orange.
  EXPECT_GT(mesh->colour.r, 0.9);
  EXPECT_LT(mesh->colour.b, 0.1);
}

}  // namespace
}  // namespace rowsim::model
