#include "sim/can_knock.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <LinearMath/btMotionState.h>

#include <cmath>
#include <numbers>

#include "sim/simulation.hpp"

namespace herbert {
namespace {

/// A can tilted more than this already lies: nothing is left to knock over.
constexpr double kUprightTilt_rad = std::numbers::pi / 4;

}  // namespace

void knockOver(const world::BuiltCan& can, double toward_rad) {
  if (Simulation::tilt(can) > kUprightTilt_rad) return;
  btRigidBody& body = *can.body;
  const btTransform was = body.getWorldTransform();
  const btVector3 axis = was.getBasis().getColumn(2);
  const btVector3 bottom = was.getOrigin() - axis * btScalar(0.5 * can.height_m);  // on the support
  const btVector3 toward(btScalar(std::cos(toward_rad)), btScalar(std::sin(toward_rad)), 0);
  const btVector3 up(0, 0, 1);
  // Tipped about the bottom's edge on the far side: the centre ends h/2 beyond that edge, r up.
  const btVector3 centre = bottom + toward * btScalar(can.radius_m + 0.5 * can.height_m) + up * btScalar(can.radius_m);
  const btVector3 across = toward.cross(up);
  btMatrix3x3 basis(up.x(), across.x(), toward.x(),  // columns: local x up, y across, z (the axis) along
                    up.y(), across.y(), toward.y(),
                    up.z(), across.z(), toward.z());
  const btTransform lying(basis, centre);
  body.setWorldTransform(lying);
  body.setInterpolationWorldTransform(lying);
  if (btMotionState* state = body.getMotionState()) state->setWorldTransform(lying);
  body.setLinearVelocity(btVector3(0, 0, 0));
  body.setAngularVelocity(btVector3(0, 0, 0));
  body.setInterpolationLinearVelocity(btVector3(0, 0, 0));
  body.setInterpolationAngularVelocity(btVector3(0, 0, 0));
  body.clearForces();
  body.activate(true);
}

}  // namespace herbert
