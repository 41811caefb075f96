#include "sim/model/urdf_conversion.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "sim/core/input_error.hpp"
#include "sim/model/mesh_path.hpp"

namespace rowsim::model {
namespace {

// URDF files print inertias to a few significant digits, so a flat plate's
// Izz = Ixx + Iyy can come out a little above the sum after rounding.
constexpr double kInertiaRoundingTolerance = 1e-3;  // relative [-]

std::string number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return X;
}

void requirePositive(double value, const std::string& what, const std::filesystem::path& source,
                     const std::string& link_name) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw InputError(source, "link '" + link_name + "': " + what + " is " + number(value) +
                                 ", expected a positive size in metres");
  }
}

Shape toShape(const urdf::Geometry& geometry, const urdf::Pose& origin,
              const std::filesystem::path& source, const PackagePath& packages,
              const std::string& link_name) {
  Shape shape;
  shape.X_LS = toIsometry(origin);
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      shape.kind = Shape::Kind::Box;
      shape.box_size_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      for (int axis = 0; axis < 3; ++axis) {
        requirePositive(shape.box_size_m[axis], "a box size", source, link_name);
      }
      return shape;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      shape.kind = Shape::Kind::Cylinder;
      shape.radius_m = cylinder.radius;
      shape.length_m = cylinder.length;
      requirePositive(shape.radius_m, "a cylinder radius", source, link_name);
      requirePositive(shape.length_m, "a cylinder length", source, link_name);
      return shape;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
      shape.kind = Shape::Kind::Sphere;
      shape.radius_m = sphere.radius;
      requirePositive(shape.radius_m, "a sphere radius", source, link_name);
      return shape;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      shape.kind = Shape::Kind::Mesh;
      shape.mesh_file = resolveMeshFile(mesh.filename, source, packages, link_name);
      shape.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      return shape;
    }
  }
  throw InputError(source, "link '" + link_name + "': a geometry of a kind rowsim does not know");
}

Inertial toInertial(const urdf::Inertial& inertial, const std::filesystem::path& source,
                    const std::string& link_name) {
  if (!(inertial.mass > 0) || !std::isfinite(inertial.mass)) {
    throw InputError(source, "link '" + link_name + "': mass is " + number(inertial.mass) +
                                 " kg, expected a positive mass");
  }
  Eigen::Matrix3d inertia_I;                              // in the <inertial> element's own frame I
  inertia_I << inertial.ixx, inertial.ixy, inertial.ixz,  //
      inertial.ixy, inertial.iyy, inertial.iyz,           //
      inertial.ixz, inertial.iyz, inertial.izz;
  const Eigen::Isometry3d X_LI = toIsometry(inertial.origin);

  Inertial result;
  result.mass_kg = inertial.mass;
  result.com_L_m = X_LI.translation();
  result.inertia_kg_m2 = X_LI.linear() * inertia_I * X_LI.linear().transpose();

  // A rigid body's principal moments are positive and each is at most the
  // sum of the other two; anything else makes the physics engine misbehave.
  const Eigen::Vector3d principal =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(result.inertia_kg_m2).eigenvalues();
  if (!(principal.minCoeff() > 0) ||
      principal.maxCoeff() >
          (principal.sum() - principal.maxCoeff()) * (1 + kInertiaRoundingTolerance)) {
    throw InputError(source, "link '" + link_name + "': inertia has principal moments " +
                                 number(principal[0]) + ", " + number(principal[1]) + ", " +
                                 number(principal[2]) +
                                 " kg m^2; a rigid body needs them positive and each at most "
                                 "the sum of the other two");
  }
  return result;
}

Rgba toColour(const urdf::Visual& visual) {
  if (!visual.material) return Shape{}.colour;
  const urdf::Color& c = visual.material->color;
  return {c.r, c.g, c.b, c.a};
}

// urdfdom drops a <visual> or <collision> whose geometry fails to parse; this
// guards against one that comes through without geometry all the same.
const urdf::Geometry& requireGeometry(const urdf::GeometrySharedPtr& geometry,
                                      const std::filesystem::path& source,
                                      const std::string& link_name) {
  if (!geometry) throw InputError(source, "link '" + link_name + "': a shape without <geometry>");
  return *geometry;
}

Link toLink(const urdf::Link& link, const std::filesystem::path& source,
            const PackagePath& packages) {
  Link result;
  result.name = link.name;
  if (link.inertial) result.inertial = toInertial(*link.inertial, source, link.name);
  for (const auto& visual : link.visual_array) {
    result.visuals.push_back(toShape(requireGeometry(visual->geometry, source, link.name),
                                     visual->origin, source, packages, link.name));
    result.visuals.back().colour = toColour(*visual);
  }
  for (const auto& collision : link.collision_array) {
    result.collisions.push_back(toShape(requireGeometry(collision->geometry, source, link.name),
                                        collision->origin, source, packages, link.name));
  }
  return result;
}

Joint::Type toJointType(int urdf_type) {
  switch (urdf_type) {
    case urdf::Joint::FIXED:
      return Joint::Type::Fixed;
    case urdf::Joint::CONTINUOUS:
      return Joint::Type::Continuous;
    case urdf::Joint::REVOLUTE:
      return Joint::Type::Revolute;
    case urdf::Joint::PRISMATIC:
      return Joint::Type::Prismatic;
    default:
      return Joint::Type::Other;
  }
}

Joint toJoint(const urdf::Joint& joint, const std::filesystem::path& source) {
  Joint result;
  result.name = joint.name;
  result.type = toJointType(joint.type);
  result.parent = joint.parent_link_name;
  result.child = joint.child_link_name;
  result.X_PJ = toIsometry(joint.parent_to_joint_origin_transform);

  // urdfdom leaves the axis zero where the joint type has none.
  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  const bool has_axis = joint.type != urdf::Joint::FIXED && joint.type != urdf::Joint::FLOATING;
  if (has_axis) {
    if (!(axis.norm() > 0)) {
      throw InputError(source, "joint '" + joint.name + "': axis is zero, expected a direction");
    }
    result.axis_J = axis.normalized();
  }

  if (joint.limits) {
    if (result.type != Joint::Type::Continuous) {
      result.lower = joint.limits->lower;
      result.upper = joint.limits->upper;
    }
    result.effort = joint.limits->effort;
    result.velocity = joint.limits->velocity;
  }
  return result;
}

// Lists the link and the subtree below it, parent before child.
void appendSubtree(const urdf::ModelInterface& model, const urdf::Link& link,
                   const std::filesystem::path& source, const PackagePath& packages,
                   RobotDescription& description) {
  description.links.push_back(toLink(link, source, packages));
  for (const auto& child_joint : link.child_joints) {
    description.joints.push_back(toJoint(*child_joint, source));
    appendSubtree(model, *model.getLink(child_joint->child_link_name), source, packages,
                  description);
  }
}

}  // namespace

RobotDescription toRobotDescription(const urdf::ModelInterface& model,
                                    const std::filesystem::path& source,
                                    const PackagePath& packages) {
  RobotDescription description;
  description.name = model.getName();
  description.source = source;
  description.root_link = model.getRoot()->name;
  appendSubtree(model, *model.getRoot(), source, packages, description);
  return description;
}

}  // namespace rowsim::model
