#include "render/view_volume.hpp"

#include <algorithm>
#include <cmath>

namespace herbert::render {
namespace {

/// The margin a sphere must clear a plane by to be left out (chosen: far above float rounding
/// at the scene's scale, small enough to leave out what is plainly elsewhere).
constexpr double kRelativeMargin = 0.01;
constexpr double kMargin_m = 0.01;

}  // namespace

BoundingSphere boundingSphere(const MeshData& mesh) {
  BoundingSphere sphere;
  if (mesh.positions.empty()) return sphere;
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3f& p : mesh.positions) box.extend(p.cast<double>());
  sphere.centre_m = box.center();
  for (const Eigen::Vector3f& p : mesh.positions)
    sphere.radius_m = std::max(sphere.radius_m, (p.cast<double>() - sphere.centre_m).norm());
  return sphere;
}

ViewVolume::ViewVolume(const Camera& camera)
    : camera_from_world_(camera.pose.inverse()),
      tan_x_(std::tan(camera.fov_x_rad / 2)),
      tan_y_(std::tan(camera.fov_y_rad / 2)),
      norm_x_(std::sqrt(1 + tan_x_ * tan_x_)),
      norm_y_(std::sqrt(1 + tan_y_ * tan_y_)),
      near_m_(camera.near_m),
      far_m_(camera.far_m) {}

bool ViewVolume::mayContain(const Eigen::Vector3d& centre_m, double radius_m) const {
  // In the camera's frame: +x along the optical axis, +y to the image's left, +z up.
  const Eigen::Vector3d p = camera_from_world_ * centre_m;
  const double r = radius_m * (1 + kRelativeMargin) + kMargin_m;
  if (p.x() + r < near_m_ || p.x() - r > far_m_) return false;
  // Signed distances beyond each side plane (y = +-tan_x x, z = +-tan_y x).
  if ((std::abs(p.y()) - tan_x_ * p.x()) / norm_x_ > r) return false;
  return (std::abs(p.z()) - tan_y_ * p.x()) / norm_y_ <= r;
}

}  // namespace herbert::render
