// RobotDescription's lookups and kinematics on descriptions built by hand.

#include "sim/model/robot_description.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "sim/core/input_error.hpp"

namespace rowsim::model {
namespace {

using ::testing::HasSubstr;

// Poses are composed from exact inputs; only rounding separates the results.
constexpr double kPoseTolerance = 1e-12;  // [m] and [-] (rotation matrix entries)

Joint fixedJoint(const std::string& parent, const std::string& child,
                 const Eigen::Isometry3d& X_PJ) {
  Joint joint;
  joint.name = child + "_joint";
  joint.parent = parent;
  joint.child = child;
  joint.X_PJ = X_PJ;
  return joint;
}

// root -> a: 1 m forward, turned 90 degrees left; a -> b: 1 m along a's x.
RobotDescription twoJointChain() {
  RobotDescription robot;
  robot.name = "chain";
  robot.source = "/models/chain.urdf";
  robot.root_link = "root";
  robot.links = {Link{"root", {}, {}, {}}, Link{"a", {}, {}, {}}, Link{"b", {}, {}, {}}};
  Eigen::Isometry3d X_RootA = Eigen::Isometry3d::Identity();
  X_RootA.translate(Eigen::Vector3d(1, 0, 0));
  X_RootA.rotate(Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitZ()));
  Eigen::Isometry3d X_AB = Eigen::Isometry3d::Identity();
  X_AB.translate(Eigen::Vector3d(1, 0, 0));
  robot.joints = {fixedJoint("root", "a", X_RootA), fixedJoint("a", "b", X_AB)};
  return robot;
}

std::string lookupError(const std::function<void()>& lookup) {
  try {
    lookup();
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "the lookup threw no InputError";
  return {};
}

TEST(RobotDescription, FindsLinksAndJointsByName) {
  const RobotDescription robot = twoJointChain();
  EXPECT_EQ(robot.link("b").name, "b");
  EXPECT_EQ(robot.joint("a_joint").child, "a");
}

TEST(RobotDescription, UnknownLinkNamesFileNeededAndPresentLinks) {
  const RobotDescription robot = twoJointChain();
  const std::string message = lookupError([&] { robot.link("chassis"); });
  EXPECT_THAT(message, HasSubstr("/models/chain.urdf"));
  EXPECT_THAT(message, HasSubstr("no link 'chassis'"));
  EXPECT_THAT(message, HasSubstr("wheel_front_left"));  // one the simulator needs
  EXPECT_THAT(message, HasSubstr("this file has: root, a, b"));
}

TEST(RobotDescription, UnknownJointNamesFileNeededAndPresentJoints) {
  const RobotDescription robot = twoJointChain();
  const std::string message = lookupError([&] { robot.joint("side_shift"); });
  EXPECT_THAT(message, HasSubstr("/models/chain.urdf"));
  EXPECT_THAT(message, HasSubstr("no joint 'side_shift'"));
  EXPECT_THAT(message, HasSubstr("sensor_mount"));
  EXPECT_THAT(message, HasSubstr("this file has: a_joint, b_joint"));
}

TEST(RobotDescription, RootLinkIsAtIdentity) {
  EXPECT_TRUE(
      twoJointChain().X_RootLink("root").isApprox(Eigen::Isometry3d::Identity(), kPoseTolerance));
}

TEST(RobotDescription, ComposesJointOriginsFromTheRoot) {
  const Eigen::Isometry3d X_RootB = twoJointChain().X_RootLink("b");
  // b is 1 m along a's x axis, which points along the root's y axis.
  EXPECT_TRUE(X_RootB.translation().isApprox(Eigen::Vector3d(1, 1, 0), kPoseTolerance));
  EXPECT_TRUE(X_RootB.linear().isApprox(
      Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
      kPoseTolerance));
}

TEST(RobotDescription, LinkNotConnectedToTheRootThrows) {
  RobotDescription robot = twoJointChain();
  robot.links.push_back(Link{"loose", {}, {}, {}});
  const std::string message = lookupError([&] { robot.X_RootLink("loose"); });
  EXPECT_THAT(message, HasSubstr("/models/chain.urdf"));
  EXPECT_THAT(message, HasSubstr("'loose' is not connected to the root link 'root'"));
}

TEST(RobotDescription, JointLoopThrowsInsteadOfLoopingForever) {
  RobotDescription robot = twoJointChain();
  robot.joints[0].parent = "b";  // a's parent is b, b's parent is a
  EXPECT_THROW(robot.X_RootLink("b"), InputError);
}

}  // namespace
}  // namespace rowsim::model
