#include "sim/robot_body.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>
#include <urdf_model/model.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "sim/collision_groups.hpp"
#include "sim/eigen_bullet.hpp"
#include "sim/input_error.hpp"

namespace herbert::robot {

namespace {

constexpr double kVirtualMass_kg = 0.01;      ///< the planar slides: light, so the base's own mass dominates
constexpr double kVirtualInertia_kgm2 = 1e-4;
constexpr double kConstraintImpulse_Ns = 1e4; ///< loops and mimics: never the weak link
constexpr double kMimicErp = 0.2;             ///< a gear constraint's default ERP of 0 drifts (bullet-notes)
constexpr double kMaxStartGap_m = 1e-3;

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

Eigen::Vector3d toVec(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

}  // namespace

/// One Bullet link: a moving URDF link and the fixed-joint links merged into it.
struct RobotBody::Group {
  std::string frame_link;          ///< the URDF link whose frame is the group frame
  int parent = -1;                 ///< parent group, -1 for the root
  urdf::JointConstSharedPtr joint; ///< inbound moving joint (null for the root)
  Eigen::Isometry3d parent_to_joint = Eigen::Isometry3d::Identity();  ///< in the parent group frame
  double mass_kg = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_about_origin = Eigen::Matrix3d::Zero();  ///< in the group frame
  std::vector<std::pair<urdf::GeometrySharedPtr, Eigen::Isometry3d>> shapes;  ///< in the group frame
  ContactDef contact;
  Eigen::Isometry3d inertial = Eigen::Isometry3d::Identity();  ///< principal COM frame in the group frame
  Eigen::Vector3d principal_kgm2 = Eigen::Vector3d::Zero();
};

struct RobotBody::Owned {
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
};

double contactReach_m(double step_s) { return 2.0 * kMaxApproach_mps * step_s; }

RobotBody::RobotBody(const RobotDescription& description, btMultiBodyDynamicsWorld& world, const PlanarPose& start,
                     const std::map<std::string, double>& initial_joints, double contact_reach_m)
    : world_(world), owned_(std::make_unique<Owned>()) {
  const urdf::ModelInterface& model = *description.model;
  std::map<std::string, int> group_of_link;
  std::map<std::string, Eigen::Isometry3d> link_in_group;

  // Depth-first, so that every parent group precedes its children (Bullet needs parent < child).
  auto visit = [&](auto&& self, const urdf::LinkConstSharedPtr& link, int group, const Eigen::Isometry3d& t) -> void {
    Group& g = *groups_[group];
    group_of_link[link->name] = group;
    link_in_group[link->name] = t;
    if (link->inertial) {
      const Eigen::Isometry3d ti = t * toIsometry(link->inertial->origin);
      const auto& in = *link->inertial;
      Eigen::Matrix3d local;
      local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      const Eigen::Vector3d c = ti.translation();
      const Eigen::Matrix3d rotated = ti.linear() * local * ti.linear().transpose();
      g.mass_kg += in.mass;
      g.first_moment += in.mass * c;
      g.inertia_about_origin += rotated + in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    }
    for (const auto& collision : link->collision_array)
      g.shapes.emplace_back(collision->geometry, t * toIsometry(collision->origin));
    if (auto it = description.contacts.find(link->name); it != description.contacts.end()) g.contact = it->second;
    for (const auto& joint : link->child_joints) {
      const auto child = model.getLink(joint->child_link_name);
      const Eigen::Isometry3d to_joint = t * toIsometry(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::FIXED) {
        self(self, child, group, to_joint);
      } else {
        auto next = std::make_unique<Group>();
        next->frame_link = child->name;
        next->parent = group;
        next->joint = joint;
        next->parent_to_joint = to_joint;
        groups_.push_back(std::move(next));
        self(self, child, static_cast<int>(groups_.size()) - 1, Eigen::Isometry3d::Identity());
      }
    }
  };
  groups_.push_back(std::make_unique<Group>());
  groups_[0]->frame_link = model.getRoot()->name;
  visit(visit, model.getRoot(), 0, Eigen::Isometry3d::Identity());

  // Principal axes of each group's inertia about its centre of mass.
  for (auto& gp : groups_) {
    Group& g = *gp;
    total_mass_kg_ += g.mass_kg;
    const Eigen::Vector3d c = g.first_moment / g.mass_kg;
    const Eigen::Matrix3d about_com =
        g.inertia_about_origin - g.mass_kg * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(about_com);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    g.inertial.linear() = axes;
    g.inertial.translation() = c;
    g.principal_kgm2 = eig.eigenvalues();
  }

  // Link k of the multibody: 0 and 1 the planar slides, 2 + i the group i.
  const int links = 2 + static_cast<int>(groups_.size());
  body_ = std::make_unique<btMultiBody>(links, 0.0, btVector3(0, 0, 0), true, false);
  body_->setBaseWorldTransform(btTransform::getIdentity());
  const btVector3 virtual_inertia(kVirtualInertia_kgm2, kVirtualInertia_kgm2, kVirtualInertia_kgm2);
  body_->setupPrismatic(kPlanarX, kVirtualMass_kg, virtual_inertia, -1, btQuaternion::getIdentity(),
                        btVector3(1, 0, 0), btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  body_->setupPrismatic(kPlanarY, kVirtualMass_kg, virtual_inertia, kPlanarX, btQuaternion::getIdentity(),
                        btVector3(0, 1, 0), btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  damping_.assign(links, 0.0);
  link_names_ = {"planar_x", "planar_y"};
  for (const auto& g : groups_) link_names_.push_back(g->frame_link);

  for (std::size_t i = 0; i < groups_.size(); ++i) {
    const Group& g = *groups_[i];
    const int link = 2 + static_cast<int>(i);
    const btVector3 inertia(g.principal_kgm2.x(), g.principal_kgm2.y(), g.principal_kgm2.z());
    const Eigen::Isometry3d parent_inertial = g.parent < 0 ? Eigen::Isometry3d::Identity() : groups_[g.parent]->inertial;
    const Eigen::Isometry3d offset_a = parent_inertial.inverse() * g.parent_to_joint;
    const Eigen::Isometry3d offset_b = g.inertial.inverse();
    const Eigen::Quaterniond rot_parent_to_this(offset_b.linear() * offset_a.linear().transpose());
    const Eigen::Vector3d axis_urdf = g.joint ? toVec(g.joint->axis) : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d axis = offset_b.linear() * axis_urdf.normalized();
    const int parent_link = g.parent < 0 ? kPlanarY : 2 + g.parent;
    const btVector3 pivot_in_parent = toBt(Eigen::Vector3d(offset_a.translation()));
    const btVector3 pivot_to_com = toBt(Eigen::Vector3d(-offset_b.translation()));
    if (g.joint && g.joint->type == urdf::Joint::PRISMATIC)
      body_->setupPrismatic(link, g.mass_kg, inertia, parent_link, toBt(rot_parent_to_this), toBt(axis),
                            pivot_in_parent, pivot_to_com, true);
    else
      body_->setupRevolute(link, g.mass_kg, inertia, parent_link, toBt(rot_parent_to_this), toBt(axis),
                           pivot_in_parent, pivot_to_com, true);
    if (g.joint) {
      joint_links_[g.joint->name] = link;
      movable_joints_.push_back(g.joint->name);
      if (g.joint->dynamics) damping_[link] = g.joint->dynamics->damping;
    }
  }
  for (const auto& [name, group] : group_of_link)
    frames_[name] = {2 + group, groups_[group]->inertial.inverse() * link_in_group[name]};

  body_->finalizeMultiDof();
  body_->setHasSelfCollision(false);
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  body_->setUseGyroTerm(true);
  world_.addMultiBody(body_.get());

  // Start configuration: planar pose, named joints, mimics following their leaders.
  body_->setJointPos(kPlanarX, start.x_m);
  body_->setJointPos(kPlanarY, start.y_m);
  body_->setJointPos(kPlanarYaw, start.yaw_rad);
  for (const auto& [name, link] : joint_links_)
    if (auto it = initial_joints.find(name); it != initial_joints.end()) body_->setJointPos(link, it->second);
  for (std::size_t i = 1; i < groups_.size(); ++i) {
    const auto& joint = groups_[i]->joint;
    if (!joint->mimic) continue;
    const int leader = joint_links_.at(joint->mimic->joint_name);
    body_->setJointPos(2 + static_cast<int>(i),
                       joint->mimic->multiplier * body_->getJointPos(leader) + joint->mimic->offset);
  }

  // Colliders: the URDF's primitives in each COM frame; the slides get an inert sphere, since
  // multibody constraints silently do nothing on a link without a collider (bullet-notes).
  for (int link = 0; link < links; ++link) {
    auto compound = std::make_unique<btCompoundShape>();
    int group = kMaskRobot;
    int mask = kMaskRobot;
    double friction = 0.6, spinning = 0.0;
    bool anchored = false;
    if (link < 2) {
      owned_->shapes.push_back(std::make_unique<btSphereShape>(0.01));
      compound->addChildShape(btTransform::getIdentity(), owned_->shapes.back().get());
      group = 0;
      mask = 0;
    } else {
      const Group& g = *groups_[link - 2];
      friction = g.contact.lateral_friction;
      spinning = g.contact.spinning_friction;
      anchored = g.contact.friction_anchor;
      for (const auto& [geometry, pose] : g.shapes) {
        std::unique_ptr<btCollisionShape> shape;
        if (geometry->type == urdf::Geometry::BOX) {
          const auto& b = static_cast<const urdf::Box&>(*geometry).dim;
          shape = std::make_unique<btBoxShape>(btVector3(b.x / 2, b.y / 2, b.z / 2));
        } else if (geometry->type == urdf::Geometry::CYLINDER) {
          const auto& c = static_cast<const urdf::Cylinder&>(*geometry);
          shape = std::make_unique<btCylinderShapeZ>(btVector3(c.radius, c.radius, c.length / 2));
        } else if (geometry->type == urdf::Geometry::SPHERE) {
          shape = std::make_unique<btSphereShape>(static_cast<const urdf::Sphere&>(*geometry).radius);
        } else {
          continue;  // robot_description rejects mesh colliders
        }
        shape->setMargin(kCollisionMargin_m);
        compound->addChildShape(toBt(g.inertial.inverse() * pose), shape.get());
        owned_->shapes.push_back(std::move(shape));
      }
    }
    compound->setMargin(kCollisionMargin_m);
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body_.get(), link);
    collider->setCollisionShape(compound.get());
    collider->setFriction(friction);
    collider->setSpinningFriction(spinning);
    if (anchored) collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    collider->setUserIndex(-1);  // not a world material (see world_build.hpp)
    collider->setActivationState(DISABLE_DEACTIVATION);
    // A manifold solves its points within the lesser of its two objects' thresholds.
    collider->setContactProcessingThreshold(contact_reach_m);
    world_.addCollisionObject(collider.get(), group, mask);
    body_->getLink(link).m_collider = collider.get();
    owned_->shapes.push_back(std::move(compound));
    owned_->colliders.push_back(std::move(collider));
  }
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  body_->forwardKinematics(scratch_q, scratch_m);
  body_->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);

  // Constraints: joint limits, mimic gears, loop closures.
  auto add = [&](std::unique_ptr<btMultiBodyConstraint> c) {
    world_.addMultiBodyConstraint(c.get());
    owned_->constraints.push_back(std::move(c));
  };
  for (std::size_t i = 1; i < groups_.size(); ++i) {
    const auto& joint = groups_[i]->joint;
    const int link = 2 + static_cast<int>(i);
    if ((joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::PRISMATIC) && joint->limits)
      add(std::make_unique<btMultiBodyJointLimitConstraint>(body_.get(), link, joint->limits->lower,
                                                            joint->limits->upper));
    if (joint->mimic) {
      // The gear holds q_this + ratio * q_leader = target, so ratio = -multiplier, target = offset.
      auto gear = std::make_unique<btMultiBodyGearConstraint>(body_.get(), link, body_.get(),
                                                              joint_links_.at(joint->mimic->joint_name), btVector3(0, 0, 0),
                                                              btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                                                              btMatrix3x3::getIdentity());
      gear->setGearRatio(-joint->mimic->multiplier);
      gear->setRelativePositionTarget(joint->mimic->offset);
      gear->setErp(kMimicErp);
      gear->setMaxAppliedImpulse(kConstraintImpulse_Ns);
      mimics_.push_back({link, joint_links_.at(joint->mimic->joint_name), joint->mimic->multiplier, joint->mimic->offset});
      add(std::move(gear));
    }
  }
  for (const auto& loop : description.loop_closures) {
    Closure c;
    c.link_a = frames_.at(loop.link_a).first;
    c.link_b = frames_.at(loop.link_b).first;
    c.pivot_a = frames_.at(loop.link_a).second * loop.point_a;
    c.pivot_b = frames_.at(loop.link_b).second * loop.point_b;
    closures_.push_back(c);
    auto p2p = std::make_unique<btMultiBodyPoint2Point>(body_.get(), c.link_a, body_.get(), c.link_b, toBt(c.pivot_a),
                                                        toBt(c.pivot_b));
    p2p->setMaxAppliedImpulse(kConstraintImpulse_Ns);
    add(std::move(p2p));
  }
  if (const double gap = maxLoopGap(); gap > kMaxStartGap_m)
    throw InputError(description.file, 0,
                     "the loop closures do not close at the start configuration (gap " + std::to_string(gap) + " m)");
}

RobotBody::~RobotBody() {
  for (auto& c : owned_->constraints) world_.removeMultiBodyConstraint(c.get());
  for (auto& c : owned_->colliders) world_.removeCollisionObject(c.get());
  world_.removeMultiBody(body_.get());
}

Eigen::Isometry3d RobotBody::comFrame(int link) const {
  return toEigen(body_->getLink(link).m_collider->getWorldTransform());
}

double RobotBody::jointPosition(const std::string& joint) const { return body_->getJointPos(jointLink(joint)); }
double RobotBody::jointVelocity(const std::string& joint) const { return body_->getJointVel(jointLink(joint)); }

Eigen::Isometry3d RobotBody::linkFrame(const std::string& urdf_link) const {
  const auto& [link, com_to_frame] = frames_.at(urdf_link);
  return comFrame(link) * com_to_frame;
}

PlanarPose RobotBody::basePose() const {
  return {body_->getJointPos(kPlanarX), body_->getJointPos(kPlanarY), body_->getJointPos(kPlanarYaw)};
}

Eigen::Vector3d RobotBody::baseVelocity() const {
  return {body_->getJointVel(kPlanarX), body_->getJointVel(kPlanarY), body_->getJointVel(kPlanarYaw)};
}

double RobotBody::maxLoopGap() const {
  double gap = 0.0;
  for (const auto& c : closures_)
    gap = std::max(gap, (comFrame(c.link_a) * c.pivot_a - comFrame(c.link_b) * c.pivot_b).norm());
  return gap;
}

void RobotBody::beforeStep() {
  for (int link = 3; link < body_->getNumLinks(); ++link)
    if (damping_[link] > 0.0) body_->addJointTorque(link, -damping_[link] * body_->getJointVel(link));
}

double RobotBody::maxMimicError() const {
  double worst = 0.0;
  for (const auto& m : mimics_)
    worst = std::max(worst, std::abs(body_->getJointPos(m.link) - (m.multiplier * body_->getJointPos(m.leader) + m.offset)));
  return worst;
}

}  // namespace herbert::robot
