#pragma once
// Conversions between Eigen and Bullet types (both double precision here).

#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>

namespace herbert {

inline btVector3 toBt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline btQuaternion toBt(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }
inline Eigen::Quaterniond toEigen(const btQuaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }
inline btTransform toBt(const Eigen::Isometry3d& t) {
  return btTransform(toBt(Eigen::Quaterniond(t.rotation())), toBt(Eigen::Vector3d(t.translation())));
}
inline Eigen::Isometry3d toEigen(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = toEigen(t.getRotation()).toRotationMatrix();
  out.translation() = toEigen(t.getOrigin());
  return out;
}

}  // namespace herbert
