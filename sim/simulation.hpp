#pragma once
// One simulated Herbert in one world, stepped at a fixed rate: the Bullet world, the office
// built from its world file, the robot's multibody and its hardware. The scenario runner
// (trial.hpp), the tests and the benchmarks all drive this same object.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "sim/body_interface.hpp"
#include "sim/herbert_hardware.hpp"
#include "sim/physics_world.hpp"
#include "sim/random.hpp"
#include "sim/robot_body.hpp"
#include "sim/robot_description.hpp"
#include "sim/world_build.hpp"
#include "sim/world_def.hpp"

namespace herbert {

class Simulation {
 public:
  /// The arm starts parked at AT-HOME with the jaws open. `placements` draws the world's
  /// randomly placed cans. Throws InputError for a world or robot that cannot be built.
  Simulation(const world::WorldDef& world, const robot::RobotDescription& robot, const robot::PlanarPose& start,
             double physics_rate_hz, Rng& placements, const HardwareDef& hardware = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// One fixed physics step with these commands latched.
  void step(const body::ActuatorCommands& commands);
  /// Names the first diverged body and the time, or nothing.
  std::optional<std::string> health() const;

  double step_s() const { return step_s_; }
  std::int64_t steps() const { return steps_; }
  double time_s() const { return static_cast<double>(steps_) * step_s_; }

  robot::RobotBody& body() { return *body_; }
  const robot::RobotBody& body() const { return *body_; }
  HerbertHardware& hardware() { return *hardware_; }
  const HerbertHardware& hardware() const { return *hardware_; }
  const world::BuiltWorld& world() const { return *world_; }
  PhysicsWorld& physics() { return physics_; }

  /// Centre of the four fingertips (mean of the tip-switch frames), world frame.
  Eigen::Vector3d fingertipCentre() const;
  /// Pitch of the hand relative to the base, about the arm's lateral axis (0 = level).
  double handPitch() const;
  /// A can's tilt from upright (rad).
  static double tilt(const world::BuiltCan& can);

 private:
  // Declaration order is construction order; destruction runs backwards, so the hardware's
  // motors and the robot's constraints leave the Bullet world before it goes.
  double step_s_;
  std::int64_t steps_ = 0;
  PhysicsWorld physics_;
  std::unique_ptr<world::BuiltWorld> world_;
  std::unique_ptr<robot::RobotBody> body_;
  std::unique_ptr<HerbertHardware> hardware_;
};

}  // namespace herbert
