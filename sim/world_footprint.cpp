#include "sim/world_footprint.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace herbert::world {
namespace {

Eigen::Vector2d direction(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }

/// Half the width of a rectangle's shadow on the unit axis `axis`.
double projectedHalf(const Footprint& r, const Eigen::Vector2d& axis) {
  const Eigen::Vector2d ux = direction(r.yaw_rad), uy(-ux.y(), ux.x());
  return std::abs(r.half_m.x() * ux.dot(axis)) + std::abs(r.half_m.y() * uy.dot(axis));
}

/// Separating-axis test on the four edge normals: the shallowest penetration, m.
double penetrationRectangles(const Footprint& a, const Footprint& b) {
  const Eigen::Vector2d axes[] = {direction(a.yaw_rad), direction(a.yaw_rad + std::numbers::pi / 2), direction(b.yaw_rad),
                                  direction(b.yaw_rad + std::numbers::pi / 2)};
  double least = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& axis : axes) {
    const double gap = std::abs((b.centre_m - a.centre_m).dot(axis));
    least = std::min(least, projectedHalf(a, axis) + projectedHalf(b, axis) - gap);
  }
  return least;
}

double penetrationCircleRectangle(const Footprint& c, const Footprint& r) {
  const Eigen::Vector2d p = Eigen::Rotation2Dd(-r.yaw_rad) * (c.centre_m - r.centre_m);
  const Eigen::Vector2d nearest = p.cwiseMax(-r.half_m).cwiseMin(r.half_m);
  const double distance = (p - nearest).norm();
  if (distance > 0.0) return c.radius_m - distance;
  return c.radius_m + std::min(r.half_m.x() - std::abs(p.x()), r.half_m.y() - std::abs(p.y()));
}

double penetration2d(const Footprint& a, const Footprint& b) {
  using K = Footprint::Kind;
  if (a.kind == K::Circle && b.kind == K::Circle) return a.radius_m + b.radius_m - (a.centre_m - b.centre_m).norm();
  if (a.kind == K::Circle) return penetrationCircleRectangle(a, b);
  if (b.kind == K::Circle) return penetrationCircleRectangle(b, a);
  return penetrationRectangles(a, b);
}

}  // namespace

double yawOf(const Eigen::Isometry3d& pose) { return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)); }

Footprint footprintOf(const StaticPart& part) {
  Footprint f;
  const Eigen::Vector3d centre = part.pose.translation();
  switch (part.shape.kind) {
    case ShapeKind::Box:
      f.centre_m = centre.head<2>();
      f.yaw_rad = yawOf(part.pose);
      f.half_m = part.shape.box_size_m.head<2>() / 2;
      f.z_min_m = centre.z() - part.shape.box_size_m.z() / 2;
      f.z_max_m = centre.z() + part.shape.box_size_m.z() / 2;
      break;
    case ShapeKind::Cylinder:
      f.kind = Footprint::Kind::Circle;
      f.centre_m = centre.head<2>();
      f.radius_m = part.shape.radius_m;
      f.z_min_m = centre.z() - part.shape.height_m / 2;
      f.z_max_m = centre.z() + part.shape.height_m / 2;
      break;
    case ShapeKind::Mesh: {
      const Eigen::AlignedBox3d& b = part.shape.mesh_bounds_m;
      f.centre_m = (part.pose * b.center()).head<2>();
      f.yaw_rad = yawOf(part.pose);
      f.half_m = b.sizes().head<2>() / 2;
      f.z_min_m = centre.z() + b.min().z();
      f.z_max_m = centre.z() + b.max().z();
      break;
    }
  }
  return f;
}

Footprint footprintOfCan(const CanDef& can, const Eigen::Vector3d& bottom_m) {
  Footprint f;
  f.centre_m = bottom_m.head<2>();
  f.z_min_m = bottom_m.z();
  if (can.upright) {
    f.kind = Footprint::Kind::Circle;
    f.radius_m = can.radius_m;
    f.z_max_m = bottom_m.z() + can.height_m;
  } else {
    f.yaw_rad = can.yaw_rad;
    f.half_m = {can.height_m / 2, can.radius_m};
    f.z_max_m = bottom_m.z() + 2 * can.radius_m;
  }
  return f;
}

bool overlap(const Footprint& a, const Footprint& b) {
  const double dz = std::min(a.z_max_m, b.z_max_m) - std::max(a.z_min_m, b.z_min_m);
  return dz > kTouchTolerance_m && penetration2d(a, b) > kTouchTolerance_m;
}

std::array<Eigen::Vector2d, 4> corners(const Footprint& f) {
  if (f.kind == Footprint::Kind::Circle) {
    const double r = f.radius_m;
    return {f.centre_m + Eigen::Vector2d(-r, -r), f.centre_m + Eigen::Vector2d(r, -r),
            f.centre_m + Eigen::Vector2d(r, r), f.centre_m + Eigen::Vector2d(-r, r)};
  }
  const Eigen::Rotation2Dd turn(f.yaw_rad);
  const Eigen::Vector2d h = f.half_m;
  return {f.centre_m + turn * Eigen::Vector2d(-h.x(), -h.y()), f.centre_m + turn * Eigen::Vector2d(h.x(), -h.y()),
          f.centre_m + turn * Eigen::Vector2d(h.x(), h.y()), f.centre_m + turn * Eigen::Vector2d(-h.x(), h.y())};
}

bool inside(const Footprint& f, const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m) {
  const Eigen::Vector2d tolerance = Eigen::Vector2d::Constant(kTouchTolerance_m);
  for (const Eigen::Vector2d& c : corners(f))
    if ((c.array() < (min_m - tolerance).array()).any() || (c.array() > (max_m + tolerance).array()).any())
      return false;
  return true;
}

}  // namespace herbert::world
