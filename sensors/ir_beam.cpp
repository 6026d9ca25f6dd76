#include "sensors/ir_beam.hpp"

#include <BulletCollision/BroadphaseCollision/btBroadphaseInterface.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <LinearMath/btAabbUtil2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "sim/collision_groups.hpp"
#include "sim/eigen_bullet.hpp"
#include "sim/world_build.hpp"

namespace herbert::sensors {
namespace {

/// Rays around the cone's rim besides its centre ray (chosen: enough that a 2" table leg is
/// seen across most of the beam, few enough for 30 sensors at the ring rate).
constexpr int kRimRays = 6;
/// A rim ray sees its target this much weaker than the centre ray (chosen: the beam's angular
/// profile, half power at its edge).
constexpr double kRimWeight = 0.5;

/// Whether a broadphase proxy is one of the world's own objects (statics and cans), not a link
/// of the robot.
bool isWorldObject(const btBroadphaseProxy* proxy) {
  return world::BuiltWorld::materialOf(*static_cast<const btCollisionObject*>(proxy->m_clientObject)) >= 0;
}

/// The closest hit among the world's own objects only. The world's objects collide only with
/// the groups of sim/collision_groups.hpp: the ray looks from the robot's side, at statics and
/// cans.
struct WorldOnlyRay : btCollisionWorld::ClosestRayResultCallback {
  WorldOnlyRay(const btVector3& from, const btVector3& to) : ClosestRayResultCallback(from, to) {
    m_collisionFilterGroup = kGroupRobot;
    m_collisionFilterMask = kGroupStatic | kGroupCan;
  }
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    return isWorldObject(proxy) && ClosestRayResultCallback::needsCollision(proxy);
  }
  std::optional<RayHit> result() const {
    if (!hasHit()) return std::nullopt;
    RayHit hit;
    hit.fraction = m_closestHitFraction;
    hit.normal = toEigen(m_hitNormalWorld).normalized();
    hit.material = world::BuiltWorld::materialOf(*m_collisionObject);
    return hit;
  }
};

/// The same ray stopped at the first world object it meets: whether one lies along it, not which
/// is nearest (a fraction of 0 makes Bullet test no further object or triangle).
struct AnyWorldHit : WorldOnlyRay {
  using WorldOnlyRay::WorldOnlyRay;
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& result, bool) override {
    m_collisionObject = result.m_collisionObject;
    m_closestHitFraction = 0;
    return 0;
  }
};

/// The world objects whose bounds meet a box: one broadphase query stands in for the
/// traversal each of a beam's rays would make.
struct Candidates : btBroadphaseAabbCallback {
  std::vector<const btCollisionObject*> objects;
  bool process(const btBroadphaseProxy* proxy) override {
    objects.push_back(static_cast<const btCollisionObject*>(proxy->m_clientObject));
    return true;
  }
};

/// The closest hit of the segment among `candidates` (which must hold every object whose
/// bounds it meets): what castWorldRay finds, each object tested as btCollisionWorld::rayTest
/// tests it.
std::optional<RayHit> castAmong(const std::vector<const btCollisionObject*>& candidates, const Eigen::Vector3d& from,
                                const Eigen::Vector3d& to) {
  const btVector3 a = toBt(from), b = toBt(to);
  WorldOnlyRay ray(a, b);
  const btTransform from_t(btMatrix3x3::getIdentity(), a), to_t(btMatrix3x3::getIdentity(), b);
  for (const btCollisionObject* object : candidates) {
    const btBroadphaseProxy* proxy = object->getBroadphaseHandle();
    if (!ray.needsCollision(const_cast<btBroadphaseProxy*>(proxy))) continue;
    btScalar enter = 1;
    btVector3 normal;
    if (!btRayAabb(a, b, proxy->m_aabbMin, proxy->m_aabbMax, enter, normal)) continue;
    btCollisionWorld::rayTestSingle(from_t, to_t, const_cast<btCollisionObject*>(object), object->getCollisionShape(),
                                    object->getWorldTransform(), ray);
  }
  return ray.result();
}

/// A unit vector perpendicular to `axis`.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d other = std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  return axis.cross(other).normalized();
}

double reflection(const std::vector<const btCollisionObject*>& candidates, const std::vector<world::Material>& materials,
                  const IrBeamDef& def, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                  double& distance_m) {
  const auto hit = castAmong(candidates, origin, origin + def.max_range_m * direction);
  if (!hit || hit->material >= static_cast<int>(materials.size())) return 0.0;
  distance_m = std::max(hit->fraction * def.max_range_m, 1e-3);
  const double incidence = std::acos(std::clamp(std::abs(hit->normal.dot(direction)), 0.0, 1.0));
  return returnedIntensity(materials[hit->material], distance_m, incidence, def.specular_lobe_rad);
}

double glare(const btCollisionWorld& world, const std::vector<world::LightDef>& lights, const IrBeamDef& def,
             const Eigen::Vector3d& origin, const Eigen::Vector3d& axis) {
  double sum = 0.0;
  for (const auto& lamp : lights) {
    const Eigen::Vector3d to_lamp = lamp.at_m - origin;
    const double d = to_lamp.norm();
    if (d < 1e-6 || lamp.ir_fraction <= 0.0) continue;
    const double off_axis = std::acos(std::clamp(to_lamp.dot(axis) / d, -1.0, 1.0));
    const double acceptance = std::exp(-std::pow(off_axis / def.lamp_acceptance_rad, 2));
    if (acceptance < 1e-3) continue;
    if (worldRayBlocked(world, origin, lamp.at_m)) continue;  // hidden behind something
    sum += def.lamp_gain * lamp.intensity * lamp.ir_fraction * acceptance / (d * d);
  }
  return sum;
}

}  // namespace

double returnedIntensity(const world::Material& material, double distance_m, double incidence_rad,
                         double specular_lobe_rad) {
  const double s = material.specularity;
  // Emitter and detector sit together, so the mirror direction is straight back only when the
  // ray meets the surface square on: the lobe is a function of the incidence angle itself.
  const double matte = (1.0 - s) * std::cos(incidence_rad);
  const double specular = s * std::exp(-std::pow(incidence_rad / specular_lobe_rad, 2));
  return material.ir_albedo * (matte + specular) / distance_m;
}

std::optional<RayHit> castWorldRay(const btCollisionWorld& world, const Eigen::Vector3d& from,
                                   const Eigen::Vector3d& to) {
  const btVector3 a = toBt(from), b = toBt(to);
  WorldOnlyRay ray(a, b);
  world.rayTest(a, b, ray);
  return ray.result();
}

bool worldRayBlocked(const btCollisionWorld& world, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const btVector3 a = toBt(from), b = toBt(to);
  AnyWorldHit ray(a, b);
  world.rayTest(a, b, ray);
  return ray.hasHit();
}

namespace {

/// Whether a world object (statics and cans, as WorldOnlyRay) overlaps the probe it is given.
struct AnyWorldOverlap : btCollisionWorld::ContactResultCallback {
  bool met = false;
  AnyWorldOverlap() {
    m_collisionFilterGroup = kGroupRobot;
    m_collisionFilterMask = kGroupStatic | kGroupCan;
  }
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    return isWorldObject(proxy) && ContactResultCallback::needsCollision(proxy);
  }
  btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    if (point.getDistance() <= 0) met = true;
    return 0;
  }
};

}  // namespace

bool worldSolidNear(btCollisionWorld& world, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius_m) {
  const Eigen::Vector3d along = to - from;
  const double length = along.norm();
  btCapsuleShapeX shape(static_cast<btScalar>(radius_m), static_cast<btScalar>(std::max(0.0, length - 2 * radius_m)));
  btCollisionObject probe;
  probe.setCollisionShape(&shape);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = (from + to) / 2;
  if (length > 0) pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), along).toRotationMatrix();
  probe.setWorldTransform(toBt(pose));
  AnyWorldOverlap overlap;
  world.contactTest(&probe, overlap);
  return overlap.met;
}

IrEcho castIrBeam(const btCollisionWorld& world, const std::vector<world::Material>& materials,
                  const std::vector<world::LightDef>& lights, const IrBeamDef& def, const Eigen::Vector3d& origin,
                  const Eigen::Vector3d& axis) {
  IrEcho echo;
  const Eigen::Vector3d u = perpendicular(axis), v = axis.cross(u);
  std::array<Eigen::Vector3d, kRimRays> rim_directions;
  Eigen::AlignedBox3d bounds(origin);
  bounds.extend(origin + def.max_range_m * axis);
  for (int k = 0; k < kRimRays; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / kRimRays;
    rim_directions[static_cast<std::size_t>(k)] = (std::cos(def.half_angle_rad) * axis +
                                                   std::sin(def.half_angle_rad) * (std::cos(phi) * u + std::sin(phi) * v))
                                                      .normalized();
    bounds.extend(origin + def.max_range_m * rim_directions[static_cast<std::size_t>(k)]);
  }
  Candidates candidates;
  // aabbTest only reads the tree, but Bullet declares it non-const.
  const_cast<btBroadphaseInterface*>(world.getBroadphase())->aabbTest(toBt(bounds.min()), toBt(bounds.max()), candidates);
  double best = 0.0;
  double distance = 0.0;
  if (const double centre = reflection(candidates.objects, materials, def, origin, axis, distance); centre > 0.0) {
    best = centre;
    echo.distance_m = distance;
  }
  for (const Eigen::Vector3d& dir : rim_directions) {
    if (const double rim = kRimWeight * reflection(candidates.objects, materials, def, origin, dir, distance); rim > best) {
      best = rim;
      echo.distance_m = distance;
    }
  }
  echo.reflected = best > 0.0;
  echo.intensity = best + glare(world, lights, def, origin, axis);
  return echo;
}

}  // namespace herbert::sensors
