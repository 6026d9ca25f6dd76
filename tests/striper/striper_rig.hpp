#pragma once
// Scenes for the striper tests and benchmark, built in code (tests/sim/sim_fixtures.hpp): Herbert
// at the origin facing +x with his arm parked, materials as in worlds/office.yaml, and a bench
// with or without a can placed by range and bearing from the striper camera.

#include <memory>
#include <string>

#include "controller/vision/lovp_chain.hpp"
#include "sensors/striper.hpp"
#include "sim_fixtures.hpp"

namespace herbert::test {

/// Material indices of striperWorld().
enum StriperMaterial : int { kTile, kWhitePaper, kDarkWood, kAluminium, kBlackPlastic, kMirror, kCardboard };

/// An empty room with the office's materials: a tile floor, no walls, no lamps.
world::WorldDef striperWorld();
/// Where the striper camera stands on the floor when Herbert is at the origin facing +x (m).
Eigen::Vector2d cameraFloorPoint();
/// A point `range_m` from the camera's floor point, `bearing_rad` clockwise (to the right) of
/// the heading.
Eigen::Vector2d fromCamera(double range_m, double bearing_rad);
/// A bench (dark wood top on four legs, 0.75 m high) whose top centre is at `centre`, its long
/// side square to the line from the camera.
void addBench(world::WorldDef& w, const std::string& name, const Eigen::Vector2d& centre, double yaw_rad);
inline constexpr double kBenchHeight = 0.75;
/// A standing can on whatever is at `bottom` (its bottom centre), of this material.
void addCanOf(world::WorldDef& w, const std::string& name, const Eigen::Vector3d& bottom, int material);
/// A box (full extents) with its centre at `centre`, of this material.
void addBoxOf(world::WorldDef& w, const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
              int material, double yaw_rad = 0.0);

/// One sweep of a static scene and the LOVP chain's report on it.
struct SweepResult {
  sensors::StriperSweep sweep;
  vision::CanReport report;
};
/// Builds Herbert in the world (at `start`) and images one whole sweep without stepping.
SweepResult sweepOnce(const world::WorldDef& world, const robot::PlanarPose& start = {});

}  // namespace herbert::test
