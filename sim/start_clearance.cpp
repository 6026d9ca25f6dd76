#include "sim/start_clearance.hpp"

#include <algorithm>
#include <sstream>

#include "sim/input_error.hpp"
#include "sim/trial.hpp"
#include "sim/world_footprint.hpp"
#include "sim/world_placement.hpp"

namespace herbert {

namespace {

/// The body's footprint on the floor at the origin: its round base, from the floor to its top.
world::Footprint bodyOf(const robot::RobotDescription& robot) {
  const robot::BaseCylinder base = robot::baseCylinder(robot);
  return {.kind = world::Footprint::Kind::Circle, .radius_m = base.radius_m, .z_max_m = base.top_m};
}

const world::StaticPart* firstHit(const world::WorldDef& world, const world::Footprint& body) {
  const auto hit = std::find_if(world.parts.begin(), world.parts.end(),
                                [&](const world::StaticPart& p) { return world::overlap(body, world::footprintOf(p)); });
  return hit == world.parts.end() ? nullptr : &*hit;
}

}  // namespace

robot::PlanarPose drawClearStart(const scenario::ScenarioDef& scenario, const world::WorldDef& world,
                                 const robot::RobotDescription& robot, Rng& placements) {
  const scenario::StartPose& start = scenario.start;
  const bool drawn = start.region_max_m || !start.choices_m.empty();
  world::Footprint body = bodyOf(robot);
  const world::StaticPart* hit = nullptr;
  robot::PlanarPose pose;
  for (int attempt = 0; attempt < (drawn ? world::kPlacementAttempts : 1); ++attempt) {
    pose = drawStart(start, placements);
    body.centre_m = {pose.x_m, pose.y_m};
    hit = firstHit(world, body);
    if (!hit) return pose;
  }
  std::ostringstream message;
  message.precision(3);
  if (drawn)
    message << "no start in the region leaves the robot's body clear of the world after " << world::kPlacementAttempts
            << " draws (the last at (" << pose.x_m << ", " << pose.y_m << ") m overlaps '" << hit->name << "')";
  else
    message << "the start (" << pose.x_m << ", " << pose.y_m << ") m puts the robot's body into '" << hit->name
            << "': expected a start on clear floor";
  throw InputError(start.file, start.line, message.str());
}

}  // namespace herbert
