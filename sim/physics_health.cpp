#include "sim/physics_health.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cmath>

namespace herbert {

namespace {

bool finite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

std::optional<std::string> check(const btVector3& position, const btVector3& velocity, const btVector3& spin,
                                 const std::string& what) {
  if (!finite(position)) return what + ": position is not finite";
  if (!finite(velocity) || !finite(spin)) return what + ": velocity is not finite";
  if (velocity.length() > kMaxSaneSpeed_mps) return what + ": speed " + std::to_string(velocity.length()) + " m/s";
  if (spin.length() > kMaxSaneSpin_radps) return what + ": spin " + std::to_string(spin.length()) + " rad/s";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> checkMultiBody(const btMultiBody& body, const std::vector<std::string>& link_names) {
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const std::string name = std::string("robot link '") + link_names[i] + "'";
    const double q = body.getJointPos(i), qd = body.getJointVel(i);
    if (!std::isfinite(q) || !std::isfinite(qd)) return name + ": joint state is not finite";
    // Every joint here moves one link relative to a neighbour: a joint rate beyond what a
    // link can reach means the solver has blown up.
    const bool slide = body.getLink(i).m_jointType == btMultibodyLink::ePrismatic;
    if (std::abs(qd) > (slide ? kMaxSaneSpeed_mps : kMaxSaneSpin_radps))
      return name + ": joint rate " + std::to_string(qd) + (slide ? " m/s" : " rad/s");
    if (const auto* collider = body.getLink(i).m_collider; collider && !finite(collider->getWorldTransform().getOrigin()))
      return name + ": position is not finite";
  }
  return std::nullopt;
}

std::optional<std::string> checkRigidBody(const btRigidBody& body, const std::string& name) {
  return check(body.getWorldTransform().getOrigin(), body.getLinearVelocity(), body.getAngularVelocity(), name);
}

}  // namespace herbert
