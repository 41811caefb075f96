#pragma once
// Conversions between Bullet's and Eigen's vector and pose types.

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>

namespace rowsim::world {

inline btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()),
                   static_cast<btScalar>(v.z()));
}

inline Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btTransform toBt(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.rotation());
  return btTransform(btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()),
                                  static_cast<btScalar>(q.z()), static_cast<btScalar>(q.w())),
                     toBt(Eigen::Vector3d(X.translation())));
}

inline Eigen::Isometry3d toEigen(const btTransform& X) {
  const btQuaternion q = X.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = toEigen(X.getOrigin());
  return out;
}

}  // namespace rowsim::world
