#include "sim/world/tractor.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "sim/core/input_error.hpp"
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

// The wheel's collision cylinder: its radius and its length (the tyre's width).
const model::Shape& wheelCylinder(const model::RobotDescription& urdf, const model::Link& link) {
  for (const auto& shape : link.collisions) {
    if (shape.kind == model::Shape::Kind::Cylinder) return shape;
  }
  throw InputError(urdf.source, "link '" + link.name +
                                    "' needs a cylinder collision geometry giving the wheel "
                                    "radius and width");
}

}  // namespace

Tractor::Tractor(PhysicsWorld& world, const model::RobotDescription& urdf,
                 const GroundSurface& ground, const Eigen::Isometry3d& X_W_ground) {
  const model::Link& chassis = urdf.link(model::names::kChassis);
  if (!chassis.inertial) throw InputError(urdf.source, "link 'chassis' needs an <inertial>");
  // Bullet's ray-cast wheels have no mass: the wheels' masses join the
  // chassis body (point masses at their centres, about the combined COM).
  const model::Inertial& inertial = *chassis.inertial;
  double mass_kg = inertial.mass_kg;
  Eigen::Vector3d moment_m_kg = inertial.mass_kg * inertial.com_L_m;
  std::vector<std::pair<double, Eigen::Vector3d>> wheel_masses;
  for (const char* name : kWheelLinks) {
    const model::Link& wheel = urdf.link(name);
    if (!wheel.inertial) continue;
    const Eigen::Vector3d p_C = urdf.X_RootLink(name).translation() + wheel.inertial->com_L_m;
    wheel_masses.emplace_back(wheel.inertial->mass_kg, p_C);
    mass_kg += wheel.inertial->mass_kg;
    moment_m_kg += wheel.inertial->mass_kg * p_C;
  }
  const Eigen::Vector3d com_C = moment_m_kg / mass_kg;
  const Eigen::Vector3d offset = inertial.com_L_m - com_C;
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
  geometry_.p_C_hitch_m = urdf.X_RootLink(model::names::kHitch).translation();

  X_Com_C_ = Eigen::Isometry3d::Identity();
  X_Com_C_.translation() = -com_C;
  // A centimetre of drop onto the tyres, so no wheel starts in the ground.
  constexpr double kDrop_m = 0.01;
  Eigen::Isometry3d X_WC = X_W_ground;
  X_WC.translation() +=
      (wheelCylinder(urdf, urdf.link(model::names::kWheelRearLeft)).radius_m + kDrop_m) *
      X_W_ground.linear().col(2);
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
    const model::Link& link = urdf.link(kWheelLinks[i]);
    const model::Shape& cylinder = wheelCylinder(urdf, link);
    const double radius_m = cylinder.radius_m;
    // The patch under the static load: the deflection the suspension is tuned to.
    patches.push_back(footprintOf(radius_m, cylinder.length_m, kStaticDeflection_m));
    const Eigen::Vector3d p_C = urdf.X_RootLink(kWheelLinks[i]).translation();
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
  for (int i = 0; i < 2; ++i) vehicle_->setSteeringValue(static_cast<btScalar>(steer_rad), i);
  for (int i = 2; i < 4; ++i) {
    vehicle_->applyEngineForce(static_cast<btScalar>(0.5 * engine_force_n), i);
  }
}

Eigen::Isometry3d Tractor::X_WC() const {
  return toEigen(body_->getCenterOfMassTransform()) * X_Com_C_;
}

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
