#pragma once
// Measurements of the senses over space, the numbers behind the report's sensor figures: the
// rings' detection perimeter for a white 8.5x11" sheet (figure 5-3), the crossed IRs' detection
// regions for a can on a table at a given hand height (figure 3-5), and the compass's perceived
// cardinal directions over a world's floor (figure 5-4). The tests and `herbert sensor-pictures`
// share them. Each builds its own small Bullet world; nothing is stepped.

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "sensors/compass.hpp"
#include "sensors/hand_sensors.hpp"
#include "sensors/ir_ring.hpp"
#include "sim/robot_description.hpp"
#include "sim/world_def.hpp"

namespace herbert::sensors {

/// A surface for the IR measurements: near-infrared albedo and specularity (0..1), the rest default.
world::Material material(const char* name, double albedo, double specularity);

/// The sensor frames of a Herbert standing in its start configuration (arm parked, hand level).
struct SensorGeometry {
  std::vector<Eigen::Isometry3d> bottom_mounts, top_mounts;  ///< in the base_link frame
  /// The crossed IRs' frames relative to a world-aligned frame at the fingertip centre.
  Eigen::Isometry3d hand_ir_left, hand_ir_right;
  Eigen::Isometry3d compass_mount;  ///< in the base_link frame
};
SensorGeometry sensorGeometry(const robot::RobotDescription& robot);

/// The white 8.5 x 11 inch sheet of figure 5-3 (albedo kReferenceAlbedo, matte).
world::Material whitePaper();
inline constexpr double kSheetWidth_m = 8.5 * 0.0254, kSheetHeight_m = 11.0 * 0.0254;

/// Each sensor's outermost detection range (m) for a flat target of `target` standing across its
/// beam (its real, misaligned axis), `incidence_rad` off square, found by bisection without
/// noise; 0 for a sensor that is dead or blocked. `size_m`: the target's width and height.
std::vector<double> detectionRanges(const IrRing& ring, const world::Material& target, const Eigen::Vector2d& size_m,
                                    double incidence_rad = 0.0);

/// Where the crossed IRs see a can on a table, as figure 3-5 plots it: can-centre positions on
/// a grid in a frame at the fingertip centre projected on the table (x ahead, y left).
struct CrossedIrMap {
  double tip_height_m = 0.0;  ///< fingertips above the table top
  double x0_m = 0.0, y0_m = 0.0, step_m = 0.0;
  int nx = 0, ny = 0;
  std::vector<std::uint8_t> left, right;  ///< 1 = detected, index iy * nx + ix
  bool leftAt(int ix, int iy) const { return left[iy * nx + ix] != 0; }
  bool rightAt(int ix, int iy) const { return right[iy * nx + ix] != 0; }
  double x(int ix) const { return x0_m + ix * step_m; }
  double y(int iy) const { return y0_m + iy * step_m; }
};
CrossedIrMap crossedIrMap(const HandSensorsDef& def, const SensorGeometry& geometry, double tip_height_m,
                          double step_m = 0.005);

/// The highest fingertip height above a table (m, scanned in 2.5 mm steps up to 0.15 m) at
/// which some can centred on the hand's centreline is seen by both crossed IRs: below it the
/// two side fields cross over (3.5: "when the hand is about 1 inch off the surface").
double crossoverHeight(const HandSensorsDef& def, const SensorGeometry& geometry);

/// Where a compass at `at` (its height included) believes the cardinal directions lie: the
/// world headings (rad CCW from +x) the robot faces when it reads north, east, south and west.
struct PerceivedCardinals {
  Eigen::Vector2d at_m{0, 0};
  double north_rad = 0.0, east_rad = 0.0, south_rad = 0.0, west_rad = 0.0;
  double northError(double true_north_rad) const;  ///< signed, -pi..pi
  double worstNonOrthogonality() const;            ///< largest |gap - 90 deg| between neighbours, rad
};
PerceivedCardinals perceivedCardinals(const FluxGateCompass& compass, const Eigen::Vector3d& at_m);

/// Points of a grid of `spacing_m` on the clear floor of the world's rooms where Herbert's base
/// (radius `radius_m`) stands clear of every part.
std::vector<Eigen::Vector2d> freeFloor(const world::WorldDef& world, double spacing_m, double radius_m);

/// Signed difference a - b wrapped to -pi..pi.
double angleDifference(double a_rad, double b_rad);

}  // namespace herbert::sensors
