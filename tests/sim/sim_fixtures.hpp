#pragma once
// Shared set-ups for the physics tests: Herbert in an empty room, or with a few parts placed
// where a test needs them (world definitions built in code, not read from files).

#include <functional>
#include <memory>
#include <string>

#include "sim/robot_description.hpp"
#include "sim/simulation.hpp"
#include "sim/world_def.hpp"

namespace herbert::test {

std::string sourcePath(const std::string& relative);
const robot::RobotDescription& herbertUrdf();

/// A world with only a floor and one plain material.
world::WorldDef emptyWorld();
/// Adds a static box (full extents) with its centre at `centre`.
void addBox(world::WorldDef& w, const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size);
/// Adds a standing can with its bottom centre at `bottom`.
void addCan(world::WorldDef& w, const std::string& name, const Eigen::Vector3d& bottom);

/// Owns a world definition and the simulation built from it (the simulation refers to the def).
struct Rig {
  world::WorldDef def;
  Rng placements{stream(1, "placements")};
  std::unique_ptr<Simulation> sim;
  explicit Rig(world::WorldDef w, const robot::PlanarPose& start = {}, double rate_hz = 240.0,
               const HardwareDef& hardware = {});
  /// Steps for `seconds` with these commands; calls `each` after every step if given.
  void run(const body::ActuatorCommands& c, double seconds, const std::function<void()>& each = {});
};

}  // namespace herbert::test
