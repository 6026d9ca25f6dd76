#pragma once
// Turns a WorldDef into Bullet objects inside a dynamics world: the floor, every static part,
// and the cans as free rigid bodies (drawn placements use the trial's "placements" stream).
//
// Tagging: every collision object made here carries userIndex2 = kWorldObjectTag and
// userIndex = its material index (into WorldDef::materials). materialOf reads the index back
// only where the tag is present, so robot links (userIndex -1 by Bullet's default, or anything
// their owner puts there) never pass for a material. Others must not set userIndex2 to the tag.

#include <memory>
#include <string>
#include <vector>

#include "sim/random.hpp"
#include "sim/world_def.hpp"

class btDynamicsWorld;
class btRigidBody;
class btCollisionObject;

namespace herbert::world {

/// The userIndex2 of every collision object of a BuiltWorld ("WRLD" in ASCII).
inline constexpr int kWorldObjectTag = 0x57524c44;

/// Torsional friction of a can about its contact normal: without it a can held by its sides
/// tips in the jaws (shared/bullet-notes.md, "Holding a 15 g can").
inline constexpr double kCanSpinningFriction = 0.002;
/// A can that has stayed slower than this for Bullet's 2 s sleeps: its contacts leave the solver
/// (a third of the physics' cost in the office, where most cans stand untouched) until something
/// awake touches it. The robot's colliders never sleep, so a can in or against his hand stays
/// awake. Chosen: 1 mm/s and 0.01 rad/s; Bullet's defaults (0.8 m/s, 1 rad/s) would freeze a
/// can rolling across the floor.
inline constexpr double kCanSleepSpeed_mps = 0.001;
inline constexpr double kCanSleepSpin_radps = 0.01;

struct BuiltCan {
  std::string name;
  btRigidBody* body = nullptr;  ///< owned by BuiltWorld
  double radius_m = 0.0;
  double height_m = 0.0;
};

class BuiltWorld {
 public:
  /// Adds everything to `dynamics` (which must outlive this); removes it again on destruction.
  /// Throws InputError when a drawn can finds no room, before anything is added.
  BuiltWorld(const WorldDef& def, btDynamicsWorld& dynamics, Rng& placements);
  ~BuiltWorld();
  BuiltWorld(const BuiltWorld&) = delete;
  BuiltWorld& operator=(const BuiltWorld&) = delete;

  const WorldDef& def() const { return def_; }
  const std::vector<BuiltCan>& cans() const { return cans_; }

  /// The part ("bench_1/leg_2"), can or "floor" a collision object of this world is; null otherwise.
  const std::string* nameOf(const btCollisionObject& object) const;
  /// Material index of a collision object of this world, -1 for anything else (robot links).
  static int materialOf(const btCollisionObject& object);

 private:
  struct Impl;
  WorldDef def_;  ///< a copy: the caller's may go away
  std::vector<BuiltCan> cans_;
  std::unique_ptr<Impl> impl_;
};

/// Inertia of an empty can about its centre, as a thin closed aluminium shell of even wall
/// (side and both ends), kg m^2: (about a diameter, about a diameter, about the axis).
Eigen::Vector3d canInertia(double mass_kg, double radius_m, double height_m);

}  // namespace herbert::world
