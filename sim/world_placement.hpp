#pragma once
// Where the cans of a world stand in one trial. Fixed cans stand where the file puts them; each
// drawn can is drawn uniformly from its region with the trial's "placements" stream, again and
// again until it touches neither a solid nor a can placed before it.

#include <Eigen/Core>
#include <vector>

#include "sim/random.hpp"
#include "sim/world_def.hpp"

namespace herbert::world {

/// Draws per can before giving up on a region as too small for its cans.
inline constexpr int kPlacementAttempts = 1000;

/// Per can of def.cans, in order: the point of its support right below its centre (for an
/// upright can the centre of its bottom face), world frame, m. Throws InputError at the can's
/// line when a region has no room left after kPlacementAttempts draws.
std::vector<Eigen::Vector3d> placeCans(const WorldDef& def, Rng& placements);

}  // namespace herbert::world
