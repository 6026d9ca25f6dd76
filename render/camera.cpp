#include "render/camera.hpp"

#include <cmath>

namespace herbert::render {

Eigen::Matrix4d Camera::clipFromWorld() const {
  // GL eye space looks down -z with +x right and +y up: camera +x -> -z, +y (left) -> -x, +z -> +y.
  Eigen::Matrix4d eye_from_camera = Eigen::Matrix4d::Zero();
  eye_from_camera(0, 1) = -1;
  eye_from_camera(1, 2) = 1;
  eye_from_camera(2, 0) = -1;
  eye_from_camera(3, 3) = 1;
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = 1.0 / std::tan(fov_x_rad / 2);
  projection(1, 1) = 1.0 / std::tan(fov_y_rad / 2);
  projection(2, 2) = -(far_m + near_m) / (far_m - near_m);
  projection(2, 3) = -2 * far_m * near_m / (far_m - near_m);
  projection(3, 2) = -1;
  return projection * eye_from_camera * pose.inverse().matrix();
}

Eigen::Vector3d Camera::rayDirection(double u_px, double v_px) const {
  const double left = -(2 * u_px / width_px - 1) * std::tan(fov_x_rad / 2);
  const double up = (2 * v_px / height_px - 1) * std::tan(fov_y_rad / 2);
  return (pose.linear() * Eigen::Vector3d(1, left, up)).normalized();
}

std::optional<Eigen::Vector3d> Camera::project(const Eigen::Vector3d& world_point) const {
  return Projector(*this)(world_point);
}

Projector::Projector(const Camera& camera)
    : camera_from_world_(camera.pose.inverse()),
      tan_x_(std::tan(camera.fov_x_rad / 2)),
      tan_y_(std::tan(camera.fov_y_rad / 2)),
      width_px_(camera.width_px),
      height_px_(camera.height_px) {}

std::optional<Eigen::Vector3d> Projector::operator()(const Eigen::Vector3d& world_point) const {
  const Eigen::Vector3d p = camera_from_world_ * world_point;
  if (p.x() <= 0) return std::nullopt;
  const double u = (1 - p.y() / p.x() / tan_x_) * width_px_ / 2;
  const double v = (1 + p.z() / p.x() / tan_y_) * height_px_ / 2;
  return Eigen::Vector3d(u, v, p.x());
}

}  // namespace herbert::render
