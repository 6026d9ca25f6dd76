#include "sim_fixtures.hpp"

#include <cmath>

namespace herbert::test {

std::string sourcePath(const std::string& relative) { return std::string(HERBERT_SOURCE_DIR) + "/" + relative; }

const robot::RobotDescription& herbertUrdf() {
  static const robot::RobotDescription description = robot::loadRobot(sourcePath("models/herbert.urdf"));
  return description;
}

world::WorldDef emptyWorld() {
  world::WorldDef w;
  w.file = "in-memory";
  w.name = "empty";
  world::Material plain;
  plain.name = "plain";
  w.materials.push_back(plain);
  w.rooms.push_back({"room", {-10, -10}, {10, 10}});
  w.home_min_m = {-1, -10};
  w.home_max_m = {1, -9};
  return w;
}

void addBox(world::WorldDef& w, const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
  world::StaticPart part;
  part.name = name + "/box";
  part.object = name;
  part.shape.kind = world::ShapeKind::Box;
  part.shape.box_size_m = size;
  part.pose.translation() = centre;
  w.parts.push_back(part);
}

void addCan(world::WorldDef& w, const std::string& name, const Eigen::Vector3d& bottom) {
  world::CanDef can;
  can.name = name;
  can.at_m = bottom;
  w.cans.push_back(can);
}

Rig::Rig(world::WorldDef w, const robot::PlanarPose& start, double rate_hz, const HardwareDef& hardware)
    : def(std::move(w)) {
  sim = std::make_unique<Simulation>(def, herbertUrdf(), start, rate_hz, placements, hardware);
}

void Rig::run(const body::ActuatorCommands& c, double seconds, const std::function<void()>& each) {
  const auto steps = static_cast<long>(std::lround(seconds / sim->step_s()));
  for (long i = 0; i < steps; ++i) {
    sim->step(c);
    if (each) each();
  }
}

}  // namespace herbert::test
