#pragma once
// The magnetic field over a world (report 5.1, figure 5-4): the Earth's field (world
// `earth_field`, `north_deg`) plus the world's iron-rich objects and the rebar grid in the floor
// slab, each a point dipole. Induced dipoles point along the local Earth field; permanent ones
// along their own direction.
//
//   B(r) = mu0 / (4 pi) * (3 (m . u) u - m) / |r|^3,   u = r / |r|,   mu0 / (4 pi) = 0.1 uT m^3 / (A m^2)

#include <Eigen/Core>
#include <vector>

#include "sim/world_def.hpp"

namespace herbert::sensors {

/// Rebar nodes farther than this from the compass are left out (chosen: a 0.5 A m^2 node 1.5 m
/// away adds 0.03 uT, 0.1 degree in a 19 uT field, and the far nodes of a regular grid cancel).
inline constexpr double kRebarReach_m = 1.5;

class MagneticField {
 public:
  explicit MagneticField(const world::WorldDef& world);

  /// Field at `p` (world frame, m), microtesla.
  Eigen::Vector3d at(const Eigen::Vector3d& p) const;
  /// The undisturbed Earth field, microtesla.
  const Eigen::Vector3d& earth() const { return earth_ut_; }
  /// Direction of magnetic north on the floor, rad CCW from +x.
  double northRad() const { return north_rad_; }

 private:
  struct Dipole {
    Eigen::Vector3d at_m;
    Eigen::Vector3d moment_am2;
  };
  Eigen::Vector3d earth_ut_;
  double north_rad_;
  std::vector<Dipole> dipoles_;  ///< iron objects
  /// The rebar grid: nodes origin + (i, j) * spacing, all with one moment; only those within
  /// kRebarReach_m of a point are summed.
  struct Grid {
    Eigen::Vector3d origin_m{0, 0, 0};
    double spacing_m = 0.0;
    int nx = 0, ny = 0;
    Eigen::Vector3d moment_am2{0, 0, 0};
  };
  Grid rebar_;
};

}  // namespace herbert::sensors
