#pragma once
// The physics shared by every IR proximity sensor on Herbert (the rings of 5.1 and the hand's
// crossed IRs of 3.2): an emitter and phototransistor looking along one narrow cone, the
// returned intensity roughly proportional to albedo x cos(incidence) / distance (figure 5-1),
// a specular lobe for shiny surfaces, and stray near-IR from bright lamps.
//
// The cone is cast as a few Bullet rays; only the world's own objects reflect (robot links
// carry no material and are passed through: a sensor the robot covers is a scenario fault).

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "sim/world_def.hpp"

class btCollisionWorld;

namespace herbert::sensors {

/// Albedo of the reference target the nominal ranges are stated for: the white 8.5x11" sheet
/// of figure 5-3 (worlds' white_paper). Chosen to match worlds/office.yaml.
inline constexpr double kReferenceAlbedo = 0.85;

struct IrBeamDef {
  double half_angle_rad = 0.0;  ///< half-width of the emitter/detector cone
  double max_range_m = 1.0;     ///< rays are cast this far (beyond it nothing returns enough)
  /// Width of the specular lobe about the mirror direction (chosen: 10 degrees, a polished
  /// can top returns strongly only when looked at almost square on).
  double specular_lobe_rad = 0.1745;
  /// The detector's acceptance half-angle for lamps, wider than the emitter's cone (chosen).
  double lamp_acceptance_rad = 0.26;
  /// Returned intensity (1/m, like albedo / distance) a lamp of intensity 1 and ir_fraction 1
  /// straight down the axis at 1 m adds (chosen: a bright incandescent lamp at 1.5 m is
  /// just above a bottom sensor's outer threshold).
  double lamp_gain = 4.0;
};

/// What one beam sees: intensity in units of albedo / metre.
struct IrEcho {
  double intensity = 0.0;     ///< reflection plus lamp glare
  double distance_m = 0.0;    ///< of the strongest reflection; 0 with none
  bool reflected = false;
};

/// Intensity of a matte-plus-specular surface of `material` at `distance_m`, lit and seen along
/// a ray meeting it at `incidence_rad` from its normal (figure 5-1: the matte part follows the
/// cosine law, the specular part returns only near normal incidence).
double returnedIntensity(const world::Material& material, double distance_m, double incidence_rad,
                         double specular_lobe_rad);

/// Casts the cone from `origin` along unit `axis`: a centre ray and a ring of rays at the
/// half-angle; the strongest return counts. Lamps in `lights` that are in view and not
/// hidden add glare.
IrEcho castIrBeam(const btCollisionWorld& world, const std::vector<world::Material>& materials,
                  const std::vector<world::LightDef>& lights, const IrBeamDef& def, const Eigen::Vector3d& origin,
                  const Eigen::Vector3d& axis);

/// First world object along the segment from `from` to `to` (robot links passed through):
/// the hit fraction 0..1 of the way, or nothing.
struct RayHit {
  double fraction = 1.0;
  Eigen::Vector3d normal{0, 0, 1};
  int material = -1;
};
std::optional<RayHit> castWorldRay(const btCollisionWorld& world, const Eigen::Vector3d& from,
                                   const Eigen::Vector3d& to);
/// Whether castWorldRay would find a hit, stopping at the first object met (a lamp's line of
/// sight, the finger beam: cheaper where something is in the way).
bool worldRayBlocked(const btCollisionWorld& world, const Eigen::Vector3d& from, const Eigen::Vector3d& to);
/// Whether some world object comes within `radius_m` of the segment from `from` to `to`, one
/// that holds the whole segment included (a ray test finds no surface from inside a convex
/// shape, bullet3 issue 459).
bool worldSolidNear(btCollisionWorld& world, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius_m);

}  // namespace herbert::sensors
