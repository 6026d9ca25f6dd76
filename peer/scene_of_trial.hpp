#pragma once
// The MuJoCo scene of a Bullet trial at its start: the same URDF, world, base pose, joint
// positions, cans where the trial's placements put them, and the ring IRs' frames.

#include "peer/mujoco_scene_def.hpp"
#include "sim/scenario_def.hpp"
#include "sim/trial_loop.hpp"

namespace herbert::peer {

/// Reads `loop` (built from `scenario`, not yet stepped); throws InputError for a robot file
/// that no longer loads.
PeerSceneDef peerSceneOf(TrialLoop& loop, const scenario::ScenarioDef& scenario);

}  // namespace herbert::peer
