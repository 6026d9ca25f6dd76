#include "peer/scene_of_trial.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "peer/ring_rays.hpp"
#include "sim/eigen_bullet.hpp"

namespace herbert::peer {

PeerSceneDef peerSceneOf(TrialLoop& loop, const scenario::ScenarioDef& scenario) {
  Simulation& sim = loop.sim();
  PeerSceneDef def;
  def.robot = robot::loadRobot(scenario.robot_file);
  def.world = sim.world().def();
  def.start = sim.body().basePose();
  for (const std::string& joint : sim.body().movableJoints()) def.joints[joint] = sim.body().jointPosition(joint);
  for (const world::BuiltCan& can : sim.world().cans()) {
    LooseCan loose{can.name, toEigen(can.body->getWorldTransform()), can.radius_m, can.height_m,
                   1.0 / can.body->getInvMass(), can.body->getFriction()};
    def.cans.push_back(loose);
  }
  def.rangefinders = ringMounts(loop.sensors());
  def.physics_rate_hz = scenario.physics_rate_hz;
  return def;
}

}  // namespace herbert::peer
