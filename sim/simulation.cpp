#include "sim/simulation.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <cmath>

#include "sim/eigen_bullet.hpp"
#include "sim/physics_health.hpp"

namespace herbert {

namespace {

std::map<std::string, double> parkConfiguration(const robot::RobotDescription& robot, const HardwareDef& hardware) {
  const auto geometry = arm::ArmGeometry::fromDescription(robot);
  const Eigen::Vector2d park(geometry.base_radius_m + hardware.park_beyond_edge_m, hardware.park_height_m);
  return armConfiguration(geometry, park, hardware.start_jaw_separation_m);
}

}  // namespace

Simulation::Simulation(const world::WorldDef& world, const robot::RobotDescription& robot,
                       const robot::PlanarPose& start, double physics_rate_hz, Rng& placements,
                       const HardwareDef& hardware)
    : step_s_(1.0 / physics_rate_hz),
      world_(std::make_unique<world::BuiltWorld>(world, physics_.dynamics(), placements)),
      body_(std::make_unique<robot::RobotBody>(robot, physics_.dynamics(), start, parkConfiguration(robot, hardware),
                                               robot::contactReach_m(step_s_))),
      hardware_(std::make_unique<HerbertHardware>(hardware, robot, *body_, physics_.dynamics())) {}

Simulation::~Simulation() = default;

void Simulation::step(const body::ActuatorCommands& commands) {
  hardware_->command(commands);
  hardware_->beforeStep(step_s_);
  physics_.step(step_s_);
  hardware_->afterStep(step_s_);
  ++steps_;
}

std::optional<std::string> Simulation::health() const {
  if (auto bad = checkMultiBody(body_->multibody(), body_->linkNames())) return bad;
  for (const auto& can : world_->cans())
    if (auto bad = checkRigidBody(*can.body, "can '" + can.name + "'")) return bad;
  return std::nullopt;
}

Eigen::Vector3d Simulation::fingertipCentre() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const char* f : {"tip_switch_left_front", "tip_switch_left_back", "tip_switch_right_front", "tip_switch_right_back"})
    sum += body_->linkFrame(f).translation();
  return sum / 4;
}

double Simulation::handPitch() const {
  const Eigen::Isometry3d base = body_->linkFrame(body_->linkNames()[2]);
  const Eigen::Matrix3d relative = base.linear().transpose() * body_->linkFrame("hand").linear();
  // The hand's x axis seen in the base frame: its elevation out of the horizontal plane.
  return std::atan2(relative(2, 0), relative(0, 0));
}

double Simulation::tilt(const world::BuiltCan& can) {
  const btVector3 axis = can.body->getWorldTransform().getBasis().getColumn(2);
  return std::acos(std::clamp(axis.z(), -1.0, 1.0));
}

}  // namespace herbert
