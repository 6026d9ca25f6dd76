#include "sensors/magnetic_field.hpp"

#include <cmath>

namespace herbert::sensors {
namespace {

/// mu0 / (4 pi) in microtesla m^3 per A m^2.
constexpr double kMu0Over4Pi_ut = 0.1;
/// Closer than this the point-dipole formula is meaningless (inside the object); clamp.
constexpr double kMinDipoleDistance_m = 0.05;

}  // namespace

MagneticField::MagneticField(const world::WorldDef& w) : north_rad_(w.north_rad) {
  const double h = w.earth_field_horizontal_ut;
  earth_ut_ = {h * std::cos(w.north_rad), h * std::sin(w.north_rad), -h * std::tan(w.earth_field_inclination_rad)};
  const Eigen::Vector3d induced = earth_ut_.normalized();
  for (const auto& iron : w.iron)
    dipoles_.push_back({iron.at_m, iron.moment_am2 * (iron.direction ? iron.direction->normalized() : induced)});
  if (w.rebar && w.rebar->spacing_m > 0.0) {
    const auto& r = *w.rebar;  // the loader defaults its rectangle to every room
    rebar_.origin_m = Eigen::Vector3d(r.min_m.x(), r.min_m.y(), -r.depth_m);
    rebar_.spacing_m = r.spacing_m;
    rebar_.nx = static_cast<int>(std::floor((r.max_m.x() - r.min_m.x()) / r.spacing_m + 1e-9)) + 1;
    rebar_.ny = static_cast<int>(std::floor((r.max_m.y() - r.min_m.y()) / r.spacing_m + 1e-9)) + 1;
    rebar_.moment_am2 = r.moment_am2 * induced;
  }
}

Eigen::Vector3d MagneticField::at(const Eigen::Vector3d& p) const {
  const auto dipole = [&](const Eigen::Vector3d& at_m, const Eigen::Vector3d& m) -> Eigen::Vector3d {
    const Eigen::Vector3d r = p - at_m;
    const double len = std::max(r.norm(), kMinDipoleDistance_m);
    const Eigen::Vector3d u = r / r.norm();
    return kMu0Over4Pi_ut * (3.0 * m.dot(u) * u - m) / (len * len * len);
  };
  Eigen::Vector3d b = earth_ut_;
  for (const auto& d : dipoles_) b += dipole(d.at_m, d.moment_am2);
  if (rebar_.spacing_m > 0.0) {
    const auto range = [&](double x, double origin, int n) {
      const int lo = std::max(0, static_cast<int>(std::ceil((x - kRebarReach_m - origin) / rebar_.spacing_m)));
      const int hi = std::min(n - 1, static_cast<int>(std::floor((x + kRebarReach_m - origin) / rebar_.spacing_m)));
      return std::pair{lo, hi};
    };
    const auto [i0, i1] = range(p.x(), rebar_.origin_m.x(), rebar_.nx);
    const auto [j0, j1] = range(p.y(), rebar_.origin_m.y(), rebar_.ny);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j)
        b += dipole(rebar_.origin_m + Eigen::Vector3d(i * rebar_.spacing_m, j * rebar_.spacing_m, 0), rebar_.moment_am2);
  }
  return b;
}

}  // namespace herbert::sensors
