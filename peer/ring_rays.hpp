#pragma once
// The Bullet side's share of `herbert bench-peer`'s sensing: one ray per ring IR along its mount's
// axis (no cone, no misalignment, no noise, no thresholds), cast every step, the same count and
// directions as the MuJoCo side's rangefinders. The trial's own ring scan (sensors/ir_ring.hpp)
// casts a cone of rays per IR at 20 Hz instead; this is what the two engines can both do.

#include <vector>

#include "peer/mujoco_scene_def.hpp"
#include "sensors/sensor_set.hpp"
#include "sim/simulation.hpp"

namespace herbert::peer {

/// The ring IRs' frames (bottom ring, then top), named as in the URDF.
std::vector<RangefinderMount> ringMounts(const sensors::SensorSet& sensors);

class RingRays {
 public:
  explicit RingRays(const sensors::SensorSet& sensors);

  /// Casts every ray in `sim`'s world; each entry the distance (m) to the first world object
  /// within the IR's reach (IrBeamDef::max_range_m), -1 if none. Robot links are passed through.
  void cast(Simulation& sim, std::vector<double>& range_m) const;
  int count() const { return static_cast<int>(mounts_.size()); }
  /// How far ray `i` is cast, m.
  double reach_m(int i) const { return reach_m_[i]; }
  const std::vector<RangefinderMount>& mounts() const { return mounts_; }

 private:
  std::vector<RangefinderMount> mounts_;
  std::vector<double> reach_m_;
};

}  // namespace herbert::peer
