#include "sim/start_clearance.hpp"

#include <urdf_model/model.h>

#include <algorithm>
#include <sstream>

#include "sim/input_error.hpp"
#include "sim/trial.hpp"
#include "sim/world_footprint.hpp"
#include "sim/world_placement.hpp"

namespace herbert {

namespace {

/// The body's footprint at `pose`: the root link's largest collision cylinder, from the floor up
/// to its top.
world::Footprint bodyAt(const robot::RobotDescription& robot, const robot::PlanarPose& pose) {
  world::Footprint f{.kind = world::Footprint::Kind::Circle, .centre_m = {pose.x_m, pose.y_m}};
  for (const auto& c : robot.model->getRoot()->collision_array) {
    if (c->geometry->type != urdf::Geometry::CYLINDER) continue;
    const auto& cylinder = static_cast<const urdf::Cylinder&>(*c->geometry);
    f.radius_m = std::max(f.radius_m, cylinder.radius);
    f.z_max_m = std::max(f.z_max_m, c->origin.position.z + cylinder.length / 2);
  }
  if (f.radius_m <= 0.0) throw InputError(robot.file, 0, "the root link needs a cylinder collision shape (the round base)");
  return f;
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
  const world::StaticPart* hit = nullptr;
  robot::PlanarPose pose;
  for (int attempt = 0; attempt < (drawn ? world::kPlacementAttempts : 1); ++attempt) {
    pose = drawStart(start, placements);
    hit = firstHit(world, bodyAt(robot, pose));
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
