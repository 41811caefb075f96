#pragma once
// The tractor as a Bullet ray-cast vehicle built from its URDF, its links in
// the roles TractorRoles names: the chassis link's inertial becomes the body
// (frame at the centre of mass), each wheel link's collision cylinder a
// ray-cast wheel at its joint's position, standing on the plane of its
// contact patch on the ground surface (tyre_footprint.hpp). The chassis
// frame C (the chassis link's axes, x forward, y left, z up, at the centre
// of the rear wheels) is kept as a fixed offset from the body's centre of
// mass.

#include <BulletDynamics/Vehicle/btRaycastVehicle.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>

#include "sim/model/robot_description.hpp"
#include "sim/world/body_pose.hpp"
#include "sim/world/ground_surface.hpp"
#include "sim/world/physics_world.hpp"

namespace rowsim::world {

// Which links of the URDF play which part (scenario keys tractor.*_link,
// docs/models.md).
struct TractorRoles {
  std::string chassis;                    // the body: inertial, frame (x forward, y left, z up)
  std::array<std::string, 4> wheels;      // front-left, front-right, rear-left, rear-right
  std::array<bool, 4> steered{};          // which of them steer
  std::optional<std::string> hitch_link;  // the lower-link hitch point, or ...
  std::optional<Eigen::Vector3d> p_L_hitch_m;  // ... the point in the chassis link's frame [m]
};

struct WheelGeometry {
  Eigen::Vector3d p_C_m = Eigen::Vector3d::Zero();  // wheel centre in the chassis frame [m]
  double radius_m = 0;                              // tyre radius [m]
  double width_m = 0;                               // tyre width [m]
  bool steered = false;
};

struct TractorGeometry {
  double wheelbase_m = 0;               // rear axle to front axle [m]
  double mass_kg = 0;                   // chassis with wheels [kg]
  Eigen::Vector3d p_C_hitch_m;          // hitch point in the chassis frame [m]
  std::array<WheelGeometry, 4> wheels;  // front-left, front-right, rear-left, rear-right
};

class Tractor {
 public:
  // Builds the tractor standing at X_W_ground: the point of the ground under
  // its rear axle centre, x along its heading. The chassis frame starts a
  // rear wheel's radius above it, and the tractor settles onto its tyres in
  // the first tenths of a second. Its tyres stand on `ground`, which must
  // outlive it.
  Tractor(PhysicsWorld& world, const model::RobotDescription& urdf, const TractorRoles& roles,
          const GroundSurface& ground, const Eigen::Isometry3d& X_W_ground);

  const TractorGeometry& geometry() const { return geometry_; }

  // Front wheel steering angle [rad, +left]; engine force on the rear wheels [N, +forward].
  void drive(double steer_rad, double engine_force_n);

  Eigen::Isometry3d X_WC() const;            // chassis frame pose, world
  double forwardSpeed_m_s() const;           // along the chassis x axis [m/s]
  double heading_rad() const;                // yaw of the chassis x axis from world x [rad, +left]
  Eigen::Isometry3d X_W_wheel(int i) const;  // wheel i pose (0 FL, 1 FR, 2 RL, 3 RR), world
  const std::string& wheelLink(int i) const { return wheel_links_[static_cast<std::size_t>(i)]; }
  // The URDF's root link frame in the chassis frame C [m].
  const Eigen::Isometry3d& X_C_Root() const { return X_C_Root_; }
  btRigidBody* body() { return body_; }
  const Eigen::Isometry3d& X_Com_C() const {
    return X_Com_C_;
  }  // chassis frame in the body (COM) frame

 private:
  TractorGeometry geometry_;
  std::array<std::string, 4> wheel_links_;  // the wheels' URDF links, in X_W_wheel's order
  std::array<bool, 4> steered_{};           // which of them steer
  Eigen::Isometry3d X_C_Root_;              // the URDF's root link in C
  Eigen::Isometry3d X_Com_C_;
  BodyPose pose_;  // X_WC, converted once per step
  btRigidBody* body_ = nullptr;
  btRaycastVehicle* vehicle_ = nullptr;  // owned by the world
  std::unique_ptr<btVehicleRaycaster> raycaster_;
};

}  // namespace rowsim::world
