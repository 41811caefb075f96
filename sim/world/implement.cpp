#include "sim/world/implement.hpp"

#include <cmath>

#include "sim/core/input_error.hpp"
#include "sim/world/bullet_eigen.hpp"

namespace rowsim::world {
namespace {

// Bullet's slider moves along its frames' x axis: turn x onto the joint axis.
Eigen::Isometry3d alongAxis(const Eigen::Vector3d& axis) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), axis.normalized())
                   .toRotationMatrix();
  return X;
}

}  // namespace

Implement::Implement(PhysicsWorld& world, const model::RobotDescription& urdf,
                     const ImplementRoles& roles, const ImplementMount& mount) {
  const model::Joint& slide = urdf.joint(roles.slide_joint);
  if (slide.type != model::Joint::Type::Prismatic || slide.parent != urdf.root_link) {
    throw InputError(urdf.source, "joint '" + roles.slide_joint +
                                      "' (implement.slide_joint) must be prismatic, from the "
                                      "root link (the hitch frame, '" +
                                      urdf.root_link + "') to the frame it slides");
  }
  const model::Link& frame = urdf.link(slide.child);
  if (!frame.inertial) {
    throw InputError(urdf.source, "link '" + slide.child +
                                      "' (moved by implement.slide_joint) needs an <inertial>: "
                                      "its mass is what the slide moves");
  }
  mass_kg_ = frame.inertial->mass_kg;
  carrier_ = mount.carrier;

  const Eigen::Isometry3d X_FI = urdf.X_RootLink(slide.child);
  X_I_S_ = X_FI.inverse() * urdf.X_RootLink(roles.sensor_link);
  X_I_S_.translation().y() += mount.sensor_lateral_offset_m;
  X_Com_I_ = Eigen::Isometry3d::Identity();
  X_Com_I_.translation() = -frame.inertial->com_L_m;

  const Eigen::Isometry3d X_W_com = mount.X_WF * X_FI * X_Com_I_.inverse();
  body_ = world.addMachineBody(mass_kg_, frame.inertial->inertia_kg_m2.diagonal(),
                               Eigen::Vector3d(0.3, 0.8, 0.2), X_W_com);

  const Eigen::Vector3d axis_F = slide.X_PJ.linear() * slide.axis_J;
  const Eigen::Isometry3d X_F_slider = alongAxis(axis_F);
  const Eigen::Isometry3d in_carrier = mount.X_CarrierCom_F * X_F_slider;
  const Eigen::Isometry3d in_implement = X_Com_I_ * X_FI.inverse() * X_F_slider;
  auto slider = std::make_unique<btSliderConstraint>(*mount.carrier, *body_, toBt(in_carrier),
                                                     toBt(in_implement), true);
  slider->setLowerLinLimit(static_cast<btScalar>(-mount.stroke_m));
  slider->setUpperLinLimit(static_cast<btScalar>(mount.stroke_m));
  slider->setLowerAngLimit(0);
  slider->setUpperAngLimit(0);
  // End stops are steel on steel: no bounce.
  slider->setRestitutionLimLin(0);
  slider->setPoweredLinMotor(true);
  slider->setTargetLinMotorVelocity(0);
  slider->setMaxLinMotorForce(0);
  slider_ = slider.get();
  world.addConstraint(std::move(slider));
}

void Implement::actuateSlide(double cylinder_force_n, const SlideFriction& friction) {
  // The slide's speed, and with it its frame, from the bodies' poses now,
  // as the force acts on them.
  const double v_m_s = slideVelocity_m_s();
  const bool at_rest = std::abs(v_m_s) < friction.stick_speed_m_s;
  // Bullet's motor, held at zero speed since construction, with a force
  // cap is dry friction: it holds the slide while the other forces stay
  // under the cap.
  slider_->setMaxLinMotorForce(
      static_cast<btScalar>(at_rest ? friction.static_n : friction.coulomb_n));
  // The cylinder and the seals' viscous drag act between the bodies, at
  // the slide frame's origin.
  const double force_n = cylinder_force_n - friction.viscous_n_s_per_m * v_m_s;
  const btTransform& X_W_slider = slider_->getCalculatedTransformA();
  const btVector3 force_W = X_W_slider.getBasis().getColumn(0) * static_cast<btScalar>(force_n);
  body_->applyForce(force_W, X_W_slider.getOrigin() - body_->getCenterOfMassPosition());
  carrier_->applyForce(-force_W, X_W_slider.getOrigin() - carrier_->getCenterOfMassPosition());
}

void Implement::applySoilDrag(double drag_n_s_per_m) {
  if (drag_n_s_per_m <= 0) return;
  const Eigen::Vector3d lateral_W = X_WI().linear().col(1);
  const double v_lateral = toEigen(body_->getLinearVelocity()).dot(lateral_W);
  body_->applyCentralForce(toBt(Eigen::Vector3d(-drag_n_s_per_m * v_lateral * lateral_W)));
}

void Implement::measureSlideFrame() const {
  // Bullet keeps the slide's frame from its last solve, one step old.
  slider_->calculateTransforms(slider_->getRigidBodyA().getCenterOfMassTransform(),
                               slider_->getRigidBodyB().getCenterOfMassTransform());
}

double Implement::slidePosition_m() const {
  measureSlideFrame();
  slider_->testLinLimits();
  return slider_->getLinearPos();
}

double Implement::slideVelocity_m_s() const {
  measureSlideFrame();
  const btRigidBody& carrier = slider_->getRigidBodyA();
  const Eigen::Vector3d axis_W =
      toEigen(slider_->getCalculatedTransformA().getBasis().getColumn(0));
  return toEigen(body_->getLinearVelocity() - carrier.getLinearVelocity()).dot(axis_W);
}

Eigen::Isometry3d Implement::X_WI() const { return pose_.X_WF(*body_, X_Com_I_); }

Eigen::Isometry3d Implement::X_WS() const { return X_WI() * X_I_S_; }

void Implement::raiseSensor(double dz_m) { X_I_S_.translation().z() += dz_m; }

}  // namespace rowsim::world
