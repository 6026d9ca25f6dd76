#include "sim/trial_judge.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>
#include <cmath>

#include "sim/arm_kinematics.hpp"
#include "sim/input_error.hpp"
#include "sim/simulation.hpp"

namespace herbert {

namespace {

using namespace scenario;

/// A can counts as standing while its tilt stays below this.
constexpr double kUprightTilt_rad = 10.0 * M_PI / 180.0;
/// ... and as set down once it moves slower than this (chosen: a can released from the hand
/// falls faster within a few milliseconds; one resting on a support jitters far slower).
constexpr double kResting_mps = 0.02;
/// The grab zone (4.4): 3" across the arm's plane, 12" along it.
constexpr double kGrabZoneHalfWidth_m = 1.5 * 0.0254;
constexpr double kGrabZoneHalfLength_m = 6.0 * 0.0254;
/// The base counts as moving when it goes this far from where it last rested (chosen: above the
/// servo jitter, below the report's smallest turn of about 5 degrees and any real advance).
constexpr double kRestShift_m = 0.01;
constexpr double kRestTurn_rad = 1.0 * M_PI / 180.0;
/// A contact above this height is not the floor (the base rides on its virtual planar joints,
/// so nothing of the robot rests on the floor).
constexpr double kAboveFloor_m = 0.005;

bool inside(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return p.x() >= lo.x() && p.y() >= lo.y() && p.x() <= hi.x() && p.y() <= hi.y();
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds(const world::WorldDef& w, const std::optional<Eigen::Vector2d>& lo,
                                                   const std::optional<Eigen::Vector2d>& hi) {
  return {lo.value_or(w.home_min_m), hi.value_or(w.home_max_m)};
}

/// Whether `name` is one of the objects or parts listed.
bool excepted(const std::vector<std::string>& except, const std::string& part) {
  const std::string object = part.substr(0, part.find('/'));
  return std::any_of(except.begin(), except.end(), [&](const std::string& e) { return e == part || e == object; });
}

}  // namespace

Judge::Judge(const ScenarioDef& scenario, const Simulation& sim) : scenario_(scenario), sim_(sim) {
  for (const auto& can : sim.world().cans()) start_z_.push_back(can.body->getWorldTransform().getOrigin().z());
  const auto pose = sim.body().basePose();
  rest_x_m_ = pose.x_m;
  rest_y_m_ = pose.y_m;
  rest_yaw_rad_ = pose.yaw_rad;
  for (const auto& f : scenario.failure) {
    const auto* collision = std::get_if<Collision>(&f);
    if (!collision) continue;
    watch_collisions_ = true;
    for (const auto& name : collision->except) {
      const auto& parts = sim.world().def().parts;
      if (std::none_of(parts.begin(), parts.end(), [&](const auto& p) { return p.name == name || p.object == name; }))
        throw InputError(scenario.file, collision->line, "collision except: the world has no object or part '" + name + "'");
    }
  }
}

void Judge::afterStep() {
  if (!watch_collisions_ || collision_) return;
  auto& dynamics = const_cast<Simulation&>(sim_).physics().dynamics();
  btDispatcher* dispatcher = dynamics.getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const auto* link0 = btMultiBodyLinkCollider::upcast(manifold->getBody0());
    const auto* link1 = btMultiBodyLinkCollider::upcast(manifold->getBody1());
    if ((link0 != nullptr) == (link1 != nullptr)) continue;  // the world with itself, or the robot with itself
    const btCollisionObject* other = link0 ? manifold->getBody1() : manifold->getBody0();
    if (!other->isStaticObject()) continue;
    const std::string* part = sim_.world().nameOf(*other);
    if (!part) continue;
    for (const auto& f : scenario_.failure) {
      const auto* collision = std::get_if<Collision>(&f);
      if (!collision || excepted(collision->except, *part)) continue;
      for (int k = 0; k < manifold->getNumContacts(); ++k) {
        const btManifoldPoint& p = manifold->getContactPoint(k);
        if (p.getDistance() > 0.0 || p.getPositionWorldOnA().z() <= kAboveFloor_m) continue;
        const int link = (link0 ? link0 : link1)->m_link;
        const auto& names = sim_.body().linkNames();
        const std::string robot_link =
            link >= 0 && static_cast<std::size_t>(link) < names.size() ? names[static_cast<std::size_t>(link)] : "base";
        collision_ = "the robot's " + robot_link + " touched " + *part;
        return;
      }
    }
  }
}

std::optional<std::string> Judge::failure() {
  if (collision_) return collision_;
  for (const auto& f : scenario_.failure) {
    const auto* fallen = std::get_if<CanFallen>(&f);
    if (!fallen) continue;
    for (const auto& can : sim_.world().cans())
      if (const double t = Simulation::tilt(can); t > fallen->tilt_rad)
        return "can '" + can.name + "' fell over (tilt " + std::to_string(t * 180 / M_PI) + " deg)";
  }
  for (const auto& c : scenario_.success)
    if (const auto* zone = std::get_if<CanInGrabZone>(&c); zone && grabZoneAtRest(*zone) == false)
      return "the base came to rest with no can in the grab zone";
  return std::nullopt;
}

std::optional<std::string> Judge::unmet() {
  for (const auto& c : scenario_.success) {
    if (const auto* held = std::get_if<CanHeld>(&c)) {
      if (!canHeld(*held)) return "no can held " + std::to_string(held->min_lift_m) + " m up";
    } else if (const auto* area = std::get_if<CanInArea>(&c)) {
      if (!canInArea(*area)) return "no can set down in the area";
    } else if (const auto* robot = std::get_if<RobotInArea>(&c)) {
      const auto pose = sim_.body().basePose();
      const auto [lo, hi] = bounds(sim_.world().def(), robot->min_m, robot->max_m);
      if (!inside({pose.x_m, pose.y_m}, lo, hi)) return "the robot is not in the area";
    } else if (const auto* zone = std::get_if<CanInGrabZone>(&c)) {
      if (grabZoneAtRest(*zone) != true) return "the base has not come to rest with a can in the grab zone";
    }
  }
  return std::nullopt;
}

bool Judge::betweenJaws(std::size_t i) const {
  const Eigen::Vector3d tips = sim_.fingertipCentre();
  const double beam_z = sim_.body().linkFrame("finger_beam").translation().z();
  const auto& can = sim_.world().cans()[i];
  const btVector3 p = can.body->getWorldTransform().getOrigin();
  const double lateral = std::hypot(p.x() - tips.x(), p.y() - tips.y());
  const double half_height = can.height_m / 2;
  // The beam, 1" up from the tips, would see its side (3.2).
  return lateral < can.radius_m && p.z() - half_height < beam_z && p.z() + half_height > tips.z();
}

bool Judge::canHeld(const CanHeld& c) const {
  const auto& cans = sim_.world().cans();
  for (std::size_t i = 0; i < cans.size(); ++i) {
    const double lift_m = cans[i].body->getWorldTransform().getOrigin().z() - start_z_[i];
    if (lift_m >= c.min_lift_m && betweenJaws(i)) return true;
  }
  return false;
}

bool Judge::canInArea(const CanInArea& c) const {
  const auto [lo, hi] = bounds(sim_.world().def(), c.min_m, c.max_m);
  const auto& cans = sim_.world().cans();
  for (std::size_t i = 0; i < cans.size(); ++i) {
    const btVector3 p = cans[i].body->getWorldTransform().getOrigin();
    const bool resting = cans[i].body->getLinearVelocity().length() < kResting_mps;
    if (inside({p.x(), p.y()}, lo, hi) && Simulation::tilt(cans[i]) < kUprightTilt_rad && resting && !betweenJaws(i))
      return true;
  }
  return false;
}

std::optional<bool> Judge::grabZoneAtRest(const CanInGrabZone& c) {
  if (zone_verdict_) return zone_verdict_;
  const auto pose = sim_.body().basePose();
  const double turned = std::abs(std::remainder(pose.yaw_rad - rest_yaw_rad_, 2 * M_PI));
  if (std::hypot(pose.x_m - rest_x_m_, pose.y_m - rest_y_m_) > kRestShift_m || turned > kRestTurn_rad) {
    has_moved_ = true;
    rest_x_m_ = pose.x_m;
    rest_y_m_ = pose.y_m;
    rest_yaw_rad_ = pose.yaw_rad;
    rest_since_s_ = sim_.time_s();
    return std::nullopt;
  }
  if (!has_moved_ || sim_.time_s() - rest_since_s_ < c.still_s) return std::nullopt;
  // The arm's frame: along its plane from the robot's axis, and across it (left positive).
  const Eigen::Vector2d ahead(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad)), left(-ahead.y(), ahead.x());
  const Eigen::Vector3d shoulder = sim_.body().linkFrame("upper_arm").translation();
  const Eigen::Vector2d axis(pose.x_m, pose.y_m);
  const double plane_offset_m = (shoulder.head<2>() - axis).dot(left);
  const double centre_m = sim_.hardware().geometry().base_radius_m + arm::kWorkspaceCentreBeyondEdge_m;
  double best_m = INFINITY;
  bool in_zone = false;
  for (const auto& can : sim_.world().cans()) {
    const btVector3 p = can.body->getWorldTransform().getOrigin();
    const Eigen::Vector2d rel = Eigen::Vector2d(p.x(), p.y()) - axis;
    const double across_m = rel.dot(left) - plane_offset_m, along_m = rel.dot(ahead) - centre_m;
    if (std::hypot(across_m, along_m) >= best_m) continue;
    best_m = std::hypot(across_m, along_m);
    measure("can_across_m", across_m);
    measure("can_along_m", along_m);
    in_zone = std::abs(across_m) <= kGrabZoneHalfWidth_m && std::abs(along_m) <= kGrabZoneHalfLength_m;
  }
  zone_verdict_ = in_zone;
  return zone_verdict_;
}

void Judge::measure(const std::string& name, double value) {
  const auto found = std::find_if(measures_.begin(), measures_.end(), [&](const auto& m) { return m.name == name; });
  if (found == measures_.end())
    measures_.push_back({name, value});
  else
    found->value = value;
}

}  // namespace herbert
