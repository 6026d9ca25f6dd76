#include "sim/world_placement.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "sim/input_error.hpp"
#include "sim/world_footprint.hpp"

namespace herbert::world {

std::vector<Eigen::Vector3d> placeCans(const WorldDef& def, Rng& placements) {
  std::vector<Footprint> solids;
  for (const StaticPart& p : def.parts) solids.push_back(footprintOf(p));
  std::vector<Eigen::Vector3d> at(def.cans.size());
  std::vector<Footprint> placed;
  for (std::size_t i = 0; i < def.cans.size(); ++i)
    if (def.cans[i].at_m) {
      at[i] = *def.cans[i].at_m;
      placed.push_back(footprintOfCan(def.cans[i], at[i]));
    }
  const auto clear = [&](const Footprint& f) {
    const auto hits = [&](const Footprint& g) { return overlap(f, g); };
    return std::none_of(solids.begin(), solids.end(), hits) && std::none_of(placed.begin(), placed.end(), hits);
  };
  for (std::size_t i = 0; i < def.cans.size(); ++i) {
    const CanDef& can = def.cans[i];
    if (!can.region) continue;
    const CanDef::Region& r = *can.region;
    const Eigen::Rotation2Dd turn(r.yaw_rad);
    bool done = false;
    for (int attempt = 0; attempt < kPlacementAttempts && !done; ++attempt) {
      const double x = uniform(placements, r.min_m.x(), r.max_m.x());
      const double y = uniform(placements, r.min_m.y(), r.max_m.y());
      const Eigen::Vector2d xy = r.origin_m + turn * Eigen::Vector2d(x, y);
      const Eigen::Vector3d bottom(xy.x(), xy.y(), r.z_m);
      const Footprint f = footprintOfCan(can, bottom);
      if (!clear(f)) continue;
      at[i] = bottom;
      placed.push_back(f);
      done = true;
    }
    if (!done)
      throw InputError(def.file, can.line,
                       "no room for the can '" + can.name + "' on '" + r.on + "' after " +
                           std::to_string(kPlacementAttempts) +
                           " draws: the region is too small for the cans drawn in it, or filled by other objects");
  }
  return at;
}

}  // namespace herbert::world
