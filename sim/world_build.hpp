#pragma once
// Turns a WorldDef into Bullet objects inside a dynamics world: the floor, every static part,
// and the cans as free rigid bodies (drawn placements use the trial's "placements" stream).
// Each collision object's user index is its material index, so sensors can look it up.

#include <memory>
#include <string>
#include <vector>

#include "sim/random.hpp"
#include "sim/world_def.hpp"

class btDynamicsWorld;
class btRigidBody;
class btCollisionObject;

namespace herbert::world {

struct BuiltCan {
  std::string name;
  btRigidBody* body = nullptr;  ///< owned by BuiltWorld
  double radius_m = 0.0;
  double height_m = 0.0;
};

class BuiltWorld {
 public:
  /// Adds everything to `dynamics`; removes it again on destruction.
  BuiltWorld(const WorldDef& def, btDynamicsWorld& dynamics, Rng& placements);
  ~BuiltWorld();
  BuiltWorld(const BuiltWorld&) = delete;
  BuiltWorld& operator=(const BuiltWorld&) = delete;

  const WorldDef& def() const { return def_; }
  const std::vector<BuiltCan>& cans() const { return cans_; }

  /// Material index of a collision object of this world, -1 for anything else (robot links).
  static int materialOf(const btCollisionObject& object);

 private:
  struct Impl;
  const WorldDef& def_;
  std::vector<BuiltCan> cans_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace herbert::world
