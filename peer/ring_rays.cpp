#include "peer/ring_rays.hpp"

#include <cstdio>

#include "sensors/ir_beam.hpp"

namespace herbert::peer {
namespace {

void addRing(const sensors::IrRing& ring, std::vector<RangefinderMount>& mounts, std::vector<double>* reach_m) {
  for (int i = 0; i < ring.def().count; ++i) {
    char name[48];
    std::snprintf(name, sizeof name, "%s_%02d", ring.def().prefix.c_str(), i);
    mounts.push_back({name, ring.mounts()[i]});
    if (reach_m) reach_m->push_back(ring.def().beam.max_range_m);
  }
}

}  // namespace

std::vector<RangefinderMount> ringMounts(const sensors::SensorSet& sensors) {
  std::vector<RangefinderMount> mounts;
  addRing(sensors.bottomRing(), mounts, nullptr);
  addRing(sensors.topRing(), mounts, nullptr);
  return mounts;
}

RingRays::RingRays(const sensors::SensorSet& sensors) {
  addRing(sensors.bottomRing(), mounts_, &reach_m_);
  addRing(sensors.topRing(), mounts_, &reach_m_);
}

void RingRays::cast(Simulation& sim, std::vector<double>& range_m) const {
  const Eigen::Isometry3d base = sim.body().linkFrame("base_link");
  range_m.resize(mounts_.size());
  for (std::size_t i = 0; i < mounts_.size(); ++i) {
    const Eigen::Isometry3d mount = base * mounts_[i].in_base;
    const Eigen::Vector3d from = mount.translation();
    const Eigen::Vector3d to = from + reach_m_[i] * mount.linear().col(0);
    const auto hit = sensors::castWorldRay(sim.physics().dynamics(), from, to);
    range_m[i] = hit ? hit->fraction * reach_m_[i] : -1.0;
  }
}

}  // namespace herbert::peer
