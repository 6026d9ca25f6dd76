#pragma once
// A pinhole camera. Its frame: +x the optical axis, +z the image's up, +y the image's left
// (so an unrolled camera looking along a robot's heading has the robot's frame). Pixel (c, r):
// column c from the image's left, row r from its bottom; pixel centres at half-integers.

#include <Eigen/Geometry>
#include <optional>

namespace herbert::render {

struct Camera {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< camera frame in the world
  double fov_x_rad = 1.0;  ///< full angle across the image width (about the frame's z)
  double fov_y_rad = 1.0;  ///< full angle across the image height (about the frame's y)
  int width_px = 256;
  int height_px = 256;
  double near_m = 0.02;
  double far_m = 20.0;

  /// OpenGL clip-from-world matrix (projection x view).
  Eigen::Matrix4d clipFromWorld() const;
  /// Unit direction (world) of the ray through image point (u, v) in pixels (continuous).
  Eigen::Vector3d rayDirection(double u_px, double v_px) const;
  /// Image point (u, v) in pixels and forward distance (m) of a world point in front of the
  /// camera; nothing behind it.
  std::optional<Eigen::Vector3d> project(const Eigen::Vector3d& world_point) const;
};

/// Camera::project for many points: the camera's inverse pose and tangents worked out once.
class Projector {
 public:
  explicit Projector(const Camera& camera);
  std::optional<Eigen::Vector3d> operator()(const Eigen::Vector3d& world_point) const;

 private:
  Eigen::Isometry3d camera_from_world_;
  double tan_x_, tan_y_;
  int width_px_, height_px_;
};

}  // namespace herbert::render
