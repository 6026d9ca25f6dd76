#pragma once
// The room a solid takes up, as an upright prism over a rectangle or a circle on the floor.
// Every part loadWorld makes stands upright (its pose only turns about z), so this is exact for
// boxes and cylinders and conservative for meshes (their turned bounding box). Used to check
// that nothing overlaps and that everything stands inside a room, and to place drawn cans.

#include <Eigen/Core>
#include <array>

#include "sim/world_def.hpp"

namespace herbert::world {

struct Footprint {
  enum class Kind { Rectangle, Circle };
  Kind kind = Kind::Rectangle;
  Eigen::Vector2d centre_m{0, 0};
  double yaw_rad = 0.0;              ///< Rectangle: direction of its first half extent
  Eigen::Vector2d half_m{0, 0};      ///< Rectangle: half extents along its own x and y
  double radius_m = 0.0;             ///< Circle
  double z_min_m = 0.0, z_max_m = 0.0;
};

/// Overlaps closer than this count as touching: furniture stands on the floor, legs meet tops.
inline constexpr double kTouchTolerance_m = 1e-6;

Footprint footprintOf(const StaticPart& part);
/// An upright can whose bottom centre is `bottom_m`; a lying one whose axis points along yaw_rad
/// and which rests on the point `bottom_m`.
Footprint footprintOfCan(const CanDef& can, const Eigen::Vector3d& bottom_m);

/// True if the two prisms share a volume deeper than kTouchTolerance_m in every direction.
bool overlap(const Footprint& a, const Footprint& b);

/// The four corners of a Rectangle, or of the axis-aligned square around a Circle, m.
std::array<Eigen::Vector2d, 4> corners(const Footprint& f);

/// True if the whole footprint lies in the axis-aligned rectangle [min_m, max_m] (with the
/// touching tolerance).
bool inside(const Footprint& f, const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m);

/// Yaw of a pose that only turns about z, rad.
double yawOf(const Eigen::Isometry3d& pose);

}  // namespace herbert::world
