#include "sensors/hand_sensors.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

#include <algorithm>
#include <cmath>

#include "sensors/gaussian.hpp"
#include "sensors/sensor_names.hpp"
#include "sim/arm_kinematics.hpp"
#include "sim/eigen_bullet.hpp"
#include "sim/robot_body.hpp"
#include "sim/world_build.hpp"

namespace herbert::sensors {
namespace {

/// A contact presses a switch only when its force is within 45 degrees of the switch's axis
/// (chosen: a sideways rub does not close a push button).
constexpr double kTipAxisCos = 0.7071;

bool working(const SensorFaults& faults, const char* name) {
  return !faults.dead.count(name) && !faults.blocked.count(name);
}

}  // namespace

CrossedIr::CrossedIr(const HandSensorsDef& def, const SensorFaults& faults)
    : def_(def), left_ok_(working(faults, kHandIrLeft)), right_ok_(working(faults, kHandIrRight)) {}

bool CrossedIr::detects(const btCollisionWorld& world, const std::vector<world::Material>& materials,
                        const std::vector<world::LightDef>& lights, const Eigen::Isometry3d& frame, bool left,
                        Rng* noise) const {
  if (!(left ? left_ok_ : right_ok_)) return false;
  const Eigen::Vector3d axis = frame.linear() * Eigen::Vector3d::UnitX();
  double intensity = castIrBeam(world, materials, lights, def_.crossed_ir_beam, frame.translation(), axis).intensity;
  if (noise) intensity *= std::max(0.0, 1.0 + def_.crossed_ir_noise * gaussian(*noise));
  return intensity >= kReferenceAlbedo / def_.crossed_ir_range_m;
}

HandSensors::HandSensors(const HandSensorsDef& def, const SensorFaults& faults)
    : def_(def), crossed_(def, faults), beam_ok_(working(faults, kFingerBeam)) {
  for (int i = 0; i < 4; ++i) tip_ok_[i] = working(faults, kTipSwitches[i]);
}

bool HandSensors::fingerBeamBroken(btCollisionWorld& world, const robot::RobotBody& body, bool was_broken) const {
  const Eigen::Isometry3d beam = body.linkFrame(kFingerBeam);
  const double half = body.jointPosition(arm::kJawJoint) - def_.finger_beam_inset_m;  // a jaw's travel is half the opening
  if (half <= 0.0) return false;
  const Eigen::Vector3d across = beam.linear() * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d from = beam.translation() - half * across, to = beam.translation() + half * across;
  if (worldRayBlocked(world, from, to)) return true;
  return was_broken && worldSolidNear(world, from, to, def_.finger_beam_hysteresis_m);
}

std::array<double, 4> HandSensors::tipForces(btCollisionWorld& world, const robot::RobotBody& body,
                                             double dt_s) const {
  std::array<Eigen::Isometry3d, 4> tips;
  for (int i = 0; i < 4; ++i) tips[i] = body.linkFrame(kTipSwitches[i]);
  std::array<double, 4> force{};
  btDispatcher* dispatcher = world.getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const bool a_world = world::BuiltWorld::materialOf(*manifold->getBody0()) >= 0;
    const bool b_world = world::BuiltWorld::materialOf(*manifold->getBody1()) >= 0;
    if (a_world == b_world) continue;  // robot against world only
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      if (point.m_appliedImpulse <= 0.0) continue;
      // The robot's side of the contact, and the direction the world pushes it.
      const Eigen::Vector3d on_robot = toEigen(a_world ? point.getPositionWorldOnB() : point.getPositionWorldOnA());
      const Eigen::Vector3d push = toEigen(a_world ? -point.m_normalWorldOnB : point.m_normalWorldOnB);
      for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d axis = tips[i].linear() * Eigen::Vector3d::UnitX();  // out of the tip
        if ((on_robot - tips[i].translation()).norm() > def_.tip_reach_m || -push.dot(axis) < kTipAxisCos) continue;
        force[i] += point.m_appliedImpulse / dt_s;
        break;
      }
    }
  }
  return force;
}

body::HandReading HandSensors::sample(btCollisionWorld& world, const std::vector<world::Material>& materials,
                                      const std::vector<world::LightDef>& lights, const robot::RobotBody& body,
                                      double dt_s, double time_s, bool beam_was_broken, Rng* noise) const {
  body::HandReading r;
  r.time_s = time_s;
  r.status = body::SensorStatus::Good;
  r.finger_beam_broken = beam_ok_ && fingerBeamBroken(world, body, beam_was_broken);
  const auto forces = tipForces(world, body, dt_s);
  for (int i = 0; i < 4; ++i) r.tip_switches[i] = tip_ok_[i] && tipClosed(forces[i]);
  r.tip_switch_any = std::any_of(r.tip_switches.begin(), r.tip_switches.end(), [](bool b) { return b; });
  r.wrist_switch = wristClosed(body.jointPosition(arm::kFingerPivotJoint));
  r.crossed_ir_left = crossed_.detects(world, materials, lights, body.linkFrame(kHandIrLeft), true, noise);
  r.crossed_ir_right = crossed_.detects(world, materials, lights, body.linkFrame(kHandIrRight), false, noise);
  return r;
}

}  // namespace herbert::sensors
