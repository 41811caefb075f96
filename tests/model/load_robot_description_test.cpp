// loadRobotDescription() on small URDF files written by the tests: what it
// converts, and every kind of faulty input it must refuse with an InputError
// that names the file.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "sim/core/input_error.hpp"
#include "sim/model/robot_description.hpp"
#include "tests/support/temp_folder_test.hpp"

namespace rowsim::model {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Numbers go through text and back; only rounding separates them.
constexpr double kParseTolerance = 1e-12;  // [m], [kg m^2], [-]

// A link with a valid inertial and nothing else, to pad test robots.
constexpr const char* kPlainInertial =
    R"(<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)";

class LoadRobotDescription : public test::TempFolderTest {
 protected:
  // A robot named "test" with these elements inside <robot>.
  fs::path writeRobot(const std::string& body) const {
    return write("robot.urdf",
                 "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n" + body + "\n</robot>\n");
  }

  // The message of the InputError that loading `file` throws.
  static std::string loadError(const fs::path& file) {
    try {
      loadRobotDescription(file);
    } catch (const InputError& error) {
      return error.what();
    }
    ADD_FAILURE() << "loading " << file << " threw no InputError";
    return {};
  }
};

TEST_F(LoadRobotDescription, ConvertsShapesColoursAndPoses) {
  write("meshes/part.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const fs::path file = writeRobot(R"(
    <material name="red"><color rgba="1 0 0 1"/></material>
    <link name="base">
      <visual>
        <origin xyz="1 2 3" rpy="0 0 1.5707963267948966"/>
        <geometry><box size="0.1 0.2 0.3"/></geometry>
        <material name="red"/>
      </visual>
      <visual>
        <geometry><cylinder radius="0.4" length="0.5"/></geometry>
        <material name="inline_blue"><color rgba="0 0 1 0.5"/></material>
      </visual>
      <visual><geometry><sphere radius="0.6"/></geometry></visual>
      <visual><geometry><mesh filename="meshes/part.obj" scale="2 3 4"/></geometry></visual>
      <collision><geometry><sphere radius="0.7"/></geometry></collision>
    </link>)");
  const RobotDescription robot = loadRobotDescription(file);
  EXPECT_EQ(robot.name, "test");
  EXPECT_EQ(robot.source, file);
  ASSERT_EQ(robot.links.size(), 1u);
  const Link& base = robot.link("base");
  EXPECT_FALSE(base.inertial.has_value());
  ASSERT_EQ(base.visuals.size(), 4u);

  const Shape& box = base.visuals[0];
  EXPECT_EQ(box.kind, Shape::Kind::Box);
  EXPECT_TRUE(box.box_size_m.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), kParseTolerance));
  EXPECT_TRUE(box.X_LS.translation().isApprox(Eigen::Vector3d(1, 2, 3), kParseTolerance));
  // Yaw of a quarter turn: the shape's x axis points along the link's y.
  EXPECT_TRUE((box.X_LS.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY(), kParseTolerance));
  EXPECT_DOUBLE_EQ(box.colour.r, 1.0);
  EXPECT_DOUBLE_EQ(box.colour.g, 0.0);

  const Shape& cylinder = base.visuals[1];
  EXPECT_EQ(cylinder.kind, Shape::Kind::Cylinder);
  EXPECT_DOUBLE_EQ(cylinder.radius_m, 0.4);
  EXPECT_DOUBLE_EQ(cylinder.length_m, 0.5);
  EXPECT_DOUBLE_EQ(cylinder.colour.b, 1.0);
  EXPECT_DOUBLE_EQ(cylinder.colour.a, 0.5);

  const Shape& sphere = base.visuals[2];
  EXPECT_EQ(sphere.kind, Shape::Kind::Sphere);
  EXPECT_DOUBLE_EQ(sphere.radius_m, 0.6);
  EXPECT_DOUBLE_EQ(sphere.colour.r, Shape{}.colour.r);  // no material: the default grey

  const Shape& mesh = base.visuals[3];
  EXPECT_EQ(mesh.kind, Shape::Kind::Mesh);
  EXPECT_EQ(mesh.mesh_file, dir_ / "meshes/part.obj");
  EXPECT_TRUE(mesh.mesh_file.is_absolute());
  EXPECT_TRUE(mesh.mesh_scale.isApprox(Eigen::Vector3d(2, 3, 4), kParseTolerance));

  ASSERT_EQ(base.collisions.size(), 1u);
  EXPECT_DOUBLE_EQ(base.collisions[0].radius_m, 0.7);
}

// A model read again is taken from memory only while its URDF and its
// meshes hold the same bytes: a mesh broken since, to the same length, fails
// the load again.
TEST_F(LoadRobotDescription, AModelReadAgainIsReadAgainWhereAFileOfItChanged) {
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  write("meshes/part.obj", triangle);
  const fs::path file = writeRobot(R"(<link name="base">)" + std::string(kPlainInertial) +
                                   R"(<visual><geometry><mesh filename="meshes/part.obj"/>
                                      </geometry></visual></link>)");
  EXPECT_EQ(loadRobotDescription(file).name, "test");
  EXPECT_EQ(loadRobotDescription(file).name, "test");
  write("meshes/part.obj", std::string(triangle.size(), 'x'));
  EXPECT_THAT(loadError(file), HasSubstr("does not load"));
  write("meshes/part.obj", triangle);
  EXPECT_EQ(loadRobotDescription(file).name, "test");
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("name=\"test\""), 11, "name=\"tEst\"");
  write("robot.urdf", text);
  EXPECT_EQ(loadRobotDescription(file).name, "tEst");
}

TEST_F(LoadRobotDescription, ExpressesInertiaInTheLinkFrame) {
  // Principal moments 1, 2, 3 about the axes of an inertial frame turned a
  // quarter turn about z: along the link's x lies the frame's y moment.
  const fs::path file = writeRobot(R"(
    <link name="base"><inertial>
      <origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/>
      <mass value="5"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/>
    </inertial></link>)");
  const Inertial inertial = loadRobotDescription(file).link("base").inertial.value();
  EXPECT_DOUBLE_EQ(inertial.mass_kg, 5.0);
  EXPECT_TRUE(inertial.com_L_m.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), kParseTolerance));
  EXPECT_TRUE(inertial.inertia_kg_m2.isApprox(Eigen::Vector3d(2, 1, 3).asDiagonal().toDenseMatrix(),
                                              kParseTolerance));
}

TEST_F(LoadRobotDescription, ConvertsJointsAndListsParentsFirst) {
  const fs::path file = writeRobot(std::string(R"(
    <link name="tip"/>
    <link name="base">)") + kPlainInertial +
                                   R"(</link>
    <link name="arm"/>
    <joint name="swing" type="revolute">
      <parent link="base"/><child link="arm"/>
      <origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>
      <axis xyz="0 0 2"/>
      <limit lower="-1" upper="1" effort="30" velocity="2"/>
    </joint>
    <joint name="slide" type="prismatic">
      <parent link="arm"/><child link="tip"/>
      <origin xyz="0.5 0 0"/>
      <axis xyz="0 1 0"/>
      <limit lower="-0.15" upper="0.15" effort="17600" velocity="0.3"/>
    </joint>)");
  const RobotDescription robot = loadRobotDescription(file);
  EXPECT_EQ(robot.root_link, "base");
  ASSERT_EQ(robot.links.size(), 3u);
  EXPECT_EQ(robot.links[0].name, "base");
  EXPECT_EQ(robot.links[1].name, "arm");
  EXPECT_EQ(robot.links[2].name, "tip");
  ASSERT_EQ(robot.joints.size(), 2u);
  EXPECT_EQ(robot.joints[0].name, "swing");

  const Joint& swing = robot.joint("swing");
  EXPECT_EQ(swing.type, Joint::Type::Revolute);
  EXPECT_EQ(swing.parent, "base");
  EXPECT_EQ(swing.child, "arm");
  EXPECT_TRUE(swing.axis_J.isApprox(Eigen::Vector3d::UnitZ(), kParseTolerance));  // normalised
  EXPECT_DOUBLE_EQ(swing.lower, -1.0);
  EXPECT_DOUBLE_EQ(swing.upper, 1.0);
  EXPECT_DOUBLE_EQ(swing.effort, 30.0);
  EXPECT_DOUBLE_EQ(swing.velocity, 2.0);

  const Joint& slide = robot.joint("slide");
  EXPECT_EQ(slide.type, Joint::Type::Prismatic);
  EXPECT_DOUBLE_EQ(slide.upper, 0.15);

  // tip: 0.5 m along arm's x, which the swing joint turned onto base's y.
  EXPECT_TRUE(
      robot.X_RootLink("tip").translation().isApprox(Eigen::Vector3d(1, 0.5, 0), kParseTolerance));
}

TEST_F(LoadRobotDescription, FixedJointHasNoAxisAndContinuousNoPositionLimits) {
  const fs::path file = writeRobot(R"(
    <link name="base"/><link name="wheel"/><link name="mark"/>
    <joint name="spin" type="continuous">
      <parent link="base"/><child link="wheel"/><axis xyz="0 1 0"/>
      <limit lower="-3" upper="3" effort="100" velocity="10"/>
    </joint>
    <joint name="weld" type="fixed"><parent link="base"/><child link="mark"/></joint>)");
  const RobotDescription robot = loadRobotDescription(file);
  const Joint& spin = robot.joint("spin");
  EXPECT_EQ(spin.type, Joint::Type::Continuous);
  EXPECT_DOUBLE_EQ(spin.lower, 0.0);
  EXPECT_DOUBLE_EQ(spin.upper, 0.0);
  EXPECT_DOUBLE_EQ(spin.effort, 100.0);
  const Joint& weld = robot.joint("weld");
  EXPECT_EQ(weld.type, Joint::Type::Fixed);
  EXPECT_TRUE(weld.axis_J.isZero());
}

TEST_F(LoadRobotDescription, MissingFileNamesTheFile) {
  const fs::path file = dir_ / "absent.urdf";
  const std::string message = loadError(file);
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("no such file"));
}

// A name longer than the system's 255-byte limit cannot even be looked up;
// std::filesystem threw its own error (tests/fuzz/regressions/urdf/).
TEST_F(LoadRobotDescription, FileNameTooLongToLookUpIsAMissingFile) {
  const fs::path file = dir_ / (std::string(300, 'x') + ".urdf");
  EXPECT_THAT(loadError(file), HasSubstr("no such file"));
}

TEST_F(LoadRobotDescription, EmptyFileNameIsRefused) {
  EXPECT_THAT(loadError(""), HasSubstr("<empty file name>"));
}

TEST_F(LoadRobotDescription, FolderInsteadOfFileNamesTheFolder) {
  EXPECT_THAT(loadError(dir_), HasSubstr(dir_.string()));
}

TEST_F(LoadRobotDescription, MalformedXmlNamesFileAndLine) {
  const fs::path file =
      write("broken.urdf", "<robot name=\"test\">\n  <link name=\"a\">\n</robot>\n");
  const std::string message = loadError(file);
  EXPECT_THAT(message, HasSubstr(file.string() + ":"));
  EXPECT_THAT(message, HasSubstr("malformed XML"));
}

TEST_F(LoadRobotDescription, XmlThatIsNoRobotIsRefused) {
  const fs::path file = write("scene.urdf", "<scene/>\n");
  const std::string message = loadError(file);
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("not a valid URDF"));
}

TEST_F(LoadRobotDescription, MissingMeshNamesFileMeshAndLink) {
  const fs::path file = writeRobot(R"(
    <link name="bonnet_holder"><visual>
      <geometry><mesh filename="meshes/missing.obj"/></geometry>
    </visual></link>)");
  const std::string message = loadError(file);
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("meshes/missing.obj"));
  EXPECT_THAT(message, HasSubstr("bonnet_holder"));
}

TEST_F(LoadRobotDescription, MeshNameTooLongToLookUpIsAMissingMesh) {
  const fs::path file = writeRobot("<link name=\"body\"><visual><geometry><mesh filename=\"" +
                                   std::string(300, 'x') + ".obj\"/></geometry></visual></link>");
  const std::string message = loadError(file);
  EXPECT_THAT(message, HasSubstr("body"));
  EXPECT_THAT(message, HasSubstr("no such file"));
}

TEST_F(LoadRobotDescription, PackageUriMeshResolvesOnThePackagePathFirstFolderFirst) {
  // As ROS: package://NAME/REST is REST in NAME under the first folder of
  // the package path that holds a folder NAME.
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const fs::path in_second = write("second/tractor_description/meshes/bonnet.obj", triangle);
  write("third/tractor_description/meshes/bonnet.obj", triangle);
  fs::create_directories(dir_ / "first" / "other_description");
  const fs::path file = writeRobot(R"(
    <link name="body"><visual>
      <geometry><mesh filename="package://tractor_description/meshes/bonnet.obj"/></geometry>
    </visual></link>)");
  const RobotDescription robot =
      loadRobotDescription(file, {dir_ / "first", dir_ / "second", dir_ / "third"});
  EXPECT_EQ(robot.link("body").visuals.at(0).mesh_file, in_second);
}

// package://p/../../../../etc/passwd was read as a mesh.
TEST_F(LoadRobotDescription, APackageUriThatLeavesItsPackageIsRefused) {
  fs::create_directories(dir_ / "src" / "p");
  const fs::path file = writeRobot(R"(
    <link name="body"><visual>
      <geometry><mesh filename="package://p/../../../../etc/passwd"/></geometry>
    </visual></link>)");
  try {
    loadRobotDescription(file, {dir_ / "src"});
    FAIL() << "a package:// path above its package was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("leaves its package 'p'"));
  }
}

// A folder named as a mesh is said to be a folder, not reported missing.
TEST_F(LoadRobotDescription, AFolderGivenAsAMeshIsSaidToBeOne) {
  fs::create_directories(dir_ / "meshes" / "bonnet.obj");
  const fs::path file = writeRobot(R"(
    <link name="body"><visual>
      <geometry><mesh filename="meshes/bonnet.obj"/></geometry>
    </visual></link>)");
  EXPECT_THAT(loadError(file), HasSubstr("is a directory, not a regular file"));
}

TEST_F(LoadRobotDescription, PackageUriWithoutAPackagePathNamesTheKey) {
  const fs::path file = writeRobot(R"(
    <link name="body"><visual>
      <geometry><mesh filename="package://tractor/meshes/bonnet.obj"/></geometry>
    </visual></link>)");
  const std::string message = loadError(file);
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("package://tractor/meshes/bonnet.obj"));
  EXPECT_THAT(message, HasSubstr("models.package_path"));
}

TEST_F(LoadRobotDescription, PackageNotOnThePackagePathListsTheFolders) {
  fs::create_directories(dir_ / "src");
  const fs::path file = writeRobot(R"(
    <link name="body"><visual>
      <geometry><mesh filename="package://tractor/meshes/bonnet.obj"/></geometry>
    </visual></link>)");
  std::string message;
  try {
    loadRobotDescription(file, {dir_ / "src"});
  } catch (const InputError& error) {
    message = error.what();
  }
  EXPECT_THAT(message, HasSubstr("link 'body'"));
  EXPECT_THAT(message, HasSubstr("no folder 'tractor'"));
  EXPECT_THAT(message, HasSubstr((dir_ / "src").string()));
}

TEST_F(LoadRobotDescription, FileUriMeshIsResolved) {
  const fs::path mesh = write("part.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const fs::path file =
      writeRobot("<link name=\"body\"><visual><geometry><mesh filename=\"file://" + mesh.string() +
                 "\"/></geometry></visual></link>");
  EXPECT_EQ(loadRobotDescription(file).link("body").visuals.at(0).mesh_file, mesh);
}

TEST_F(LoadRobotDescription, NegativeMassNamesFileAndLink) {
  const fs::path file = writeRobot(R"(
    <link name="chassis"><inertial>
      <mass value="-1400"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial></link>)");
  const std::string message = loadError(file);
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("link 'chassis'"));
  EXPECT_THAT(message, HasSubstr("mass is -1400 kg"));
}

TEST_F(LoadRobotDescription, ZeroMassIsRefused) {
  const fs::path file = writeRobot(R"(
    <link name="chassis"><inertial>
      <mass value="0"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial></link>)");
  EXPECT_THAT(loadError(file), HasSubstr("mass is 0 kg"));
}

TEST_F(LoadRobotDescription, InertiaNoBodyCanHaveIsRefused) {
  // 1 + 1 < 5: no mass distribution gives these principal moments.
  const fs::path file = writeRobot(R"(
    <link name="frame"><inertial>
      <mass value="10"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="5"/>
    </inertial></link>)");
  const std::string message = loadError(file);
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("link 'frame': inertia"));
}

TEST_F(LoadRobotDescription, VisualWithoutGeometryIsRefused) {
  // urdfdom only logs this and drops the visual; the loader must not.
  const fs::path file =
      writeRobot(R"(<link name="hood"><visual><origin xyz="0 0 1"/></visual></link>)");
  const std::string message = loadError(file);
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("hood"));
}

TEST_F(LoadRobotDescription, JointToAMissingLinkIsRefused) {
  const fs::path file = writeRobot(R"(
    <link name="chassis"/>
    <joint name="hitch_joint" type="fixed"><parent link="chassis"/><child link="hitch"/></joint>)");
  const std::string message = loadError(file);
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("hitch"));
}

TEST_F(LoadRobotDescription, NegativeShapeSizeIsRefused) {
  const fs::path file = writeRobot(
      R"(<link name="toolbar"><collision><geometry><box size="0.1 -1.8 0.1"/></geometry></collision></link>)");
  const std::string message = loadError(file);
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("link 'toolbar'"));
}

TEST_F(LoadRobotDescription, ZeroJointAxisIsRefused) {
  const fs::path file = writeRobot(R"(
    <link name="rail"/><link name="carriage"/>
    <joint name="side_shift" type="prismatic">
      <parent link="rail"/><child link="carriage"/><axis xyz="0 0 0"/>
      <limit lower="-0.15" upper="0.15" effort="17600" velocity="0.3"/>
    </joint>)");
  const std::string message = loadError(file);
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("joint 'side_shift': axis is zero"));
}

}  // namespace
}  // namespace rowsim::model
