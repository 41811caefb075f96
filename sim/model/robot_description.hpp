#pragma once
// A robot model as the simulator uses it: links with mass properties, visual
// and collision shapes, and the joints between them, in plain Eigen types.
// loadRobotDescription() reads it from a URDF file; urdfdom's types stay in
// the .cpp files. docs/models.md says which names the simulator relies on.
//
// Units: SI (m, kg, kg m^2, rad, N). Frames: x forward, y left, z up.
// Naming: X_AB is the pose of frame B in frame A; L is a link frame, S a
// shape frame, P a joint's parent link frame, J the joint frame (which is
// also the child link's frame at zero joint position).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rowsim::model {

// Mass properties of one link.
struct Inertial {
  double mass_kg = 0;                                 // > 0 [kg]
  Eigen::Vector3d com_L_m = Eigen::Vector3d::Zero();  // centre of mass in L [m]
  Eigen::Matrix3d inertia_kg_m2 =
      Eigen::Matrix3d::Zero();  // about the centre of mass, in L's axes [kg m^2]
};

// Colour, each component in [0, 1].
struct Rgba {
  double r, g, b, a;
};

// One visual or collision shape of a link.
struct Shape {
  enum class Kind { Box, Cylinder, Sphere, Mesh };
  Kind kind = Kind::Box;
  Eigen::Vector3d box_size_m =
      Eigen::Vector3d::Zero();      // Box: full edge lengths along S's x, y, z [m]
  double radius_m = 0;              // Cylinder, Sphere: radius [m]
  double length_m = 0;              // Cylinder: length along S's z axis [m]
  std::filesystem::path mesh_file;  // Mesh: absolute path, checked to exist
  Eigen::Vector3d mesh_scale{1, 1,
                             1};  // Mesh: scale of the file's coordinates along S's x, y, z [-]
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  // shape frame S in link frame L [m]
  Rgba colour{0.6, 0.6, 0.6, 1.0};  // visuals: the URDF material's colour, this grey where it has
                                    // none; collisions: unused
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;  // absent for massless frames such as the tractor's `hitch`
  std::vector<Shape> visuals;        // for the renderer
  std::vector<Shape> collisions;     // for the physics
};

struct Joint {
  enum class Type { Fixed, Continuous, Revolute, Prismatic, Other };  // Other: floating, planar
  std::string name;
  Type type = Type::Fixed;
  std::string parent, child;  // link names
  Eigen::Isometry3d X_PJ =
      Eigen::Isometry3d::Identity();                 // joint frame J in parent link frame P [m]
  Eigen::Vector3d axis_J = Eigen::Vector3d::Zero();  // unit motion axis in J (planar: the plane's
                                                     // normal); zero for fixed and floating joints
  // Limits from the URDF's <limit>; all zero where it has none. Prismatic:
  // m, N, m/s; Revolute and Continuous: rad, N m, rad/s (Continuous has no
  // position limits).
  double lower = 0, upper = 0;  // joint position limits [m or rad]
  double effort = 0;            // largest actuator force or torque [N or N m]
  double velocity = 0;          // largest joint speed [m/s or rad/s]
};

struct RobotDescription {
  std::string name;              // the URDF's robot name
  std::filesystem::path source;  // absolute path of the URDF file it came from
  std::string root_link;         // the link no joint moves
  std::vector<Link> links;       // parent before child, the root first
  std::vector<Joint> joints;     // each before the joints below its child link

  // The link or joint with this name. Throws InputError naming `source`, the
  // missing name, the names the simulator needs and those this file has.
  const Link& link(const std::string& link_name) const;
  const Joint& joint(const std::string& joint_name) const;

  // Pose of a link's frame in the root link's frame, every joint at its zero
  // position [m]. Throws InputError for an unknown link.
  Eigen::Isometry3d X_RootLink(const std::string& link_name) const;
};

// The folders package://NAME/REST mesh URIs are looked up in, in order, as
// ROS looks them up on its package path: REST in NAME under the first folder
// that holds a folder NAME. Absolute paths.
using PackagePath = std::vector<std::filesystem::path>;

// Reads a URDF file. Mesh file names are resolved against the URDF's folder
// (or taken as absolute, also as file:// URIs, or as package:// URIs on
// `package_path`) and must exist. Throws
// InputError naming the file and what is wrong: a missing or unreadable file,
// malformed XML (with line and column), anything urdfdom rejects or reports
// as an error (its messages included), a missing or unloadable mesh file
// (with the link), a mass that is not positive, an inertia that no rigid body
// can have. A model this process read before, on the same package path, is
// copied instead where its URDF and its mesh files hold the same bytes.
RobotDescription loadRobotDescription(const std::filesystem::path& urdf_file,
                                      const PackagePath& package_path = {});

}  // namespace rowsim::model
