#pragma once
// What the MuJoCo side of `herbert bench-peer` is built from: the scene a Bullet trial stands
// in at its start (robot, world, the cans where they were put, the ring IRs' frames), as plain
// data. scene_of_trial.hpp fills it from a TrialLoop; mujoco_scene.hpp compiles it.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "sim/robot_body.hpp"
#include "sim/robot_description.hpp"
#include "sim/world_def.hpp"

namespace herbert::peer {

/// A ring IR as a rangefinder: its URDF frame's name and pose in the base_link frame; it looks
/// along the frame's +x (sensors/ir_ring.hpp), without the unit's misalignment or the cone.
struct RangefinderMount {
  std::string name;
  Eigen::Isometry3d in_base = Eigen::Isometry3d::Identity();
};

/// A loose can where the trial put it.
struct LooseCan {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< of its centre, world
  double radius_m = 0.0;
  double height_m = 0.0;
  double mass_kg = 0.0;
  double friction = 0.0;  ///< Coulomb, its material's
};

struct PeerSceneDef {
  robot::RobotDescription robot;            ///< its file is what MuJoCo's URDF compiler reads
  world::WorldDef world;                    ///< static parts, floor and materials
  robot::PlanarPose start;                  ///< base pose
  std::map<std::string, double> joints;     ///< start position of each moving URDF joint, rad or m
  std::vector<LooseCan> cans;
  std::vector<RangefinderMount> rangefinders;
  double physics_rate_hz = 240.0;
};

}  // namespace herbert::peer
