#include "striper_rig.hpp"

#include <urdf_model/model.h>

#include <cmath>

namespace herbert::test {
namespace {

world::Material material(const std::string& name, double reflectance, double specularity, Eigen::Vector3d colour) {
  world::Material m;
  m.name = name;
  m.laser_reflectance = reflectance;
  m.specularity = specularity;
  m.colour_rgb = colour;
  return m;
}

}  // namespace

world::WorldDef striperWorld() {
  world::WorldDef w = emptyWorld();
  w.materials = {material("tile", 0.50, 0.25, {0.72, 0.70, 0.66}),
                 material("white_paper", 0.80, 0.05, {0.93, 0.92, 0.88}),
                 material("dark_wood", 0.06, 0.35, {0.33, 0.20, 0.11}),
                 material("aluminium", 0.85, 0.85, {0.82, 0.83, 0.86}),
                 material("black_plastic", 0.05, 0.30, {0.04, 0.04, 0.05}),
                 material("mirror", 0.85, 1.00, {0.9, 0.9, 0.95}),
                 material("cardboard", 0.55, 0.02, {0.68, 0.52, 0.34})};
  w.floor_material = kTile;
  return w;
}

Eigen::Vector2d cameraFloorPoint() {
  const urdf::Vector3& p = herbertUrdf().model->getJoint("striper_camera_mount")->parent_to_joint_origin_transform.position;
  return {p.x, p.y};  // base_link's origin is the robot's floor point
}

Eigen::Vector2d fromCamera(double range_m, double bearing_rad) {
  return cameraFloorPoint() + range_m * Eigen::Vector2d(std::cos(bearing_rad), -std::sin(bearing_rad));
}

void addBoxOf(world::WorldDef& w, const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
              int material, double yaw_rad) {
  addBox(w, name, centre, size);
  w.parts.back().material = material;
  w.parts.back().pose.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

void addBench(world::WorldDef& w, const std::string& name, const Eigen::Vector2d& centre, double yaw_rad) {
  const Eigen::Vector3d top_size(0.6, 1.2, 0.04), leg(0.05, 0.05, kBenchHeight - 0.04);
  const Eigen::Rotation2Dd turn(yaw_rad);
  addBoxOf(w, name + "_top", {centre.x(), centre.y(), kBenchHeight - 0.02}, top_size, kDarkWood, yaw_rad);
  int k = 0;
  for (const double sx : {-0.25, 0.25})
    for (const double sy : {-0.55, 0.55}) {
      const Eigen::Vector2d at = centre + turn * Eigen::Vector2d(sx, sy);
      addBoxOf(w, name + "_leg" + std::to_string(k++), {at.x(), at.y(), leg.z() / 2}, leg, kDarkWood, yaw_rad);
    }
}

void addCanOf(world::WorldDef& w, const std::string& name, const Eigen::Vector3d& bottom, int material) {
  addCan(w, name, bottom);
  w.cans.back().material = material;
}

SweepResult sweepOnce(const world::WorldDef& world, const robot::PlanarPose& start) {
  Rig rig(world, start);
  sensors::LightStriper striper(*rig.sim, herbertUrdf());
  vision::LovpChain chain;
  SweepResult out;
  for (int row = 0; row < vision::kDeflections; ++row)
    if (auto report = chain.push(striper.deflect(*rig.sim))) out.report = *report;
  out.sweep = *striper.lastSweep();
  return out;
}

}  // namespace herbert::test
