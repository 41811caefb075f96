#pragma once
// A body frame's world pose, converted from Bullet's once per change of the
// body's transform. A run asks for the implement's and the tractor's poses
// several times a step; the conversion (a quaternion from Bullet's matrix,
// normalised, back to a matrix, then the frame's offset) costs several
// times the comparison that finds the transform unchanged. The answer is
// the conversion's, bit for bit.

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <array>

#include "sim/world/bullet_eigen.hpp"

namespace rowsim::world {

class BodyPose {
 public:
  // The pose of frame F [m, world]: the body's centre-of-mass transform
  // times X_Com_F, F's fixed pose in the centre-of-mass frame.
  const Eigen::Isometry3d& X_WF(const btRigidBody& body, const Eigen::Isometry3d& X_Com_F) const {
    const btTransform& X = body.getCenterOfMassTransform();
    const std::array<btScalar, 12> key = {
        X.getBasis()[0][0], X.getBasis()[0][1], X.getBasis()[0][2], X.getBasis()[1][0],
        X.getBasis()[1][1], X.getBasis()[1][2], X.getBasis()[2][0], X.getBasis()[2][1],
        X.getBasis()[2][2], X.getOrigin().x(),  X.getOrigin().y(),  X.getOrigin().z()};
    if (!valid_ || key != key_) {
      X_WF_ = toEigen(X) * X_Com_F;
      key_ = key;
      valid_ = true;
    }
    return X_WF_;
  }

 private:
  // The last conversion and the transform it was made from (a cache: the
  // pose a const getter answers, not state of the body).
  mutable std::array<btScalar, 12> key_{};
  mutable Eigen::Isometry3d X_WF_ = Eigen::Isometry3d::Identity();
  mutable bool valid_ = false;
};

}  // namespace rowsim::world
