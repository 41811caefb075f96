#pragma once
// The implement on the hydraulic side-shift slide, built from its URDF: the
// link the slide joint moves (`implement_frame`) becomes a Bullet body hung
// from a carrier (the tractor's chassis, or the rig's fixed frame) by a
// slider constraint along the slide joint's (`side_shift`) axis, with the
// joint's limits as end stops. The
// cylinder's force (sim/hydraulics/cylinder) pushes the implement along the
// slide and the carrier back; the guides' and seals' friction acts through
// the slider's motor, held at zero relative speed with at most the friction
// force; inertia, the end stops and the soil's drag all act through Bullet.
//
// Frames: F slide frame (= the URDF root, `hitch_frame`, at the tractor's
// hitch point), I implement frame, S laser sensor (optical centre).

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <string>

#include "sim/model/robot_description.hpp"
#include "sim/world/body_pose.hpp"
#include "sim/world/physics_world.hpp"

namespace rowsim::world {

struct ImplementMount {
  btRigidBody* carrier = nullptr;      // body the slide frame is fixed to
  Eigen::Isometry3d X_CarrierCom_F;    // slide frame in the carrier's body (COM) frame
  Eigen::Isometry3d X_WF;              // slide frame in the world at the start
  double stroke_m = 0.15;              // end stops at +-stroke [m]
  double sensor_lateral_offset_m = 0;  // sensor left of the frame centre [m]
};

// Which of the implement URDF's joints and links play which part (scenario
// keys implement.slide_joint, implement.sensor_link; docs/models.md). The
// URDF's root link is the hitch frame; the slide joint's child is the frame
// the slide moves.
struct ImplementRoles {
  std::string slide_joint;  // prismatic, from the hitch frame to the moving frame
  std::string sensor_link;  // the crop-row sensor, fixed to the moving frame
};

// Friction of the slide: its guides under the implement's weight and the
// cylinder's seals, against the slide's relative motion.
struct SlideFriction {
  double coulomb_n = 0;          // while sliding [N, >= 0]
  double static_n = 0;           // to break away from rest [N, >= coulomb_n]
  double viscous_n_s_per_m = 0;  // seals' viscous drag [N s/m, >= 0]
  double stick_speed_m_s = 0;    // slower than this the slide is at rest [m/s, > 0]
};

class Implement {
 public:
  Implement(PhysicsWorld& world, const model::RobotDescription& urdf, const ImplementRoles& roles,
            const ImplementMount& mount);

  // For the next step: the cylinder's force on the implement along the
  // slide [N, +left] (and its reaction on the carrier), against the slide's
  // friction.
  void actuateSlide(double cylinder_force_n, const SlideFriction& friction);
  // Lateral drag of tines in soil: a force against the implement's lateral
  // velocity over the ground [N s/m].
  void applySoilDrag(double drag_n_s_per_m);

  // Each measured from the bodies' poses now.
  double slidePosition_m() const;    // implement offset along the slide from centre [m, +left]
  double slideVelocity_m_s() const;  // of the implement against the carrier [m/s, +left]
  Eigen::Isometry3d X_WI() const;    // implement frame, world
  Eigen::Isometry3d X_WS() const;    // sensor frame, world
  // Moves the sensor on its mount by dz_m (the operator sets its height).
  void raiseSensor(double dz_m);
  double mass_kg() const { return mass_kg_; }

 private:
  // Brings the slider's frame (Bullet's calculated transforms) to the
  // bodies' poses now; the constraint's own copy is one solve old.
  void measureSlideFrame() const;

  btRigidBody* body_ = nullptr;
  btRigidBody* carrier_ = nullptr;        // the mount's carrier
  btSliderConstraint* slider_ = nullptr;  // owned by the world
  Eigen::Isometry3d X_Com_I_;             // implement frame in its body (COM) frame
  Eigen::Isometry3d X_I_S_;               // sensor in the implement frame
  BodyPose pose_;                         // X_WI, converted once per step
  double mass_kg_ = 0;
};

}  // namespace rowsim::world
