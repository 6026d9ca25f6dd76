#include "sim/herbert_hardware.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <urdf_model/model.h>

#include <stdexcept>

namespace herbert {

namespace {

/// The servo's integrator rails are the URDF joint's limits.
ServoDef railed(ServoDef def, const robot::RobotDescription& description, const char* joint) {
  const auto& limits = description.model->getJoint(joint)->limits;
  def.lower = limits->lower;
  def.upper = limits->upper;
  return def;
}

}  // namespace

std::map<std::string, double> armConfiguration(const arm::ArmGeometry& geometry, const Eigen::Vector2d& tip,
                                               double separation_m) {
  double a = 0.0, b = 0.0;
  if (!geometry.inverse(tip, a, b)) throw std::invalid_argument("arm configuration out of reach");
  // The parallelograms keep the rods parallel to their arms and the bracket and hand level.
  return {{arm::kShoulderJoint, a},   {arm::kUpperRodJoint, a}, {arm::kBracketJoint, -a},
          {arm::kElbowJoint, b},      {arm::kForeRodJoint, b},  {arm::kWristJoint, -b},
          {arm::kJawJoint, separation_m / 2}, {arm::kFingerPivotJoint, 0.0}};
}

HerbertHardware::HerbertHardware(const HardwareDef& def, const robot::RobotDescription& description,
                                 robot::RobotBody& body, btMultiBodyDynamicsWorld& world)
    : def_(def),
      geometry_(arm::ArmGeometry::fromDescription(description)),
      body_(body),
      base_(def.base, body, world),
      shoulder_(railed(def.shoulder, description, arm::kShoulderJoint), body.multibody(),
                body.jointLink(arm::kShoulderJoint), world),
      elbow_(railed(def.elbow, description, arm::kElbowJoint), body.multibody(), body.jointLink(arm::kElbowJoint),
             world),
      jaw_(railed(def.jaw, description, arm::kJawJoint), body.multibody(), body.jointLink(arm::kJawJoint), world),
      mutant_(geometry_, def.shoulder.full_scale_rate, def.elbow.full_scale_rate),
      pivot_link_(body.jointLink(arm::kFingerPivotJoint)) {
  // The weight of the finger assembly and jaws pulls it onto its stop; the spring's preload
  // lifts all but the trip torque, so the pivot lifts off at exactly that torque (3.2).
  const btMultiBody& mb = body_.multibody();
  const btVector3 axis = quatRotate(mb.getLink(pivot_link_).m_collider->getWorldTransform().getRotation(),
                                    mb.getLink(pivot_link_).getAxisTop(0));
  const btVector3 pivot = mb.localPosToWorld(pivot_link_, -mb.getLink(pivot_link_).m_dVector);
  double gravity_torque = 0.0;
  for (int link = pivot_link_; link < mb.getNumLinks(); ++link) {
    int ancestor = link;
    while (ancestor > pivot_link_) ancestor = mb.getParent(ancestor);
    if (ancestor != pivot_link_) continue;
    const btVector3 com = mb.getLink(link).m_collider->getWorldTransform().getOrigin();
    gravity_torque += (com - pivot).cross(btVector3(0, 0, -9.81 * mb.getLinkMass(link))).dot(axis);
  }
  pivot_preload_nm_ = -gravity_torque - def_.pivot_trip_torque_nm;
}

void HerbertHardware::beforeStep(double dt_s) {
  last_dt_s_ = dt_s;
  const auto [shoulder_byte, elbow_byte] =
      mutant_.servoBytes(commands_.arm, shoulder_.position(), elbow_.position());
  shoulder_.setCommand(shoulder_byte);
  elbow_.setCommand(elbow_byte);
  // Finger wires (3.3): close only squeezes, open only draws apart; both or neither hold.
  const auto& w = commands_.fingers;
  jaw_.setCommand(static_cast<std::int8_t>(w.open == w.close ? 0 : (w.open ? 127 : -127)));
  for (Servo* s : {&shoulder_, &elbow_, &jaw_}) s->update(dt_s);
  base_.setCommands(commands_.translate, commands_.rotate);
  base_.update(dt_s);
  const double q = body_.multibody().getJointPos(pivot_link_);
  body_.multibody().addJointTorque(pivot_link_, pivot_preload_nm_ - def_.pivot_spring_nm_per_rad * q);
  body_.beforeStep();
}

void HerbertHardware::afterStep(double dt_s) { base_.sense(dt_s); }

Eigen::Vector2d HerbertHardware::tipFromJoints() const { return geometry_.tip(shoulder_.position(), elbow_.position()); }

body::ArmReadout HerbertHardware::armReadout() const {
  body::ArmReadout r;
  const Eigen::Vector2d tip = tipFromJoints();
  r.hand_x_m = tip.x() - geometry_.base_radius_m;
  r.hand_z_m = tip.y();
  r.finger_separation_m = 2 * jaw_.position();

  r.shoulder_error_rad = shoulder_.error();
  r.elbow_error_rad = elbow_.error();
  r.finger_force_n = -jaw_.effort(last_dt_s_);  // the jaws open along +q: squeezing is negative effort
  r.finger_error_m = 2 * jaw_.error();
  return r;
}

}  // namespace herbert
