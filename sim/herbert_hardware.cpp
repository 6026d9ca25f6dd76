#include "sim/herbert_hardware.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>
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

/// Damping of the finger pivot (chosen). The servos never hold the hand quite still (at rest
/// its acceleration jitters by 2-5 m/s^2), while only the 0.021 N m trip torque holds the
/// assembly on its stop, so about 1 m/s^2 lifts it off: undamped, each lift-off became a hop
/// of up to 1 degree at rest and 2 while the arm moves. This much keeps it within a quarter of
/// a degree at 240 Hz (a stronger damper gains nothing once it stops the rocking within one
/// step).
constexpr double kPivotDamping_nms_per_rad = 1.0;
/// The damper's torque is limited (chosen: ten times the trip torque), so that it only soaks up
/// the arm's jitter: a hard push, such as a can jammed against the assembly, still swings it
/// back at once instead of knocking the can away.
constexpr double kPivotDamperMax_nm = 0.2;

/// Everything that rocks on the finger pivot (the assembly and its jaws): the torque of its
/// weight about the pivot axis and its moment of inertia about that axis, in the current pose.
struct PivotLoad {
  double gravity_torque_nm = 0.0;
  double inertia_kgm2 = 0.0;
};

PivotLoad pivotLoad(const btMultiBody& mb, int pivot_link) {
  const btVector3 axis = quatRotate(mb.getLink(pivot_link).m_collider->getWorldTransform().getRotation(),
                                    mb.getLink(pivot_link).getAxisTop(0));
  const btVector3 pivot = mb.localPosToWorld(pivot_link, -mb.getLink(pivot_link).m_dVector);
  PivotLoad load;
  for (int link = pivot_link; link < mb.getNumLinks(); ++link) {
    int ancestor = link;
    while (ancestor > pivot_link) ancestor = mb.getParent(ancestor);
    if (ancestor != pivot_link) continue;
    const btTransform& com = mb.getLink(link).m_collider->getWorldTransform();
    const btVector3 lever = com.getOrigin() - pivot;
    const double mass = mb.getLinkMass(link);
    const btVector3 local_axis = com.getBasis().transpose() * axis;
    load.gravity_torque_nm += lever.cross(btVector3(0, 0, -9.81 * mass)).dot(axis);
    load.inertia_kgm2 += mb.getLinkInertia(link).dot(local_axis * local_axis) + mass * lever.cross(axis).length2();
  }
  return load;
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
  pivot_preload_nm_ = -pivotLoad(body_.multibody(), pivot_link_).gravity_torque_nm - def_.pivot_trip_torque_nm;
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
  btMultiBody& mb = body_.multibody();
  // The damper, integrated exactly over the step so that no physics rate makes it overshoot.
  const double inertia = pivotLoad(mb, pivot_link_).inertia_kgm2;
  const double damping = inertia / dt_s * (1.0 - std::exp(-kPivotDamping_nms_per_rad * dt_s / inertia));
  const double resist = std::clamp(damping * mb.getJointVel(pivot_link_), -kPivotDamperMax_nm, kPivotDamperMax_nm);
  mb.addJointTorque(pivot_link_, pivot_preload_nm_ - def_.pivot_spring_nm_per_rad * mb.getJointPos(pivot_link_) -
                                     resist);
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
