#pragma once
// The robot's start, drawn clear of every solid in the world: a start inside a wall, a leaf or
// a piece of furniture would be thrown out by the first contact solve (metres in one step).

#include "sim/robot_description.hpp"
#include "sim/robot_body.hpp"
#include "sim/random.hpp"
#include "sim/scenario_def.hpp"
#include "sim/world_def.hpp"

namespace herbert {

/// The scenario's start (sim/trial.hpp drawStart), drawn again until the robot's body, an
/// upright cylinder of its root link's collision cylinder, overlaps no part of `world`. Throws
/// InputError at the scenario's start line for a fixed start that overlaps one, or when
/// world::kPlacementAttempts draws from its region or list found none clear.
robot::PlanarPose drawClearStart(const scenario::ScenarioDef& scenario, const world::WorldDef& world,
                                 const robot::RobotDescription& robot, Rng& placements);

}  // namespace herbert
