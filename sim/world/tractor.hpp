#pragma once
// The tractor as a Bullet ray-cast vehicle built from its URDF: the chassis
// link's inertial becomes the body (frame at the centre of mass), each
// wheel link's collision cylinder a ray-cast wheel at its joint's position,
// standing on the plane of its contact patch on the ground surface
// (tyre_footprint.hpp).
// The chassis frame C of the URDF (rear axle centre, x forward, y left,
// z up) is kept as a fixed offset from the body's centre of mass.

#include <BulletDynamics/Vehicle/btRaycastVehicle.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <array>

#include "sim/model/model_names.hpp"
#include "sim/model/robot_description.hpp"
#include "sim/world/ground_surface.hpp"
#include "sim/world/physics_world.hpp"

namespace rowsim::world {

struct TractorGeometry {
  double wheelbase_m = 0;       // rear axle to front axle [m]
  double mass_kg = 0;           // chassis with wheels [kg]
  Eigen::Vector3d p_C_hitch_m;  // hitch point in the chassis frame [m]
};

class Tractor {
 public:
  // The wheel links in the order of X_W_wheel's index.
  static constexpr std::array<const char*, 4> kWheelLinks = {
      model::names::kWheelFrontLeft, model::names::kWheelFrontRight, model::names::kWheelRearLeft,
      model::names::kWheelRearRight};

  // Builds the tractor standing at X_W_ground: the point of the ground under
  // its rear axle centre, x along its heading. The chassis frame starts a
  // rear wheel's radius above it, and the tractor settles onto its tyres in
  // the first tenths of a second. Its tyres stand on `ground`, which must
  // outlive it.
  Tractor(PhysicsWorld& world, const model::RobotDescription& urdf, const GroundSurface& ground,
          const Eigen::Isometry3d& X_W_ground);

  const TractorGeometry& geometry() const { return geometry_; }

  // Front wheel steering angle [rad, +left]; engine force on the rear wheels [N, +forward].
  void drive(double steer_rad, double engine_force_n);

  Eigen::Isometry3d X_WC() const;            // chassis frame pose, world
  double forwardSpeed_m_s() const;           // along the chassis x axis [m/s]
  double heading_rad() const;                // yaw of the chassis x axis from world x [rad, +left]
  Eigen::Isometry3d X_W_wheel(int i) const;  // wheel i pose (0 FL, 1 FR, 2 RL, 3 RR), world
  btRigidBody* body() { return body_; }
  const Eigen::Isometry3d& X_Com_C() const {
    return X_Com_C_;
  }  // chassis frame in the body (COM) frame

 private:
  TractorGeometry geometry_;
  Eigen::Isometry3d X_Com_C_;
  btRigidBody* body_ = nullptr;
  btRaycastVehicle* vehicle_ = nullptr;  // owned by the world
  std::unique_ptr<btVehicleRaycaster> raycaster_;
};

}  // namespace rowsim::world
