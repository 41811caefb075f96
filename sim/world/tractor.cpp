#include "sim/world/tractor.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "sim/core/input_error.hpp"
#include "sim/geometry/triangle_mesh.hpp"
#include "sim/world/bullet_eigen.hpp"
#include "sim/world/tyre_footprint.hpp"

namespace rowsim::world {
namespace {

// Bullet's vehicle asks, once a step for each wheel, where the ray down its
// suspension from the wheel's hard point meets the ground. The answer here
// is where it meets the support plane of the wheel's contact patch
// (tyre_footprint.hpp), from the ground surface's heights rather than a
// Bullet ray test: the tyre averages the soil's clods as a real one does,
// and 25 height lookups cost less than one ray test on the heightfield.
class FootprintRaycaster : public btVehicleRaycaster {
 public:
  explicit FootprintRaycaster(const GroundSurface& ground) : ground_(ground) {}

  // The vehicle whose wheels ask, and each wheel's patch in its order.
  void attach(const btRaycastVehicle& vehicle, std::vector<TyreFootprint> patches) {
    vehicle_ = &vehicle;
    patches_ = std::move(patches);
  }

  void* castRay(const btVector3& from, const btVector3& to,
                btVehicleRaycasterResult& result) override {
    const int index = askingWheel(from);
    const btWheelInfo& wheel = vehicle_->getWheelInfo(index);
    const Eigen::Vector3d a_W = toEigen(from);
    const Eigen::Vector3d ray_W = toEigen(to) - a_W;
    // The patch is centred where the ray reaches the ground height under
    // its start (the ray leans with the chassis, by a few degrees).
    const double z_m = ground_.height_m(a_W.x(), a_W.y());
    const double reach = ray_W.z() < 0.0 ? std::clamp((z_m - a_W.z()) / ray_W.z(), 0.0, 1.0) : 0.0;
    const Eigen::Vector3d centre_W = a_W + reach * ray_W;
    const SupportPlane plane =
        supportPlane(ground_, patches_[static_cast<std::size_t>(index)], centre_W.head<2>(),
                     toEigen(wheel.m_raycastInfo.m_wheelAxleWS));
    const double approach = plane.normal_W.dot(ray_W);
    if (!(approach < 0.0)) return nullptr;  // the ray runs along or away from the plane
    const double fraction = plane.normal_W.dot(plane.point_W - a_W) / approach;
    if (fraction > 1.0) return nullptr;  // the ground is beyond the suspension's reach
    const double on_ray = std::max(fraction, 0.0);
    result.m_hitPointInWorld = toBt(a_W + on_ray * ray_W);
    result.m_hitNormalInWorld = toBt(plane.normal_W);
    result.m_distFraction = static_cast<btScalar>(on_ray);
    // Bullet's vehicle only asks for a body to know the ray hit; it then
    // takes the ground as its fixed body in any case.
    return &btTypedConstraint::getFixedBody();
  }

 private:
  // The vehicle casts from the wheel's hard point, which it has just set.
  int askingWheel(const btVector3& from) const {
    int nearest = 0;
    btScalar best = BT_LARGE_FLOAT;
    for (int i = 0; i < vehicle_->getNumWheels(); ++i) {
      const btScalar d = vehicle_->getWheelInfo(i).m_raycastInfo.m_hardPointWS.distance2(from);
      if (d < best) {
        best = d;
        nearest = i;
      }
    }
    return nearest;
  }

  const GroundSurface& ground_;
  const btRaycastVehicle* vehicle_ = nullptr;
  std::vector<TyreFootprint> patches_;  // in the vehicle's wheel order
};

// Suspension of a tractor is its tyres: stiff, lightly damped. Bullet's
// suspension parameters are per unit chassis mass.
constexpr double kStaticDeflection_m = 0.02;  // tyre deflection under the static load [m]
constexpr double kDampingRatio = 0.3;         // tyre damping
constexpr double kSuspensionRest_m = 0.10;    // ray start above the wheel centre
constexpr double kTyreFriction = 0.9;         // tyre-soil friction coefficient
constexpr double kGravity_m_s2 = 9.81;

struct WheelSize {
  double radius_m;
  double width_m;
};

void warn(const model::RobotDescription& urdf, const std::string& what) {
  std::cerr << "rowsim: warning: " << urdf.source.string() << ": " << what << "\n";
}

// The wheel's radius and width from its collision cylinder; failing that,
// from its visual cylinder or visual mesh, with a warning that says so
// (such a model was drawn, not built for physics). `axle_L` is the wheel
// joint's axis in the wheel link's frame.
WheelSize wheelSize(const model::RobotDescription& urdf, const model::Link& link,
                    const Eigen::Vector3d& axle_L) {
  for (const model::Shape& shape : link.collisions) {
    if (shape.kind == model::Shape::Kind::Cylinder) return {shape.radius_m, shape.length_m};
  }
  for (const model::Shape& shape : link.visuals) {
    if (shape.kind != model::Shape::Kind::Cylinder) continue;
    warn(urdf, "wheel link '" + link.name +
                   "' has no collision cylinder; its visual cylinder gives the wheel's radius "
                   "and width");
    return {shape.radius_m, shape.length_m};
  }
  for (const model::Shape& shape : link.visuals) {
    if (shape.kind != model::Shape::Kind::Mesh) continue;
    // The mesh's extent about the axle: the farthest vertex from the axle
    // line is the radius, the spread along it the width.
    const geometry::TriangleMesh mesh = geometry::loadTriangleMesh(shape.mesh_file);
    const Eigen::Vector3d axle = axle_L.normalized();
    double radius_m = 0, lo_m = 0, hi_m = 0;
    bool first = true;
    for (const Eigen::Vector3d& v : mesh.vertices_m) {
      const Eigen::Vector3d p_L = shape.X_LS * Eigen::Vector3d(v.cwiseProduct(shape.mesh_scale));
      const double along = p_L.dot(axle);
      radius_m = std::max(radius_m, (p_L - along * axle).norm());
      lo_m = first ? along : std::min(lo_m, along);
      hi_m = first ? along : std::max(hi_m, along);
      first = false;
    }
    if (radius_m > 0 && hi_m > lo_m) {
      warn(urdf, "wheel link '" + link.name +
                     "' has no collision cylinder; its visual mesh gives the wheel's radius (" +
                     std::to_string(radius_m) + " m) and width (" + std::to_string(hi_m - lo_m) +
                     " m)");
      return {radius_m, hi_m - lo_m};
    }
  }
  throw InputError(urdf.source, "wheel link '" + link.name +
                                    "' needs a cylinder collision geometry (or a visual "
                                    "cylinder or mesh) giving the wheel's radius and width");
}

// The joint that moves a wheel link.
const model::Joint& wheelJoint(const model::RobotDescription& urdf, const std::string& wheel) {
  for (const model::Joint& joint : urdf.joints) {
    if (joint.child == wheel) return joint;
  }
  throw InputError(urdf.source,
                   "wheel link '" + wheel + "' is the model's root: no joint turns it");
}

// A wheel turns on a continuous or revolute joint about the chassis's y axis.
void checkWheelJoint(const model::RobotDescription& urdf, const std::string& wheel,
                     const Eigen::Isometry3d& X_C_wheel) {
  const model::Joint& joint = wheelJoint(urdf, wheel);
  if (joint.type != model::Joint::Type::Continuous && joint.type != model::Joint::Type::Revolute) {
    throw InputError(urdf.source, "joint '" + joint.name + "' of wheel link '" + wheel +
                                      "' must be continuous or revolute, to let the wheel turn");
  }
  const Eigen::Vector3d axis_C = X_C_wheel.linear() * joint.axis_J;
  constexpr double kAlignedCos = 0.99;  // within 8 deg of the chassis's y axis
  if (!(std::abs(axis_C.normalized().y()) >= kAlignedCos)) {
    std::ostringstream axis;
    axis << axis_C.x() << " " << axis_C.y() << " " << axis_C.z();
    throw InputError(urdf.source, "joint '" + joint.name + "' of wheel link '" + wheel +
                                      "' turns about (" + axis.str() +
                                      ") in the chassis frame; a wheel turns about the "
                                      "chassis's y axis (0 1 0)");
  }
}

}  // namespace

Tractor::Tractor(PhysicsWorld& world, const model::RobotDescription& urdf,
                 const TractorRoles& roles, const GroundSurface& ground,
                 const Eigen::Isometry3d& X_W_ground)
    : wheel_links_(roles.wheels), steered_(roles.steered) {
  const model::Link& chassis = urdf.link(roles.chassis);
  if (!chassis.inertial) {
    throw InputError(urdf.source, "link '" + roles.chassis +
                                      "' (tractor.chassis_link) needs an <inertial>: its mass "
                                      "and inertia are the tractor body's");
  }
  for (const std::string& name : roles.wheels) urdf.link(name);  // the first missing one fails
  // Frame C: the chassis link's axes, at the centre of the rear wheels.
  const Eigen::Isometry3d X_Root_L = urdf.X_RootLink(roles.chassis);
  const auto X_L = [&](const std::string& link) {
    return Eigen::Isometry3d(X_Root_L.inverse() * urdf.X_RootLink(link));
  };
  const Eigen::Vector3d p_L_rear_axle =
      0.5 * (X_L(roles.wheels[2]).translation() + X_L(roles.wheels[3]).translation());
  X_C_Root_ = Eigen::Translation3d(-p_L_rear_axle) * X_Root_L.inverse();
  const auto X_C = [&](const std::string& link) {
    return Eigen::Isometry3d(X_C_Root_ * urdf.X_RootLink(link));
  };
  std::array<WheelSize, 4> sizes{};
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const std::string& name = roles.wheels[i];
    checkWheelJoint(urdf, name, X_C(name));
    sizes[i] = wheelSize(urdf, urdf.link(name), wheelJoint(urdf, name).axis_J);
  }

  // Bullet's ray-cast wheels have no mass: the wheels' masses join the
  // chassis body (point masses at their centres, about the combined COM).
  const model::Inertial& inertial = *chassis.inertial;
  const Eigen::Vector3d chassis_com_C = inertial.com_L_m - p_L_rear_axle;
  double mass_kg = inertial.mass_kg;
  Eigen::Vector3d moment_m_kg = inertial.mass_kg * chassis_com_C;
  std::vector<std::pair<double, Eigen::Vector3d>> wheel_masses;
  for (const std::string& name : roles.wheels) {
    const model::Link& wheel = urdf.link(name);
    if (!wheel.inertial) continue;
    const Eigen::Vector3d p_C = X_C(name) * wheel.inertial->com_L_m;
    wheel_masses.emplace_back(wheel.inertial->mass_kg, p_C);
    mass_kg += wheel.inertial->mass_kg;
    moment_m_kg += wheel.inertial->mass_kg * p_C;
  }
  const Eigen::Vector3d com_C = moment_m_kg / mass_kg;
  const Eigen::Vector3d offset = chassis_com_C - com_C;
  Eigen::Vector3d inertia_diag =
      inertial.inertia_kg_m2.diagonal() +
      inertial.mass_kg * Eigen::Vector3d(offset.y() * offset.y() + offset.z() * offset.z(),
                                         offset.x() * offset.x() + offset.z() * offset.z(),
                                         offset.x() * offset.x() + offset.y() * offset.y());
  for (const auto& [m, p] : wheel_masses) {
    const Eigen::Vector3d d = p - com_C;
    inertia_diag +=
        m * Eigen::Vector3d(d.y() * d.y() + d.z() * d.z(), d.x() * d.x() + d.z() * d.z(),
                            d.x() * d.x() + d.y() * d.y());
  }
  geometry_.mass_kg = mass_kg;
  geometry_.p_C_hitch_m = roles.hitch_link ? X_C(*roles.hitch_link).translation()
                                           : Eigen::Vector3d(*roles.p_L_hitch_m - p_L_rear_axle);

  X_Com_C_ = Eigen::Isometry3d::Identity();
  X_Com_C_.translation() = -com_C;
  // A centimetre of drop onto the tyres, so no wheel starts in the ground.
  constexpr double kDrop_m = 0.01;
  Eigen::Isometry3d X_WC = X_W_ground;
  X_WC.translation() += (sizes[2].radius_m + kDrop_m) * X_W_ground.linear().col(2);
  const Eigen::Isometry3d X_W_com = X_WC * X_Com_C_.inverse();
  body_ = world.addMachineBody(mass_kg, inertia_diag, Eigen::Vector3d(1.0, 0.6, 0.5), X_W_com);

  auto raycaster = std::make_unique<FootprintRaycaster>(ground);
  FootprintRaycaster& caster = *raycaster;
  raycaster_ = std::move(raycaster);
  btRaycastVehicle::btVehicleTuning tuning;
  const double stiffness = kGravity_m_s2 / (4.0 * kStaticDeflection_m);
  const double omega = std::sqrt(4.0 * stiffness);
  tuning.m_suspensionStiffness = static_cast<btScalar>(stiffness);
  tuning.m_suspensionDamping = static_cast<btScalar>(kDampingRatio * omega / 2.0);
  tuning.m_suspensionCompression = tuning.m_suspensionDamping;
  tuning.m_maxSuspensionTravelCm = 8;
  tuning.m_frictionSlip = static_cast<btScalar>(kTyreFriction);
  tuning.m_maxSuspensionForce = static_cast<btScalar>(geometry_.mass_kg * kGravity_m_s2 * 2.0);
  auto vehicle = std::make_unique<btRaycastVehicle>(tuning, body_, raycaster_.get());
  vehicle->setCoordinateSystem(1, 2, 0);  // right = y index, up = z, forward = x
  vehicle_ = vehicle.get();

  double front_x = 0;
  double rear_x = 0;
  std::vector<TyreFootprint> patches;  // in the vehicle's wheel order
  for (int i = 0; i < 4; ++i) {
    const model::Link& link = urdf.link(roles.wheels[static_cast<std::size_t>(i)]);
    const WheelSize& size = sizes[static_cast<std::size_t>(i)];
    const double radius_m = size.radius_m;
    // The patch under the static load: the deflection the suspension is tuned to.
    patches.push_back(footprintOf(radius_m, size.width_m, kStaticDeflection_m));
    const Eigen::Vector3d p_C = X_C(link.name).translation();
    geometry_.wheels[static_cast<std::size_t>(i)] = {p_C, size.radius_m, size.width_m,
                                                     roles.steered[static_cast<std::size_t>(i)]};
    const Eigen::Vector3d p_com = X_Com_C_ * p_C + Eigen::Vector3d(0, 0, kSuspensionRest_m);
    const bool front = i < 2;
    // Axle -y makes Bullet's forward (ground normal x axle) point along +x.
    btWheelInfo& wheel = vehicle_->addWheel(toBt(p_com), btVector3(0, 0, -1), btVector3(0, -1, 0),
                                            static_cast<btScalar>(kSuspensionRest_m),
                                            static_cast<btScalar>(radius_m), tuning, front);
    wheel.m_rollInfluence = 1.0f;
    (front ? front_x : rear_x) += 0.5 * p_C.x();
  }
  caster.attach(*vehicle_, std::move(patches));
  geometry_.wheelbase_m = front_x - rear_x;
  if (!(geometry_.wheelbase_m > 0.5)) {
    throw InputError(urdf.source, "front wheels must be ahead of the rear wheels (wheelbase " +
                                      std::to_string(geometry_.wheelbase_m) + " m)");
  }
  world.addVehicle(std::move(vehicle));
}

void Tractor::drive(double steer_rad, double engine_force_n) {
  for (int i = 0; i < 4; ++i) {
    if (steered_[static_cast<std::size_t>(i)]) {
      vehicle_->setSteeringValue(static_cast<btScalar>(steer_rad), i);
    }
  }
  for (int i = 2; i < 4; ++i) {
    vehicle_->applyEngineForce(static_cast<btScalar>(0.5 * engine_force_n), i);
  }
}

Eigen::Isometry3d Tractor::X_WC() const { return pose_.X_WF(*body_, X_Com_C_); }

double Tractor::forwardSpeed_m_s() const {
  const Eigen::Isometry3d X = X_WC();
  return toEigen(body_->getLinearVelocity()).dot(X.linear().col(0));
}

double Tractor::heading_rad() const {
  const Eigen::Matrix3d R = X_WC().linear();
  return std::atan2(R(1, 0), R(0, 0));
}

Eigen::Isometry3d Tractor::X_W_wheel(int i) const {
  vehicle_->updateWheelTransform(i, true);
  return toEigen(vehicle_->getWheelInfo(i).m_worldTransform);
}

}  // namespace rowsim::world
